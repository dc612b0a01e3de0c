#!/usr/bin/env python3
"""Writes the coverage results file from gcovr's JSON (ci/coverage.sh runs it).

The totals (lines, branches) against the goals, with gcovr's branch filters
and without them, per file, and every line of lib/ that is never run or has a
branch never taken, with the reason a person gave for it in
lib/coverage_reasons.json. A reason is keyed by file, function and a snippet
of the line's text (not by line number), so it follows its line when lines
move: it applies to every listed line of that function whose text contains the
snippet. Exit status 1 when a listed line has no reason, or when a reason
matches no listed line (it is stale: the line got covered, or its text
changed), so the list cannot silently go stale. The goals themselves are
reported, not enforced.

Also adds a "transforms" object to the gcovr summary (--summary, rewritten in
place) with the unfiltered figures and the counts of listed lines, for the
main job's summary and report.
"""
import argparse
import json
import re
import sys
from pathlib import Path

LINE_GOAL = 98.0
BRANCH_GOAL = 95.0


def short_name(name):
    """'transforms::Result<transforms::Vec3>::value() const' -> 'transforms::Result::value'
    ("(anonymous namespace)" is written "{anonymous}")."""
    name = name.replace("(anonymous namespace)", "{anonymous}")
    cut = name.find("operator()")
    head = name[:cut + len("operator()")] if cut >= 0 else name.split("(", 1)[0]
    while True:  # drop template arguments, innermost first, so instantiations share a key
        shorter = re.sub(r"<[^<>]*>", "", head)
        if shorter == head:
            return head.strip()
        head = shorter


def function_of(functions, number):
    """The function a line belongs to: the one starting last at or before it."""
    starts = [f for f in functions if f["lineno"] <= number]
    if not starts:
        return "(file scope)"
    last = max(f["lineno"] for f in starts)
    return sorted(short_name(f["name"]) for f in starts if f["lineno"] == last)[0]


