#!/usr/bin/env python3
"""The promise inventory: every statement of behaviour in the public headers'
docs, and the tests that check it. Writes lib/results/promises.md.

A promise is tagged where it is made, at the end of its sentence in a header
of lib/include/transforms/:

    /// ... the result has w >= 0. [promise: mean.w_nonnegative]

A test names what it checks in the comment block directly above it (only
comment lines between the tag and the TEST / TEST_P / TRANSFORMS_PROPERTY /
TRANSFORMS_WITNESS line), in lib/test/, properties/ or differential/:

    // checks: mean.w_nonnegative, mean.empty_is_identity

    python3 lib/tools/promises.py            # check: exit 1 on any problem below
    python3 lib/tools/promises.py --write    # regenerate lib/results/promises.md
    python3 lib/tools/promises.py --selftest # a deleted check and a stale tag must fail

Problems (each printed with its file and line): a promise no test checks; a
check naming no promise (stale); a promise id used twice; a check tag not
directly above a test; the committed table differing from the generated one.

What it cannot see: whether a tagged test really checks its promise. A tag is
a claim a reviewer reads; the mutants (mutants/) are what try it.
"""
import argparse
import re
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
HEADERS = REPO / "lib" / "include" / "transforms"
TEST_ROOTS = [REPO / "lib" / "test", REPO / "properties", REPO / "differential"]
TABLE = REPO / "lib" / "results" / "promises.md"
# A test that calls this skips in Release builds: it checks only in a Debug build.
DEBUG_ONLY = re.compile(r"^\s*SKIP_WITHOUT_DEBUG_CHECKS\(\);")

PROMISE = re.compile(r"\[promise: ([a-z0-9_.]+)\]")
CHECKS = re.compile(r"^\s*(?://|#)\s*checks:\s*(.+?)\s*$")
TEST = re.compile(
    r"^\s*(TEST|TEST_P|TEST_F|TRANSFORMS_PROPERTY|TRANSFORMS_WITNESS)\(\s*(\w+),\s*(\w+)")
# In a CMakeLists.txt: the must-not-compile cases, tests unit_<prefix>_compile_*.
CMAKE_TEST = re.compile(r"^\s*transforms_add_compile_cases\((\w+)()")
ID = re.compile(r"^[a-z0-9_]+(\.[a-z0-9_]+)+$")


class Inventory:
    def __init__(self):
        self.promises = {}  # id -> (header path, line, sentence, subject)
        self.checks = {}  # id -> [test names]
        self.debug_only = set()  # test names that skip in Release builds
        self.problems = []


def rel(path):
    return path.relative_to(REPO).as_posix()


def comment_text(line):
    """The prose of a // or /// comment line ('' for code)."""
    m = re.match(r"^\s*///?<?\s?(.*)$", line)
    if not m or not line.lstrip().startswith("//"):
        # A trailing ///< comment after code.
        t = re.search(r"///<\s?(.*)$", line)
        return t.group(1) if t else ""
    return m.group(1)


DECLARED = re.compile(r"(?:(?:struct|class|enum class|concept)\s+(\w+)"
                      r"|(?:constexpr|const)\s+[\w:<>]+\s+(\w+)\s*="
                      r"|(~?\w+)\s*\()")


def subject_of(line):
    """What a doc comment above this code line is about: the declared name, or
    the header itself for a file comment (above #pragma once)."""
    if line.startswith("#"):
        return "(the header)"
    if line.startswith("template"):
        return None  # the declaration is on the next line
    op = re.search(r"\b(operator\S+?)\(", line)
    if op:
        return op.group(1)
    m = DECLARED.search(line)
    if not m:
        return ""
    return next(g for g in m.groups() if g)


