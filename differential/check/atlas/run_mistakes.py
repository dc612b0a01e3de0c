#!/usr/bin/env python3
"""Runs transforms_check on every plausible glue mistake of the atlas
(atlas/<library>/library.json "mistakes") and keeps each JSON report as
<out>/<library>__<mistake>.json, for make_atlas.py --mistake-reports.

    run_mistakes.py --checker build/release/differential/check/transforms_check \\
        --build build/release/differential/check/atlas --python /usr/bin/python3 \\
        --out build/release/differential/check/atlas/reports/mistakes [--jobs 2] [--only TEXT]

A C ABI adapter's mistake is its own library, built by the atlas as
<build>/<library>/<library>/libtransforms_atlas_<library>__<mistake>.so; a protocol
adapter (adapter.py) is run with TC_MISTAKE=<mistake> in its environment.
Each run is the default check (seed 0), so the same build gives the same
reports. Exit 1 when a run wrote no report (the checker's exit 2: a mistake
library missing or not loadable), 2 on bad invocation.
"""
import argparse
import concurrent.futures
import json
import os
import pathlib
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
# One default check of a protocol adapter that runs one sample a call takes
# ~15 s here; a run this long is hung.
RUN_TIMEOUT_S = 600


def mistakes():
    """[(library, mistake, adapter file)] of every library.json, sorted."""
    out = []
    for path in sorted(HERE.glob("*/library.json")):
        library = json.loads(path.read_text())
        for mistake in sorted(library.get("mistakes") or {}):
            out.append((path.parent.name, mistake, library.get("adapter", "adapter.cc")))
    return out


def command(args, library, mistake, adapter, report):
    """(argv, environment) of one run."""
    argv = [args.checker, "--json", str(report)]
    env = dict(os.environ)
    env.pop("TC_MISTAKE", None)
    if adapter.endswith(".py"):
        env["TC_MISTAKE"] = mistake
        return argv + ["--", args.python, str(HERE / library / adapter)], env
    # transforms_atlas_adapter puts a library's builds in <build>/<library>/<library>/.
    file = f"libtransforms_atlas_{library}__{mistake}.so"
    folder = pathlib.Path(args.build) / library
    lib = next((p for p in (folder / library / file, folder / file) if p.exists()), folder / file)
    return argv + ["--lib", str(lib)], env


def run_one(args, library, mistake, adapter):
    report = pathlib.Path(args.out) / f"{library}__{mistake}.json"
    report.unlink(missing_ok=True)
    argv, env = command(args, library, mistake, adapter, report)
    try:
        proc = subprocess.run(argv, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                              text=True, timeout=RUN_TIMEOUT_S, check=False)
        status, tail = proc.returncode, proc.stdout.strip().splitlines()[-1:]
    except subprocess.TimeoutExpired:
        status, tail = "timed out", []
    written = report.exists()
    diagnosis = (json.loads(report.read_text()).get("diagnosis") or {}).get("line", "") \
        if written else ""
    return f"{library}__{mistake}", written, status, diagnosis or " ".join(tail)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--checker", required=True, help="transforms_check")
    p.add_argument("--build", required=True,
                   help="the atlas's build folder (its <library>/<library>/ hold the .so)")
    p.add_argument("--python", default=sys.executable, help="python3 for the protocol adapters")
    p.add_argument("--out", required=True, help="the folder the reports go to")
    p.add_argument("--jobs", type=int, default=2)
    p.add_argument("--only", default="",
                   help="run the mistakes whose <library>__<mistake> contains this")
    args = p.parse_args()
    if not pathlib.Path(args.checker).exists():
        print(f"run_mistakes.py: {args.checker} does not exist", file=sys.stderr)
        return 2
    pathlib.Path(args.out).mkdir(parents=True, exist_ok=True)
    todo = [m for m in mistakes() if args.only in f"{m[0]}__{m[1]}"]
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        results = list(pool.map(lambda m: run_one(args, *m), todo))
    missing = 0
    for name, written, status, line in results:
        missing += not written
        print(f"{name}: exit {status}, {'report written' if written else 'NO REPORT'}: {line}")
    print(f"run_mistakes.py: {len(results) - missing} of {len(results)} reports in {args.out}")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())
