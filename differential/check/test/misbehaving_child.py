#!/usr/bin/env python3
"""The Python adapter on the chapter's implementation, made to misbehave in
one way (argv[1]) when rotate_vector is called: "short" answers every sample
with one number too few, "garbage" with a word that is not a number, "exit"
ends the process mid-batch. transforms_check must report it and survive.

    misbehaving_child.py <short|garbage|exit> <adapter dir> <module.py>
"""

import os
import sys

mode, adapter_dir, module = sys.argv[1], sys.argv[2], sys.argv[3]
sys.path.insert(0, adapter_dir)
import transforms_check_adapter as adapter  # noqa: E402

honest = adapter.answer


def answer(name, function, line):
    text = honest(name, function, line)
    if name != "rotate_vector":
        return text
    if mode == "short":
        return " ".join(text.split()[:-1])
    if mode == "garbage":
        return "oops " + text
    sys.stdout.flush()
    os._exit(7)


adapter.answer = answer
sys.exit(adapter.main([sys.argv[0], module]))
