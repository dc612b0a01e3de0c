#!/usr/bin/env python3
"""Grades transforms_check on the corpus: runs it on every variant of
variants.json (each a base library with TC_CORPUS_VARIANT set), classifies
what its diagnosis names against what the variant is, and writes the
confusion table.

    run_corpus.py --checker build/release/differential/check/transforms_check \\
        --plain <libtransforms_check_corpus_plain.so> --eigen <libtransforms_check_corpus_eigen.so> \\
        --out build/release/differential/check/corpus/corpus.md [--results-file] [--seed N] [--only TEXT]

Classes: "called correct" (exit status 0), "named exactly" (expect <= named <=
expect + also), "named in part" (named meets expect, or names a catalog id of
also), "unknown" (anything else, also no report). Exit status 1 when a variant
is called correct, fewer than MIN_EXACT of them are named exactly, or a single
axis variant is not named by its axis; 2 on bad invocation.
"""
import argparse
import concurrent.futures
import json
import os
import pathlib
import random
import shlex
import subprocess
import sys
import tempfile
import time

HERE = pathlib.Path(__file__).resolve().parent
RESULTS = HERE.parent / "results"
CLASSES = ["named exactly", "named in part", "unknown", "called correct"]
# The share of variants that must be named exactly (issue's bar for "the
# checker names what it sees"): anything below is a failing grade.
MIN_EXACT = 0.95
# Informational findings (CONVENTIONS.md): reported, never a failure, so
# never held against a diagnosis.
INFORMATIONAL = ("quat_sign=", "input_normalization=", "euler_sequence=", "euler_ranges=")
# One checker run: the default check at 300 samples takes ~0.5 s; a run that
# takes this long is hung (counted unknown, with its note).
RUN_TIMEOUT_S = 120


def classify(variant, report, ids_as_named=False):
    """(class, named, note) of one variant's report (None: no report)."""
    if report is None:
        return "unknown", [], "no report"
    if report.get("exit_status") == 0:
        return "called correct", [], ""
    diagnosis = report.get("diagnosis") or {}
    named = diagnosis.get("named", [])
    if ids_as_named and "named" not in diagnosis:
        named = [f"catalog:{i}" for i in diagnosis.get("ids", [])]
    named = [t for t in named if not t.startswith(INFORMATIONAL)]
    expect, also = set(variant["expect"]), set(variant["also"])
    # A finding confined to some functions, beside the catalog entry the
    # checker names as its classic name (diagnosis.aliases), describes that
    # entry: it is not a second name.
    if diagnosis.get("aliases"):
        also = also | set(diagnosis.get("scoped", []))
    if expect <= set(named) <= expect | also:
        return "named exactly", named, ""
    catalog_also = {t for t in named if t.startswith("catalog:") and t in also}
    if expect & set(named) or catalog_also:
        return "named in part", named, ""
    ids = diagnosis.get("ids", [])
    return "unknown", named, f"kind {diagnosis.get('kind', '?')}" + (f", ids {ids}" if ids else "")


def run_one(args, variant, lib):
    env = dict(os.environ, TC_CORPUS_VARIANT=variant["variant"])
    with tempfile.TemporaryDirectory() as tmp:
        report_path = pathlib.Path(tmp) / "report.json"
        command = [args.checker, "--lib", lib, "--samples", str(args.samples),
                   "--seed", str(args.seed), "--json", str(report_path)]
        try:
            proc = subprocess.run(command, env=env, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.PIPE, timeout=RUN_TIMEOUT_S, text=True)
            status = proc.returncode
        except subprocess.TimeoutExpired:
            status = "timed out"
        report = None
        if report_path.exists():
            try:
                report = json.loads(report_path.read_text())
            except json.JSONDecodeError:
                report = None
    cls, named, note = classify(variant, report, args.ids_as_named)
    if report is None:
        note = f"no report (exit {status})"
    elif "TC_CORPUS_VARIANT:" in json.dumps(report.get("checks", [])):
        note = "the base refused the variant string (see its checks' messages)"
    return {"id": variant["id"], "group": variant["group"], "base": variant["base"],
            "expected": variant["expect"], "also": variant["also"], "named": named,
            "kind": ((report or {}).get("diagnosis") or {}).get("kind", ""),
            "class": cls, "note": note}


def counts(rows):
    c = {k: 0 for k in CLASSES}
    for r in rows:
        c[r["class"]] += 1
    c["total"] = len(rows)
    return c


def markdown(summary, rows):
    def table(title, groups):
        lines = [f"| {title} | " + " | ".join(CLASSES) + " | total |",
                 "| --- |" + " ---: |" * (len(CLASSES) + 1)]
        for name, c in groups.items():
            lines.append(f"| {name} | " + " | ".join(str(c[k]) for k in CLASSES) + f" | {c['total']} |")
        return lines

    out = ["# transforms_check graded on the corpus", "",
           f"Generated by `differential/check/corpus/run_corpus.py` (seed {summary['seed']}, "
           f"{summary['samples']} samples per check, {summary['seconds']:.0f} s): "
           f"{summary['variants']} variants of `corpus/variants.json` over the two bases; "
           f"named exactly {summary['overall']['named exactly']} "
           f"({100 * summary['exact_share']:.1f}%, the bar is {100 * MIN_EXACT:.0f}%). "
           f"Replay one: `{summary['replay']}`.", ""]
    out += table("all", {"all": summary["overall"]}) + [""]
    out += table("group", summary["groups"]) + [""]
    out += table("base", summary["bases"]) + [""]
    if summary["failures"]:
        out += ["Failing the grade:", ""] + [f"- {f}" for f in summary["failures"]] + [""]
    out += ["| variant | expected | named | class | note |", "| --- | --- | --- | --- | --- |"]
    for r in rows:
        out.append(f"| `{r['id']}` | {' '.join(r['expected'])} | {' '.join(r['named']) or '-'} | "
                   f"{r['class']} | {r['note']} |")
    return "\n".join(out) + "\n"


