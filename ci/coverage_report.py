#!/usr/bin/env python3
"""Writes the coverage results file from gcovr's JSON (ci/coverage.sh runs it).

The totals (lines, branches) against the goals, per file, and every uncovered
line of lib/ with the reason a person gave for it in lib/coverage_reasons.json
(keyed "<file>: <the line's text, stripped>", so a reason follows its line when
lines move), or "no reason given" (the file then says how many lack one).
Exit status 0; the goals are reported, not enforced here.
"""
import argparse
import json
from pathlib import Path

LINE_GOAL = 98.0
BRANCH_GOAL = 95.0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--coverage", required=True, help="gcovr --json output")
    parser.add_argument("--summary", required=True, help="gcovr --json-summary output")
    parser.add_argument("--reasons", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--results-file", help="also write the Markdown here")
    parser.add_argument("--labels", default="`unit`, `property` and `differential`",
                        help="the labels that ran, as the file should say")
    args = parser.parse_args()

    coverage = json.loads(Path(args.coverage).read_text())
    summary = json.loads(Path(args.summary).read_text())
    reasons_path = Path(args.reasons)
    reasons = json.loads(reasons_path.read_text()) if reasons_path.exists() else {}
    root = Path(args.reasons).resolve().parent.parent

    md = ["## Coverage of lib/ (gcovr)", ""]
    md.append("Made by `bash ci/coverage.sh --results-file lib/results/coverage.md`: a GCC Debug "
              "build with `--coverage`, the " + args.labels + " labels, gcovr with "
              "`--exclude-throw-branches --exclude-unreachable-branches`.")
    md.append("")
    lines_pct = summary["line_percent"]
    branch_pct = summary["branch_percent"]
    md.append(f"**Lines {lines_pct:.1f}%** ({summary['line_covered']}/{summary['line_total']}; "
              f"goal {LINE_GOAL:.0f}%: {'met' if lines_pct >= LINE_GOAL else 'MISSED'}), "
              f"**branches {branch_pct:.1f}%** ({summary['branch_covered']}/"
              f"{summary['branch_total']}; goal {BRANCH_GOAL:.0f}%: "
              f"{'met' if branch_pct >= BRANCH_GOAL else 'MISSED'}).")
    md.append("")
    md.append("| file | lines | branches |")
    md.append("|---|---:|---:|")
    pct = lambda v: "-" if v is None else f"{v:.1f}%"  # gcovr: None for no lines/branches
    for f in sorted(summary["files"], key=lambda f: f["filename"]):
        md.append(f"| {f['filename']} | {pct(f['line_percent'])} ({f['line_covered']}/"
                  f"{f['line_total']}) | {pct(f['branch_percent'])} ({f['branch_covered']}/"
                  f"{f['branch_total']}) |")
    md.append("")
    md.append("Uncovered lines, and lines with an uncovered branch, with the reason:")
    md.append("")
    missing_reason = 0
    rows = []
    for f in sorted(coverage["files"], key=lambda f: f["file"]):
        name = f["file"]
        try:
            source = (root / name).read_text().splitlines()
        except OSError:
            source = []
        for line in f["lines"]:
            if line.get("gcovr/noncode"):
                continue
            number = line["line_number"]
            branches = line.get("branches", [])
            untaken = sum(1 for b in branches if b["count"] == 0)
            if line["count"] > 0 and untaken == 0:
                continue
            text = source[number - 1].strip() if 0 < number <= len(source) else ""
            what = "never run" if line["count"] == 0 else f"{untaken} of {len(branches)} branches never taken"
            reason = reasons.get(f"{name}: {text}")
            if reason is None:
                missing_reason += 1
                reason = "no reason given"
            rows.append(f"- `{name}:{number}` ({what}): `{text}` -- {reason}")
    md.extend(rows if rows else ["(none)"])
    md.append("")
    md.append(f"{len(rows)} lines listed, {missing_reason} without a reason in "
              "lib/coverage_reasons.json.")
    text = "\n".join(md) + "\n"
    Path(args.out).write_text(text)
    if args.results_file:
        Path(args.results_file).write_text(text)
    print(f"coverage: lines {lines_pct:.1f}%, branches {branch_pct:.1f}%; {len(rows)} lines "
          f"uncovered or partly covered, {missing_reason} without a reason; written {args.out}")


if __name__ == "__main__":
    main()