def read_promises(inv):
    for header in sorted(HEADERS.rglob("*.h")):
        text_so_far = []  # prose since the last tag or the start of this comment block
        unplaced = []  # promises of this comment block, awaiting the declaration below
        for n, line in enumerate(header.read_text().splitlines(), 1):
            prose = comment_text(line)
            if not prose and not line.lstrip().startswith("//"):
                text_so_far = []
                subject = subject_of(line.strip()) if line.strip() and unplaced else None
                if subject is not None:
                    for pid in unplaced:
                        h, l, sentence = inv.promises[pid]
                        inv.promises[pid] = (h, l, sentence, subject)
                    unplaced = []
                continue
            rest = prose
            for m in PROMISE.finditer(prose):
                before = prose[: m.start()]
                sentence = " ".join(text_so_far + [before]).strip()
                text_so_far = []
                # The sentence: from the last full stop before the tag's own sentence.
                sentence = last_sentence(re.sub(r"\s+", " ", PROMISE.sub("", sentence)))
                pid = m.group(1)
                if not ID.match(pid):
                    inv.problems.append(f"{rel(header)}:{n}: promise id '{pid}' is not unit.name")
                if pid in inv.promises:
                    h, l = inv.promises[pid][:2]
                    inv.problems.append(f"{rel(header)}:{n}: promise {pid} already made at {h}:{l}")
                    continue
                inv.promises[pid] = (rel(header), n, sentence)
                unplaced.append(pid)
                rest = prose[m.end():]
                prose = " " * m.end() + rest  # later tags on this line read only what follows
            if unplaced and not line.lstrip().startswith("//"):  # a trailing ///< comment
                for pid in unplaced:
                    h, l, sentence = inv.promises[pid]
                    inv.promises[pid] = (h, l, sentence, subject_of(line.strip()))
                unplaced = []
            tail = PROMISE.sub("", rest).strip()
            if tail:
                text_so_far.append(tail)


def last_sentence(text):
    """The last sentence of text (or the last two if the last is a fragment)."""
    parts = re.split(r"(?<=[.;:])\s+(?=[A-Z(])", text.strip())
    s = parts[-1] if parts else text
    if len(s) < 25 and len(parts) > 1:
        s = parts[-2] + " " + s
    return s


def read_checks(inv, ignore_test=None):
    sources = [REPO / "lib" / "CMakeLists.txt"]  # the must-not-compile cases
    for root in TEST_ROOTS:
        sources += sorted(list(root.rglob("*.cc")) + list(root.rglob("*.h")))
    for source in sources:
        cmake = source.name == "CMakeLists.txt"
        pending = []  # (id, line) awaiting the test below
        current = None  # the test whose body this is
        for n, line in enumerate(source.read_text(errors="replace").splitlines(), 1):
            if current and DEBUG_ONLY.match(line):
                inv.debug_only.add(current)
            m = CHECKS.match(line)
            if m:
                for pid in re.split(r"[,\s]+", m.group(1)):
                    if pid:
                        pending.append((pid, n))
                continue
            t = (CMAKE_TEST if cmake else TEST).match(line)
            if t:
                name = (f"{rel(source)}:unit_{t.group(1)}_compile_*" if cmake else
                        f"{rel(source)}:{t.group(2)}.{t.group(3)}")
                current = name
                if name != ignore_test:
                    for pid, _ in pending:
                        inv.checks.setdefault(pid, []).append(name)
                pending = []
                continue
            if line.lstrip().startswith("#" if cmake else "//"):
                continue  # still the comment block above the test
            for pid, at in pending:
                inv.problems.append(
                    f"{rel(source)}:{at}: 'checks: {pid}' is not directly above a test")
            pending = []


def collect(ignore_test=None, extra_check=None):
    """ignore_test: a test whose tags are read as deleted; extra_check: (id, test) added."""
    inv = Inventory()
    read_promises(inv)
    read_checks(inv, ignore_test)
    if extra_check:
        inv.checks.setdefault(extra_check[0], []).append(extra_check[1])
    for pid, (header, line, *_) in sorted(inv.promises.items()):
        if not inv.checks.get(pid):
            inv.problems.append(f"{header}:{line}: promise {pid} has no check")
    for pid, tests in sorted(inv.checks.items()):
        if pid not in inv.promises:
            inv.problems.append(f"{tests[0]}: checks {pid}, which no header promises (stale)")
    return inv