def percent(covered, total):
    return 100.0 * covered / total if total else 100.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--coverage", required=True, help="gcovr --json output (filtered)")
    parser.add_argument("--summary", required=True, help="gcovr --json-summary output (filtered)")
    parser.add_argument("--unfiltered-summary", required=True,
                        help="gcovr --json-summary output without the branch filters")
    parser.add_argument("--reasons", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--results-file", help="also write the Markdown here")
    parser.add_argument("--seconds", default="", help="the time each step took, as text")
    args = parser.parse_args()

    coverage = json.loads(Path(args.coverage).read_text())
    summary = json.loads(Path(args.summary).read_text())
    unfiltered = json.loads(Path(args.unfiltered_summary).read_text())
    reasons_path = Path(args.reasons)
    reasons = json.loads(reasons_path.read_text())["reasons"]
    root = reasons_path.resolve().parent.parent

    rows, missing = [], []
    used = [0] * len(reasons)
    for f in sorted(coverage["files"], key=lambda f: f["file"]):
        name = f["file"]
        source = (root / name).read_text().splitlines()
        for line in f["lines"]:
            if line.get("gcovr/noncode") or line.get("gcovr/excluded"):
                continue
            number = line["line_number"]
            branches = line.get("branches", [])
            untaken = sum(1 for b in branches if b["count"] == 0)
            if line["count"] > 0 and untaken == 0:
                continue
            text = source[number - 1].strip() if 0 < number <= len(source) else ""
            function = function_of(f["functions"], number)
            what = ("never run" if line["count"] == 0 else
                    f"{untaken} of {len(branches)} branches never taken")
            reason = None
            for i, r in enumerate(reasons):
                if r["file"] == name and r["function"] == function and r["snippet"] in text:
                    used[i] += 1
                    reason = r["reason"]
                    break
            if reason is None:
                missing.append(f"{name}:{number} in {function}: {text}")
                reason = "**no reason given**"
            rows.append(f"- `{name}:{number}` `{function}` ({what}): `{text}` -- {reason}")
    calls = {}  # (file, function) -> calls, over every instantiation
    for f in coverage["files"]:
        for fn in f["functions"]:
            key = (f["file"], short_name(fn["name"]))
            calls[key] = calls.get(key, 0) + fn["execution_count"]
    never_called = sorted(f"`{name}` `{function}`" for (name, function), n in calls.items() if n == 0)
    stale = [f"{r['file']} {r['function']}: \"{r['snippet']}\""
             for r, n in zip(reasons, used) if n == 0]

    lines_pct, branch_pct = summary["line_percent"], summary["branch_percent"]
    raw_branch_pct = percent(unfiltered["branch_covered"], unfiltered["branch_total"])
    md = ["## Coverage of lib/ (gcovr)", ""]
    md.append("Made by `bash ci/coverage.sh --results-file lib/results/coverage.md` (the main job "
              "runs it): a GCC Debug build with `--coverage`, the `unit`, `property` and "
              "`differential` labels, gcovr over lib/src and lib/include."
              + (f" Seconds: {args.seconds}." if args.seconds else ""))
    md.append("")
    md.append(f"**Lines {lines_pct:.1f}%** ({summary['line_covered']}/{summary['line_total']}; "
              f"goal {LINE_GOAL:.0f}%: {'met' if lines_pct >= LINE_GOAL else 'MISSED'}), "
              f"**branches {branch_pct:.1f}%** ({summary['branch_covered']}/"
              f"{summary['branch_total']}; goal {BRANCH_GOAL:.0f}%: "
              f"{'met' if branch_pct >= BRANCH_GOAL else 'MISSED'}), with gcovr's "
              "`--exclude-throw-branches --exclude-unreachable-branches`.")
    md.append("")
    md.append(f"Without those filters: lines {unfiltered['line_percent']:.1f}% "
              f"({unfiltered['line_covered']}/{unfiltered['line_total']}, the same lines), "
              f"branches {raw_branch_pct:.1f}% ({unfiltered['branch_covered']}/"
              f"{unfiltered['branch_total']}). The filters drop the branches GCC adds to every "
              "call that may throw (the exception edge of a call into anything not `noexcept`: "
              "`std::string` building, allocation; none is a decision in our code, though "
              "unit_alloc_failure_test takes those of the error messages and buffers by making "
              "each allocation fail in turn) and the branches GCC itself proves unreachable. "
              "What the filters keep and no test takes is listed below with its reason: a "
              "switch's edge for a value outside its enum, the abort of a Debug check (run in "
              "a death test's child, whose counters are never written), a CPU feature no CPU "
              "here lacks, and exception edges of inline copies no test runs.")
    md.append("")
    md.append("| file | lines | branches |")
    md.append("|---|---:|---:|")
    pct = lambda v: "-" if v is None else f"{v:.1f}%"  # gcovr: None for no lines/branches
    for f in sorted(summary["files"], key=lambda f: f["filename"]):
        md.append(f"| {f['filename']} | {pct(f['line_percent'])} ({f['line_covered']}/"
                  f"{f['line_total']}) | {pct(f['branch_percent'])} ({f['branch_covered']}/"
                  f"{f['branch_total']}) |")
    md.append("")
    md.append("Every line never run, or with a branch never taken (after the filters), with its "
              "function and the reason from lib/coverage_reasons.json (keyed by file, function "
              "and a snippet of the line):")
    md.append("")
    md.extend(rows if rows else ["(none)"])
    md.append("")
    md.append(f"{len(rows)} lines listed, {len(missing)} without a reason, {len(stale)} reasons "
              "matching no listed line.")
    md.append("")
    md.append("Functions never called by these labels (their lines are listed above): " +
              (", ".join(never_called) if never_called else "none") + ".")
    text = "\n".join(md) + "\n"
    Path(args.out).write_text(text)
    if args.results_file:
        Path(args.results_file).write_text(text)

    summary["transforms"] = {
        "unfiltered_line_percent": unfiltered["line_percent"],
        "unfiltered_branch_percent": raw_branch_pct,
        "unfiltered_branch_covered": unfiltered["branch_covered"],
        "unfiltered_branch_total": unfiltered["branch_total"],
        "listed_lines": len(rows),
        "lines_without_reason": len(missing),
        "stale_reasons": len(stale),
    }
    Path(args.summary).write_text(json.dumps(summary, indent=2) + "\n")
    print(f"coverage: lines {lines_pct:.1f}%, branches {branch_pct:.1f}% (unfiltered "
          f"{raw_branch_pct:.1f}%); {len(rows)} lines listed, {len(missing)} without a reason, "
          f"{len(stale)} stale reasons; written {args.out}")
    for m in missing:
        print(f"coverage: no reason in {args.reasons} for {m}", file=sys.stderr)
    for s in stale:
        print(f"coverage: stale reason (matches no listed line): {s}", file=sys.stderr)
    return 1 if missing or stale else 0


if __name__ == "__main__":
    sys.exit(main())
