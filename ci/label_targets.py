#!/usr/bin/env python3
"""ci/label_targets.py <build-dir> <label regex>: prints, one a line, the Ninja
targets that the tests of those labels run (and the fixtures they need), so a
script that tests only some labels builds only what they use (ci/sanitize.sh).

Read, before anything is built, from the CTestTestfile.cmake files CMake wrote
(ctest itself cannot say: it drops a command whose executable does not exist
yet): every command word of a selected test, and every value of a
`-DNAME=value` word, that is a file Ninja knows how to build. Building a test
executable also builds what it depends on (add_dependencies: e.g. the demo
that a demo test runs). A suite's gtest-discovered tests (include()d files,
empty before the build) run the same executable as the suite's own test.
Fails if no test has such a label, or a selected test's command starts with a
file of the build folder that Ninja cannot build (so a new kind of test is not
silently left unbuilt)."""
import json
import os
import re
import subprocess
import sys


ARGUMENT = re.compile(r'\[(=*)\[(.*?)\]\1\]|"((?:[^"\\]|\\.)*)"|([^\s()"]+)', re.S)


def arguments(text):
    """The arguments of one CMake command call, in order: bracketed, quoted
    (unescaped) or bare (e.g. set_tests_properties' PROPERTIES and its keys)."""
    out = []
    for match in ARGUMENT.finditer(text):
        if match.group(2) is not None:
            out.append(match.group(2))
        elif match.group(3) is not None:
            out.append(re.sub(r"\\(.)", r"\1", match.group(3)))
        else:
            out.append(match.group(4))
    return out


def read_tests(directory, tests):
    """tests[name] = {"command": [...], "properties": {...}} from <directory>/CTestTestfile.cmake."""
    path = os.path.join(directory, "CTestTestfile.cmake")
    if not os.path.exists(path):
        return
    with open(path) as f:
        for line in f:
            if line.startswith("add_test("):
                words = arguments(line[len("add_test("):])
                tests.setdefault(words[0], {"properties": {}})["command"] = words[1:]
            elif line.startswith("set_tests_properties("):
                # name PROPERTIES key value key value ...
                words = arguments(line[len("set_tests_properties("):].rstrip().removesuffix(")"))
                if len(words) < 2 or words[1] != "PROPERTIES" or len(words) % 2:
                    sys.exit(f"label_targets: cannot read {path}: {line.strip()}")
                props = tests.setdefault(words[0], {"properties": {}, "command": []})["properties"]
                for key, value in zip(words[2::2], words[3::2]):
                    props[key] = value.split(";")
            elif line.startswith("subdirs("):
                for sub in arguments(line[len("subdirs("):]):
                    read_tests(os.path.join(directory, sub), tests)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: ci/label_targets.py <build-dir> <label regex>")
    build = os.path.realpath(sys.argv[1])
    labels = re.compile(sys.argv[2])
    found_tests = {}
    read_tests(build, found_tests)
    tests = [{"name": name, **test} for name, test in found_tests.items()]
    targets = set(
        line.rsplit(":", 1)[0]
        for line in subprocess.run(["ninja", "-C", build, "-t", "targets", "all"], check=True,
                                   capture_output=True, text=True).stdout.splitlines())

    def props(test):
        return test["properties"]

    selected = [t for t in tests if any(labels.search(l) for l in props(t).get("LABELS", []))]
    if not selected:
        sys.exit(f"label_targets: no test has a label matching {sys.argv[2]!r}")
    # The fixtures the selected tests require bring their setup tests in (ctest -L does too).
    wanted = {f for t in selected for f in props(t).get("FIXTURES_REQUIRED", [])}
    selected += [t for t in tests if t not in selected and
                 set(props(t).get("FIXTURES_SETUP", [])) & wanted]
    out = set()
    for test in selected:
        words = test.get("command", [])
        found = False
        for word in words:
            value = word.split("=", 1)[1] if word.startswith("-D") and "=" in word else word
            if not value.startswith(build + os.sep):
                continue
            relative = os.path.relpath(value, build)
            if relative in targets:
                out.add(relative)
                found = True
        if not found and words and words[0].startswith(build + os.sep):
            sys.exit(f"label_targets: test {test['name']} runs {words[0]}, which Ninja cannot build")
    print("\n".join(sorted(out)))


if __name__ == "__main__":
    main()
