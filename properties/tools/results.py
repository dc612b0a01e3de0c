#!/usr/bin/env python3
"""Writes properties/results/laws.md: every property, from one run of the suites.

Runs each property binary of a build (default seed and case count, or
whatever RC_PARAMS / TRANSFORMS_PROPERTY_CASES say) and tabulates, per
property: whether it is a law or a witness search, how many cases it held for
(or that a witness was found), its closest approach to each tolerance (error /
tolerance, as the run prints it), and the regression cases that pin it
(regressions/<unit>.txt: each names the deliberate bug it was seen failing on).

    python3 properties/tools/results.py --build build/release

Exits 1 if a binary fails or prints no properties; the page is then not written.
"""
import argparse
import os
import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
UNITS = ["quaternion", "vector", "rotation", "lie", "kinematics", "frame", "euler", "nearest_rotation",
         "se3", "average"]
START = re.compile(r"^\[ property \] (\S+) \((law|witness search)\): seed (\d+) \((\w+)\), (\d+) cases")
HOLDS = re.compile(r"^\[ property \] (\S+): holds for (\d+) cases; closest approach to each tolerance "
                   r"\(error / tolerance\): (.*)$")
WITNESS = re.compile(r"^\[ property \] (\S+): witness found after (\d+) cases")


def regressions(unit):
    """Property name -> what each of its regression lines caught."""
    caught = {}
    for line in (REPO / "properties" / "regressions" / f"{unit}.txt").read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        name = line.split()[0]
        note = line.split("#", 1)[1].strip() if "#" in line else "(no note)"
        caught.setdefault(name, []).append(note)
    return caught


def cell(text):
    return text.replace("|", "\\|")


def run_unit(build, unit):
    binary = build / "properties" / f"properties_{unit}"
    if not binary.exists():
        sys.exit(f"results.py: {binary} is missing: build the property targets first")
    done = subprocess.run([str(binary)], capture_output=True, text=True, env=os.environ)
    if done.returncode != 0:
        sys.exit(f"results.py: {binary} failed (exit {done.returncode}); run it to see why")
    rows, seed = {}, None
    for line in done.stdout.splitlines():
        if m := START.match(line):
            rows[m[1]] = {"kind": m[2], "cases": m[5], "outcome": "", "closest": ""}
            seed = f"{m[3]} ({m[4]})"
        elif m := HOLDS.match(line):
            rows[m[1]].update(outcome=f"held for {m[2]}", closest=m[3].strip() or "(no tolerance)")
        elif m := WITNESS.match(line):
            rows[m[1]].update(outcome=f"witness after {m[2]}", closest="")
    if not rows:
        sys.exit(f"results.py: {binary} printed no properties")
    return rows, seed


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", type=Path, default=REPO / "build" / "release")
    ap.add_argument("--out", type=Path, default=REPO / "properties" / "results" / "laws.md")
    args = ap.parse_args()
    lines, seeds, total = [], set(), 0
    for unit in UNITS:
        rows, seed = run_unit(args.build, unit)
        seeds.add(seed)
        caught = regressions(unit)
        lines += ["", f"## {unit} (`properties_{unit}`)", "",
                  "| property | kind | cases | outcome | closest approach (error / tolerance) | regression cases: seen failing on |",
                  "|---|---|--:|---|---|---|"]
        for name, row in rows.items():
            total += 1
            lines.append(f"| `{name}` | {row['kind']} | {row['cases']} | {row['outcome']} | "
                         f"{cell(row['closest'])} | {cell('; '.join(caught.get(name, [])) or '-')} |")
    header = ["# Properties: one run of every suite", "",
              "Written by `properties/tools/results.py --build <build>` from the binaries' own output and",
              "`regressions/<unit>.txt`; do not edit by hand. "
              f"{total} properties; seed {', '.join(sorted(seeds))}.",
              "\"exact\": the largest error was 0; \"(no tolerance)\": the law checks only exact facts (codes, signs, bits)."]
    text = "\n".join(header + lines) + "\n"
    args.out.parent.mkdir(parents=True, exist_ok=True)
    partial = args.out.with_suffix(".md.partial")
    partial.write_text(text)
    partial.replace(args.out)
    print(f"results.py: wrote {args.out} ({total} properties)")


if __name__ == "__main__":
    main()
