#!/usr/bin/env python3
"""Prints the build targets the tests of some ctest labels run, one a line.

ci/coverage_targets.py <configured build dir> <label regex>: every program a
test of those labels starts, and every file of the build it names as an
argument (the link checks' archives), as Ninja targets relative to the build
dir. ci/coverage.sh builds only these, not the whole harness.
"""
import json
import re
import subprocess
import sys
from pathlib import Path


def main():
    build = Path(sys.argv[1]).resolve()
    listing = subprocess.run(["ctest", "--test-dir", str(build), "--show-only=json-v1",
                              "-L", sys.argv[2]], check=True, capture_output=True, text=True)
    wanted = {t["name"] for t in json.loads(listing.stdout)["tests"]}
    targets = set()
    # ctest's listing leaves out programs not yet built: read the commands
    # from the generated CTestTestfile.cmake files instead.
    add_test = re.compile(r'^add_test\(\[=\[(.+?)\]=\] (.*)\)$')
    for testfile in build.rglob("CTestTestfile.cmake"):
        for line in testfile.read_text().splitlines():
            m = add_test.match(line)
            if not m or m.group(1) not in wanted:
                continue
            for arg in re.findall(r'"([^"]*)"', m.group(2)):
                arg = arg.split("=", 1)[1] if arg.startswith("-D") and "=" in arg else arg
                if arg.startswith(str(build) + "/"):
                    targets.add(arg[len(str(build)) + 1:])
    query = subprocess.run(["ninja", "-C", str(build), "-t", "targets", "all"], check=True,
                           capture_output=True, text=True).stdout
    known = {line.split(":", 1)[0] for line in query.splitlines()}
    found = sorted(t for t in targets if t in known)
    if not found:
        sys.exit(f"coverage_targets: no test of {sys.argv[2]} names a target of {build}")
    print("\n".join(found))


if __name__ == "__main__":
    main()