def table(inv):
    tests = {t for ts in inv.checks.values() for t in ts}
    debug_only = sorted(pid for pid, ts in inv.checks.items()
                        if pid in inv.promises and all(t in inv.debug_only for t in ts))
    out = [
        "# The promise inventory",
        "",
        "Every statement of behaviour in the public headers' docs, tagged `[promise: id]` where",
        "it is made, and the tests that check it (tagged `// checks: id` above the test).",
        "Generated by `python3 lib/tools/promises.py --write`; the CTest test `unit_promises`",
        "fails on a promise without a check, a check naming no promise, or this file out of date.",
        "",
        f"{len(inv.promises)} promises in {len({p[0] for p in inv.promises.values()})} headers, "
        f"checked by {len(tests)} tests. Tests marked *Debug* skip in Release builds and check",
        f"only in a Debug build (ci/sanitize.sh); {len(debug_only)} promises are checked by those",
        f"alone: {', '.join(f'`{p}`' for p in debug_only) or 'none'}.",
        "",
        "| promise | where | of | what it says | checked by |",
        "| --- | --- | --- | --- | --- |",
    ]
    in_header_order = sorted(inv.promises.items(), key=lambda p: (p[1][0], p[1][1]))
    for pid, (header, line, sentence, *subject) in in_header_order:
        checked = "<br>".join(
            f"`{t.split(':', 1)[1]}` ({Path(t.split(':', 1)[0]).name})"
            + (" *Debug*" if t in inv.debug_only else "")
            for t in sorted(set(inv.checks.get(pid, []))))
        short = Path(header).name
        said = sentence.replace("|", "\\|")
        of = f"`{subject[0]}`" if subject and subject[0] else ""
        out.append(f"| `{pid}` | {short}:{line} | {of} | {said} | {checked or '**none**'} |")
    return "\n".join(out) + "\n"


def selftest():
    inv = collect()
    if inv.problems:
        print("selftest: the real inventory has problems; run the check first", file=sys.stderr)
        return 1
    # A promise with exactly one test: deleting that test's tags must fail the check.
    lone = next(pid for pid, ts in sorted(inv.checks.items()) if len(set(ts)) == 1)
    test = inv.checks[lone][0]
    dropped = collect(ignore_test=test)
    want = f"promise {lone} has no check"
    if not any(want in p for p in dropped.problems):
        print(f"selftest: FAILED: without {test} the check did not report '{want}'",
              file=sys.stderr)
        return 1
    print(f"selftest: without the tags of {test}, the check reports: {want}")
    # A tag naming a promise no header makes (one deleted from its header).
    stale = collect(extra_check=("mean.no_such_promise", "lib/test/fake.cc:Fake.Test")).problems
    if not any("checks mean.no_such_promise, which no header promises" in p for p in stale):
        print("selftest: FAILED: a stale tag was not reported", file=sys.stderr)
        return 1
    print("selftest: a tag naming no promise is reported stale")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--write", action="store_true", help="regenerate lib/results/promises.md")
    parser.add_argument("--selftest", action="store_true")
    parser.add_argument("--list-unchecked", action="store_true",
                        help="print the problems only, exit 0")
    args = parser.parse_args()
    if args.selftest:
        return selftest()
    inv = collect()
    if args.list_unchecked:
        for p in inv.problems:
            print(p)
        return 0
    generated = table(inv)
    if args.write:
        TABLE.write_text(generated)
        print(f"wrote {rel(TABLE)}: {len(inv.promises)} promises")
    elif not TABLE.exists() or TABLE.read_text() != generated:
        inv.problems.append(f"{rel(TABLE)} is out of date: python3 lib/tools/promises.py --write")
    for p in inv.problems:
        print(p, file=sys.stderr)
    tests = {t for ts in inv.checks.values() for t in ts}
    print(f"promises: {len(inv.promises)} promises, {len(tests)} tagged tests, "
          f"{len(inv.problems)} problems")
    return 1 if inv.problems else 0


if __name__ == "__main__":
    sys.exit(main())
