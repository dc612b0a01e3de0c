#!/usr/bin/env python3
"""Checks differential/check/laws.md against the property suite and the checker.

Every law of properties/*_properties.cc (TRANSFORMS_PROPERTY, TRANSFORMS_WITNESS,
TEST) must be named in laws.md (exactly, or by a `Group.*` / `Group.Prefix*`
row); every check named in its "Applies" table must be one the checker runs
(read from `transforms_check --verbose` on a library). Exit 1 naming what is
missing.

usage: laws_table.py <source dir> <transforms_check> <library.so>
"""
import fnmatch
import pathlib
import re
import subprocess
import sys


def main() -> int:
    source, checker, library = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3]
    laws = set()
    pattern = re.compile(r"^(?:TRANSFORMS_PROPERTY|TRANSFORMS_WITNESS|TEST)\((\w+),\s*(\w+)", re.M)
    for path in sorted((source / "properties").glob("*_properties.cc")):
        laws.update(f"{a}.{b}" for a, b in pattern.findall(path.read_text()))
    table = (source / "differential/check/laws.md").read_text()
    named = set(re.findall(r"`([A-Z]\w*\.[\w*]+)`", table))
    problems = [f"law {law} of the property suite is not in laws.md"
                for law in sorted(laws) if not any(fnmatch.fnmatchcase(law, n) for n in named)]
    problems += [f"laws.md names {n}, which is no law of the property suite"
                 for n in sorted(named) if not any(fnmatch.fnmatchcase(law, n) for law in laws)]
    run = subprocess.run([checker, "--lib", library, "--samples", "6", "--verbose"],
                         capture_output=True, text=True, check=False)
    checks = set(re.findall(r"^  \w+ ([a-z0-9_]+\.[a-z0-9_.]+) ", run.stdout, re.M))
    applies = table.split("## Does not apply")[0]
    for row in applies.splitlines():
        cells = row.split("|")
        if len(cells) < 3:
            continue
        for name in re.findall(r"`([a-z0-9_]+\.[a-z0-9_.]+)`", cells[2]):
            if name not in checks:
                problems.append(f"laws.md maps to {name}, which the checker does not run")
    for p in problems:
        print(p)
    print(f"{len(laws)} laws of the suite, {len(checks)} checks: "
          + ("laws.md is complete" if not problems else f"{len(problems)} problems"))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