def write_pair(md_path, summary, rows):
    md_path = pathlib.Path(md_path)
    md_path.parent.mkdir(parents=True, exist_ok=True)
    # The JSON one row a line, as variants.json: a re-run's diff reads as the
    # variants whose class changed.
    head = json.dumps({"schema": "transforms.check_corpus_results/1", **summary}, indent=1)[:-2]
    body = ",\n".join("  " + json.dumps(r) for r in rows)
    for path, text in [(md_path, markdown(summary, rows)),
                       (md_path.with_suffix(".json"), f'{head},\n "rows": [\n{body}\n ]\n}}\n')]:
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(text)
        tmp.replace(path)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--checker", required=True)
    p.add_argument("--plain", required=True, help="libtransforms_check_corpus_plain.so")
    p.add_argument("--eigen", required=True, help="libtransforms_check_corpus_eigen.so")
    p.add_argument("--out", required=True, help="the confusion table (markdown; .json beside it)")
    p.add_argument("--results-file", action="store_true",
                   help="also write differential/check/results/corpus.md and corpus.json")
    p.add_argument("--variants", default=str(HERE / "variants.json"))
    p.add_argument("--seed", default="1",
                   help="the checker's seed (default 1: deterministic), or 'random' (printed)")
    p.add_argument("--samples", type=int, default=300)
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--only", default="", help="run the variants whose id contains this text")
    p.add_argument("--ids-as-named", action="store_true",
                   help="for a checker whose report has no diagnosis.named: read diagnosis.ids "
                        "as catalog:<id> (the grade of the checker before conventions)")
    args = p.parse_args()
    args.seed = (random.SystemRandom().randrange(1, 2**31) if args.seed == "random"
                 else int(args.seed))
    libs = {"plain": str(pathlib.Path(args.plain).resolve()),
            "eigen": str(pathlib.Path(args.eigen).resolve())}
    for path in [args.checker, *libs.values()]:
        if not pathlib.Path(path).exists():
            print(f"run_corpus.py: {path} does not exist", file=sys.stderr)
            return 2
    variants = [v for v in json.loads(pathlib.Path(args.variants).read_text())["variants"]
                if args.only in v["id"]]
    replay = ("TC_CORPUS_VARIANT=<variant> transforms_check --lib <base library> "
              f"--samples {args.samples} --seed {args.seed}")
    print(f"run_corpus.py: seed {args.seed}, {len(variants)} variants, {args.jobs} at a time")
    argv = sys.argv[:]
    if "--seed" in argv:
        del argv[argv.index("--seed"):argv.index("--seed") + 2]
    print(f"replay all: {' '.join(shlex.quote(a) for a in argv)} --seed {args.seed}")
    print(f"replay one: {replay}")

    start = time.monotonic()
    done = [0]

    def run_and_tell(v):
        r = run_one(args, v, libs[v["base"]])
        done[0] += 1  # one line a variant, as they finish (a stuck run shows where)
        print(f"[{done[0]}/{len(variants)}] {r['id']}: {r['class']}"
              f" ({' '.join(r['named']) or r['note'] or '-'})", flush=True)
        return r

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        rows = list(pool.map(run_and_tell, variants))
    seconds = time.monotonic() - start

    failures = [f"{r['id']}: called correct" for r in rows if r["class"] == "called correct"]
    for r in rows:
        if r["group"] == "single" and not set(r["expected"]) <= set(r["named"]):
            failures.append(f"{r['id']}: a single axis not named by its axis "
                            f"(named: {' '.join(r['named']) or 'nothing'})")
    overall = counts(rows)
    exact_share = overall["named exactly"] / max(1, len(rows))
    if exact_share < MIN_EXACT:
        failures.insert(0, f"named exactly {overall['named exactly']} of {len(rows)} "
                           f"({100 * exact_share:.1f}%), below {100 * MIN_EXACT:.0f}%")
    summary = {
        "seed": args.seed, "samples": args.samples, "variants": len(rows),
        "seconds": round(seconds, 1), "replay": replay, "exact_share": round(exact_share, 4),
        "overall": overall,
        "groups": {g: counts([r for r in rows if r["group"] == g]) for g in ["single", "pair", "bug"]},
        "bases": {b: counts([r for r in rows if r["base"] == b]) for b in ["plain", "eigen"]},
        "failures": failures,
    }
    write_pair(args.out, summary, rows)
    if args.results_file:
        write_pair(RESULTS / "corpus.md", summary, rows)
    print(f"{len(rows)} variants in {seconds:.1f} s: " +
          ", ".join(f"{k} {overall[k]}" for k in CLASSES) + f"; table: {args.out}")
    for f in failures[:40]:
        print(f"  FAIL {f}")
    if len(failures) > 40:
        print(f"  ... and {len(failures) - 40} more (in the table)")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
