#!/usr/bin/env python3
"""Writes the conventions atlas (differential/check/results/atlas.md and
atlas.json) from the atlas's reports and every atlas/<library>/library.json.

    make_atlas.py --reports build/release/differential/check/atlas/reports \\
        [--mistake-reports build/release/differential/check/atlas/reports/mistakes] \\
        [--out DIR] [--check] [--results-file]

One row per library (and build): its version (dpkg-query of library.json's
package, asked at generation), scalar type, the functions it provides, what
the probes found on every convention axis, the verdict, and every failing
check with its smallest witness and, where library.json states the weakness,
the test that confirms it. Beside each axis, what the library's documentation
says; a disagreement between the two is listed under the table. Then what
the checker named for each plausible glue mistake (library.json "mistakes",
reports written by run_mistakes.py).

The same reports give byte-identical files: no timings, no paths of this
machine, everything sorted. --out writes atlas.md and atlas.json there;
--check compares them with the committed copies and exits 1 showing a diff,
or naming every failing check that no weakness_test confirms and that is not
single-precision rounding alone (the table lists them, "unconfirmed");
--results-file rewrites the committed copies. Exit 2 on bad invocation.

What a documentation entry can add (library.json "docs": {axis: {...}}):
"value", the value the documentation predicts the probes find through the
glue (default: the ABI's, since the glue exists to cross every documented
convention to it; "precision" defaults to the build's), and "disagreement",
why the probes find otherwise (shown as the explanation; "unexplained"
without it).
"""
import argparse
import difflib
import json
import pathlib
import re
import subprocess
import sys

HERE = pathlib.Path(__file__).resolve().parent
RESULTS = HERE.parent / "results"
SCHEMA = "transforms.atlas/1"

# The ABI's value on each axis the probes vote on (CONVENTIONS.md; the
# checker's kAxes in src/probes.cc).
ABI = {"quat_input_order": "wxyz", "quat_output_order": "wxyz", "rotation": "active",
       "product": "ab", "matrix_layout": "row-major", "frame_compose": "ab",
       "frame_point": "forward", "angular_velocity": "local"}
# The table's columns: (key, heading, the library.json "docs" shown beside it).
COLUMNS = [("storage", "storage", ["quat_input_order", "quat_output_order"]),
           ("product", "product", ["product"]),
           ("rotation", "rotation", ["rotation"]),
           ("matrix_layout", "matrix", ["matrix_layout"]),
           ("frame_compose", "frames", ["frame_compose"]),
           ("frame_point", "point", ["frame_point"]),
           ("angular_velocity", "ang. velocity", ["angular_velocity"]),
           ("quat_sign", "sign", ["quat_sign"]),
           ("precision", "precision", ["precision"]),
           ("euler", "Euler", ["euler_sequence", "euler_ranges"])]
AXIS_DOCS = {"quat_input_order", "quat_output_order", "product", "rotation", "matrix_layout",
             "frame_compose", "frame_point", "angular_velocity", "quat_sign", "precision",
             "euler_sequence", "euler_ranges", "input_normalization"}
EULER_FUNCTIONS = ("euler_to_quat", "quat_to_euler")
PASSING = ("pass", "not provided")
# A failing check of a function the probes fit only to single precision is
# rounding alone while its largest error is within this many times that
# sample's bound: the bound is 1e-12 x scale (src/checks.h) and single
# precision agrees to 1e-5 relative (the checker's kSingleAgreement), so
# 1e-5 / 1e-12 = 1e7.
SINGLE_ROUNDING_RATIO = 1e7
# A verdict in the table is cut to this many characters (the whole line is in
# the library's section).
VERDICT_WIDTH = 90
NONE = "—"


def package_version(package):
    """The installed version of a Debian package ("not installed" without it)."""
    try:
        run = subprocess.run(["dpkg-query", "-W", "-f=${Version}", package],
                             capture_output=True, text=True, check=False)
    except OSError:
        return "unknown (no dpkg-query)"
    return run.stdout.strip() if run.returncode == 0 and run.stdout.strip() else "not installed"


def read_json(path):
    """The parsed file, or None when it is absent or not JSON."""
    try:
        return json.loads(pathlib.Path(path).read_text())
    except (OSError, json.JSONDecodeError):
        return None


def fitted_axes(conventions):
    """{axis: {value: [functions]}} of every provided function's fitted hypothesis."""
    shown = {}
    for function, text in sorted((conventions.get("fitted") or {}).items()):
        for axis, value in re.findall(r"([a-z_]+)=([^,\s()]+)", text.split(" (within")[0]):
            shown.setdefault(axis, {}).setdefault(value, []).append(function)
    return shown


def probe_axis(report, axis):
    """What the probes found on one axis: {value, scoped {value: [functions]}, shown_by}.

    value: the voted value (a finding without functions), the ABI's where the
    fitted functions show the axis and no finding names it, None where no
    fitted function shows it."""
    conventions = report.get("conventions") or {}
    findings = [f for f in conventions.get("findings") or [] if f.get("axis") == axis]
    shown = fitted_axes(conventions).get(axis, {})
    shown_by = sorted({f for functions in shown.values() for f in functions})
    value = next((f.get("value") for f in findings if not f.get("functions")), None)
    if value is None and shown_by:
        value = ABI.get(axis)
    scoped = {}
    for f in findings:
        if f.get("functions"):
            scoped.setdefault(f.get("value"), []).extend(f["functions"])
    return {"value": value, "scoped": {v: sorted(fs) for v, fs in sorted(scoped.items())},
            "shown_by": shown_by}


def cell_of(found):
    """A table cell of probe_axis's answer."""
    parts = [found["value"]] if found["value"] else []
    parts += [f"{v} in {', '.join(fs)}" for v, fs in found["scoped"].items()]
    return "; ".join(parts) if parts else NONE


def probe_columns(report):
    """{column: {"cell": text, ...}} of one report."""
    provided = set(report.get("provided") or [])
    conventions = report.get("conventions") or {}
    out = {}
    order_in, order_out = (probe_axis(report, a) for a in ("quat_input_order", "quat_output_order"))
    reads, writes = cell_of(order_in), cell_of(order_out)
    if reads == writes or writes == NONE:
        cell = reads
    elif reads == NONE:
        cell = writes
    else:
        cell = f"reads {reads}, writes {writes}"
    out["storage"] = {"cell": cell, "quat_input_order": order_in, "quat_output_order": order_out}
    for axis in ("product", "rotation", "matrix_layout", "frame_compose", "frame_point",
                 "angular_velocity"):
        found = probe_axis(report, axis)
        out[axis] = dict(found, cell=cell_of(found))
    sign = [f for f in conventions.get("findings") or [] if f.get("axis") == "quat_sign"]
    functions = sorted({fn for f in sign for fn in f.get("functions") or []})
    value = sign[0].get("value") if sign else None
    out["quat_sign"] = {"value": value, "functions": functions,
                        "cell": (value or "")
                        + (f" in {', '.join(functions)}" if functions else "")}
    precision = conventions.get("precision")
    agreement = conventions.get("agreement")
    imprecise = sorted(conventions.get("imprecise") or [])
    cell = precision or NONE
    if precision and precision != "double" and isinstance(agreement, (int, float)):
        cell += f" ({agreement:.1e} relative)"
    out["precision"] = {"value": precision, "agreement": agreement, "imprecise": imprecise,
                        "cell": cell}
    sequence, ranges = (probe_axis(report, a)["scoped"] for a in ("euler_sequence", "euler_ranges"))
    euler = {"sequence": next(iter(sequence), None), "ranges": next(iter(ranges), None)}
    if euler["sequence"]:
        cell = euler["sequence"] + (f" {euler['ranges']}" if euler["ranges"] else "")
    elif provided & set(EULER_FUNCTIONS):
        cell = "no sequence fits"
    else:
        cell = NONE
    out["euler"] = dict(euler, cell=cell)
    return out


def without_prefix(line):
    """diagnosis.line without its "diagnosis: "."""
    return re.sub(r"^diagnosis:\s*", "", line or "").strip()


def short_verdict(line):
    """diagnosis.line without its prefix, cut at a clause boundary to VERDICT_WIDTH."""
    text = without_prefix(line)
    if len(text) <= VERDICT_WIDTH:
        return text
    cut = max(text.rfind("; ", 0, VERDICT_WIDTH), text.rfind(" (", 0, VERDICT_WIDTH),
              text.rfind(", ", 0, VERDICT_WIDTH))
    return (text[:cut] if cut > 20 else text[:VERDICT_WIDTH].rstrip()) + " …"


def function_names(text, known):
    """The ABI function names (of known) that a library.json text mentions."""
    return sorted({w for w in re.findall(r"[a-z][a-z0-9_]+", text) if w in known})


def test_found(library_dir, test):
    """Whether every name of a weakness's test is in the library's weakness_test.*."""
    sources = "".join(p.read_text() for p in sorted(library_dir.glob("weakness_test.*")))
    names = [n for n in re.findall(r"[A-Za-z_]\w*", test)
             if n not in ("weakness_test", "cc", "py", "its", "twin", "and")]
    return bool(sources) and all(n in sources for n in names)


def within_rounding(check):
    """Whether a check's largest error is within SINGLE_ROUNDING_RATIO times its bound."""
    error, allowed = check.get("worst_error"), check.get("worst_allowed")
    if not all(isinstance(x, (int, float)) for x in (error, allowed)) or allowed <= 0:
        return False
    return error <= SINGLE_ROUNDING_RATIO * allowed


def weaknesses(report, library, library_dir):
    """(failing checks with their witness and confirming tests, stated weaknesses
    no check failed on, failing checks the conventions explain)."""
    conventions = report.get("conventions") or {}
    explained = set(conventions.get("explained") or [])
    imprecise = set(conventions.get("imprecise") or [])
    known = set(report.get("provided") or []) | set(report.get("not_provided") or [])
    stated = []
    for w in library.get("weaknesses") or []:
        stated.append(dict(w, functions=function_names(w.get("function", ""), known)))
    failing, by_convention, used = [], [], set()
    for check in sorted(report.get("checks") or [], key=lambda c: c.get("name", "")):
        if check.get("outcome") in PASSING:
            continue
        function = check.get("function", "")
        if function in explained:
            by_convention.append(check.get("name"))
            continue
        tests = []
        for i, w in enumerate(stated):
            if function in w["functions"]:
                used.add(i)
                if w.get("test"):
                    tests.append({"test": w["test"],
                                  "found": test_found(library_dir, w["test"])})
        witness = check.get("first_failure") or {}
        rounding_alone = (function in imprecise and conventions.get("precision") != "double"
                          and within_rounding(check))
        failing.append({
            "check": check.get("name"), "function": function, "outcome": check.get("outcome"),
            "failures": check.get("failures"), "samples": check.get("samples"),
            "worst_error": check.get("worst_error"), "worst_allowed": check.get("worst_allowed"),
            "worst_ratio": check.get("worst_ratio"),
            "message": check.get("message") or "",
            "rounding_alone": rounding_alone,
            # The project's rule: a failing check is the library's, shown by a
            # test on the library alone, or single-precision rounding alone.
            "confirmed": rounding_alone or any(t["found"] for t in tests),
            "witness": {k: witness.get(k) for k in ("sample", "family", "inputs", "got",
                                                    "expected", "error", "allowed", "note")
                        if k in witness},
            "tests": tests})
    not_failing = [{"function": w.get("function"), "test": w.get("test", "")}
                   for i, w in enumerate(stated) if i not in used]
    return failing, not_failing, by_convention


def documentation(library):
    """{key: {says, where, value?, disagreement?}} of library.json's docs."""
    return {k: dict(v) for k, v in sorted((library.get("docs") or {}).items())}


def disagreements(name, library, columns):
    """Each documented axis whose predicted value the probes did not find."""
    build_precision = "single" if library.get("build") == "float" else "double"
    axes = {"quat_input_order": columns["storage"]["quat_input_order"],
            "quat_output_order": columns["storage"]["quat_output_order"],
            **{a: columns[a] for a in ("product", "rotation", "matrix_layout", "frame_compose",
                                       "frame_point", "angular_velocity")}}
    euler = columns["euler"]
    out = []
    for key, doc in documentation(library).items():
        if key in axes:  # crossed by the glue: the ABI's value unless told
            probe = axes[key]
            if probe["value"] is None and not probe["scoped"]:
                continue  # no function shows it
            predicted = doc.get("value", ABI[key])
            values = ([probe["value"]] if probe["value"] else []) + list(probe["scoped"])
            seen = cell_of(probe)
        elif key == "precision":
            predicted = doc.get("value", build_precision)
            values, seen = [columns["precision"]["value"]], columns["precision"]["cell"]
        elif key == "quat_sign" and "value" in doc:
            predicted = doc["value"]
            values = [columns["quat_sign"]["value"] or "any"]
            seen = columns["quat_sign"]["cell"] or "any"
        elif key in ("euler_sequence", "euler_ranges") and "value" in doc and euler["cell"] != NONE:
            predicted = doc["value"]
            found = euler["sequence" if key == "euler_sequence" else "ranges"]
            values, seen = [found or "none"], found or euler["cell"]
        else:
            continue
        if all(v == predicted for v in values):
            continue
        out.append({"library": name, "axis": key, "documented": predicted, "probes": seen,
                    "says": doc.get("says", ""), "where": doc.get("where", ""),
                    "explanation": doc.get("disagreement", "unexplained")})
    return out


def mistake_rows(name, library, mistake_reports):
    """What the checker named for each of the library's glue mistakes."""
    rows = []
    for mistake, entry in sorted((library.get("mistakes") or {}).items()):
        expect = list(entry.get("expect") or [])
        row = {"library": name, "mistake": mistake, "what": entry.get("what", ""),
               "expect": expect}
        report = read_json(pathlib.Path(mistake_reports) / f"{name}__{mistake}.json") \
            if mistake_reports else None
        if report is None:
            rows.append(dict(row, named=[], kind="", verdict="no report", outcome="no report"))
            continue
        diagnosis = report.get("diagnosis") or {}
        named = list(diagnosis.get("named") or [])
        seen = set(named) | {f"{f.get('axis')}={f.get('value')}"
                             for f in (report.get("conventions") or {}).get("findings") or []}
        kind = diagnosis.get("kind", "")
        if report.get("exit_status") == 0:
            outcome = "called correct"
        elif expect == ["unknown"]:
            outcome = "as expected" if kind == "unknown" else f"expected unknown, got {kind}"
        elif set(expect) <= seen:
            extra = [t for t in named if t not in expect]
            outcome = "as expected" + (f", and also {' '.join(extra)}" if extra else "")
        else:
            outcome = "missing " + " ".join(t for t in expect if t not in seen)
        rows.append(dict(row, named=named, kind=kind,
                         verdict=short_verdict(diagnosis.get("line", "")), outcome=outcome))
    return rows


def library_entry(name, library, report, mistake_reports, version):
    """Everything the atlas says about one library."""
    entry = {"name": name, "library": library.get("library", name),
             "package": library.get("package", ""), "version": version,
             "build": library.get("build", ""), "adapter": f"{name}/{library.get('adapter', '')}",
             "docs": documentation(library),
             "mistakes": mistake_rows(name, library, mistake_reports)}
    if report is None:
        return dict(entry, report=False)
    columns = probe_columns(report)
    failing, not_failing, by_convention = weaknesses(report, library, HERE / name)
    diagnosis = report.get("diagnosis") or {}
    conventions = report.get("conventions") or {}
    return dict(entry, report=True, via=report.get("via", ""), seed=report.get("seed"),
                samples=report.get("samples"), exit_status=report.get("exit_status"),
                provided=sorted(report.get("provided") or []),
                not_provided=sorted(report.get("not_provided") or []),
                axes=columns, conventions_line=conventions.get("line", ""),
                tokens=sorted(conventions.get("tokens") or []),
                unexplained=sorted(conventions.get("unexplained") or []),
                verdict={"kind": diagnosis.get("kind", ""), "line": diagnosis.get("line", ""),
                         "short": short_verdict(diagnosis.get("line", "")),
                         "named": list(diagnosis.get("named") or [])},
                weaknesses=failing, stated_not_failing=not_failing,
                unconfirmed=[w["check"] for w in failing if not w["confirmed"]],
                explained_by_conventions=by_convention,
                disagreements=disagreements(name, library, columns))


def cell(text):
    """Text made safe for one Markdown table cell."""
    return str(text).replace("|", "\\|").replace("\n", " ")


def number(x):
    """A number in two significant digits (anything else as it is)."""
    return f"{x:.2g}" if isinstance(x, (int, float)) and not isinstance(x, bool) else str(x)


def weakness_count(e):
    """The table's count: failing checks, those that are rounding alone apart."""
    rounding = sum(w["rounding_alone"] for w in e["weaknesses"])
    return f"{len(e['weaknesses']) - rounding}" + (f" (+{rounding} rounding)" if rounding else "")


def markdown(atlas):
    entries = atlas["libraries"]
    seeds = sorted({f"seed {e['seed']}, {e['samples']} samples" for e in entries if e["report"]})
    out = ["# The conventions atlas", "",
           "Generated by `differential/check/atlas/make_atlas.py` from the reports of "
           "`ctest --test-dir build/release -L atlas` (transforms_check's default check, "
           f"{'; '.join(seeds) or 'no reports'}) and every `atlas/<library>/library.json`: "
           "do not edit by hand. What the atlas is and how to regenerate it: "
           "[../atlas/README.md](../atlas/README.md).", "",
           "Each cell is what the probes found at the ABI boundary, through the library's "
           "adapter, in [CONVENTIONS.md](../CONVENTIONS.md)'s values: the ABI's value where "
           f"they found it, `{NONE}` where no function the probes could fit shows the axis, "
           "\"v in f\" for a function off the vote. sign: the functions whose quaternion "
           "answers are canonicalised to w >= 0 (empty: none). What the documentation says "
           "beside each axis, and the witnesses, are in each library's section.", ""]
    heads = [h for _, h, _ in COLUMNS]
    out += ["| library | version | scalar | provided | " + " | ".join(heads)
            + " | verdict | weaknesses |",
            "| --- | --- | --- | ---: | " + " | ".join("---" for _ in heads) + " | --- | ---: |"]
    for e in entries:
        link = f"[{e['name']}](#{e['name']})"
        if not e["report"]:
            out.append(f"| {link} | {cell(e['version'])} | {e['build']} | no report | "
                       + " | ".join("" for _ in heads) + " | no report | |")
            continue
        cells = [cell(e["axes"][key]["cell"]) for key, _, _ in COLUMNS]
        out.append(f"| {link} | {cell(e['version'])} | {e['build']} | {len(e['provided'])} | "
                   + " | ".join(cells) + f" | {cell(e['verdict']['short'])} | "
                   f"{weakness_count(e)} |")
    out += ["", "## Failing checks without a confirming test", "",
            "A failing check of a correct glue is a weakness of the library, stated in "
            "library.json and shown by a test on the library alone (weakness_test), or "
            "single-precision rounding alone; one that is neither is listed here "
            "(and marked unconfirmed in its library's section).", ""]
    if atlas["unconfirmed"]:
        out += [f"- **{u['library']}**: `{u['check']}`" for u in atlas["unconfirmed"]]
    else:
        out.append("None.")
    out += ["", "## Documentation against the probes", "",
            "An axis whose documentation, read through the glue, predicts another value than "
            "the probes found (the prediction is the ABI's value where the glue crosses the "
            "documented convention, library.json's \"value\" otherwise).", ""]
    if atlas["disagreements"]:
        for d in atlas["disagreements"]:
            out.append(f"- **{d['library']}**, `{d['axis']}`: the documentation predicts "
                       f"`{d['documented']}`, the probes found `{d['probes']}`. It says: "
                       f"{d['says']} ({d['where']}). Explanation: {d['explanation']}.")
    else:
        out.append("None.")
    out += ["", "## Glue mistakes", "",
            "Each library's plausible glue mistakes (library.json \"mistakes\"), built or "
            "chosen by `TC_MISTAKE`, run by `atlas/run_mistakes.py`: what the checker named "
            "against what the mistake is expected to be named.", "",
            "| library | mistake | what | expected | named | verdict | outcome |",
            "| --- | --- | --- | --- | --- | --- | --- |"]
    for e in entries:
        for m in e["mistakes"]:
            out.append(f"| {e['name']} | `{m['mistake']}` | {cell(m['what'])} | "
                       f"{cell(' '.join(m['expect']))} | {cell(' '.join(m['named']) or NONE)} | "
                       f"{cell(m['verdict'])} | {cell(m['outcome'])} |")
    out += ["", "## The libraries", ""]
    for e in entries:
        out += library_markdown(e)
    return "\n".join(out).rstrip() + "\n"


def library_markdown(e):
    out = [f"### {e['name']}", "",
           f"{e['library']}; package `{e['package']}` {e['version']}, {e['build']} build; "
           f"adapter [`{e['adapter']}`](../atlas/{e['adapter']}).", ""]
    if not e["report"]:
        return out + ["No report: the test `atlas_" + e["name"] + "` did not write one.", ""]
    out += [f"Provides {len(e['provided'])} functions; not provided: "
            f"{', '.join(e['not_provided']) or 'none'}.", "",
            f"Verdict: {without_prefix(e['verdict']['line']) or NONE}" + (
                f" (exit status {e['exit_status']})" if e["exit_status"] is not None else ""), ""]
    if e["unexplained"]:
        out += [f"No hypothesis fits: {', '.join(e['unexplained'])}.", ""]
    out += ["| axis | the probes found | the documentation says | where |",
            "| --- | --- | --- | --- |"]
    docs = e["docs"]
    for key, heading, doc_keys in COLUMNS:
        says = "; ".join(docs[k]["says"] for k in doc_keys if k in docs)
        where = "; ".join(docs[k]["where"] for k in doc_keys if k in docs)
        found = e["axes"][key]["cell"] or ("none found" if key == "quat_sign" else NONE)
        out.append(f"| {heading} | {cell(found)} | {cell(says)} | "
                   f"{cell(where)} |")
    if "input_normalization" in docs:
        d = docs["input_normalization"]
        out.append(f"| input normalisation | {NONE} | {cell(d['says'])} | {cell(d['where'])} |")
    others = [k for k in docs if k not in AXIS_DOCS]
    if others:
        out += ["", "What the documentation says of single functions:", ""]
        out += [f"- `{k}`: {docs[k].get('says', '')} ({docs[k].get('where', '')})" for k in others]
    rows = [w for w in e["weaknesses"] if not w["rounding_alone"]]
    rounding = [w["check"] for w in e["weaknesses"] if w["rounding_alone"]]
    count = len(e["weaknesses"])
    out += ["", f"Weaknesses: {count} failing check{'s' * (count != 1)}"
            + (f", {len(rounding)} of them single-precision rounding alone" if rounding else "")
            + ("." if not rows else ". The others, " if rounding else ". Each, ")
            + ("with its smallest witness (the first failing sample) and its largest error:"
               if rows else "")]
    if rows:
        out += ["", "| check | first failure: error (allowed) | input | the library's answer | "
                "the true one | failures | largest error (allowed) | confirmed by |",
                "| --- | --- | --- | --- | --- | --- | --- | --- |"]
        for w in rows:
            wit = w["witness"]
            tests = ", ".join(f"`{t['test']}`" + ("" if t["found"] else " (not in weakness_test)")
                              for t in w["tests"]) or "not in library.json"
            if not w["confirmed"]:
                tests = "**unconfirmed**: " + tests
            outcome = "" if w["outcome"] == "fail" else f"{w['outcome']}: "
            first = (f"{number(wit['error'])} ({number(wit.get('allowed'))})" if "error" in wit
                     else NONE)
            out.append(f"| `{w['check']}` | {outcome}{first} | "
                       f"{cell(wit.get('inputs', w['message'] or NONE))} | "
                       f"{cell(wit.get('got', NONE))} | {cell(wit.get('expected', NONE))} | "
                       f"{w['failures']}/{w['samples']} | {number(w['worst_error'])} "
                       f"({number(w['worst_allowed'])}) | {cell(tests)} |")
    if rounding:
        out += ["", "Failing by single-precision rounding alone (a function the probes fit only "
                f"to single precision, worst error within {SINGLE_ROUNDING_RATIO:.0e} times its "
                "bound): " + ", ".join(f"`{c}`" for c in rounding) + "."]
    if e["explained_by_conventions"]:
        out += ["", "Failing checks the conventions explain (not weaknesses): "
                + ", ".join(f"`{c}`" for c in e["explained_by_conventions"]) + "."]
    if e["stated_not_failing"]:
        out += ["", "Stated in library.json, no check failing on its functions: "
                + "; ".join(f"{s['function']}" + (f" (`{s['test']}`)" if s["test"] else "")
                            for s in e["stated_not_failing"]) + "."]
    return out + [""]


def build_atlas(reports, mistake_reports):
    libraries = sorted(p.parent.name for p in HERE.glob("*/library.json"))
    entries = []
    for name in libraries:
        library = read_json(HERE / name / "library.json") or {}
        report = read_json(pathlib.Path(reports) / f"{name}.json")
        version = package_version(library.get("package", "")) if library.get("package") else ""
        entries.append(library_entry(name, library, report, mistake_reports, version))
    return {"schema": SCHEMA, "libraries": entries,
            "disagreements": [d for e in entries for d in e.get("disagreements", [])],
            "unconfirmed": [{"library": e["name"], "check": c}
                            for e in entries for c in e.get("unconfirmed", [])]}


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--reports", required=True, help="the folder of <library>.json reports")
    p.add_argument("--mistake-reports", default="",
                   help="the folder of <library>__<mistake>.json reports (run_mistakes.py)")
    p.add_argument("--out", default="", help="write atlas.md and atlas.json here")
    p.add_argument("--check", action="store_true",
                   help="exit 1, showing a diff, when they differ from the committed copies")
    p.add_argument("--results-file", action="store_true",
                   help="rewrite differential/check/results/atlas.md and atlas.json")
    args = p.parse_args()
    if not pathlib.Path(args.reports).is_dir():
        print(f"make_atlas.py: {args.reports} is no folder", file=sys.stderr)
        return 2
    if not (args.out or args.results_file):
        print("make_atlas.py: nothing to do (give --out and/or --results-file)", file=sys.stderr)
        return 2
    atlas = build_atlas(args.reports, args.mistake_reports)
    texts = {"atlas.md": markdown(atlas),
             "atlas.json": json.dumps(atlas, indent=1, sort_keys=True, ensure_ascii=False) + "\n"}
    folders = [pathlib.Path(args.out)] if args.out else []
    folders += [RESULTS] if args.results_file else []
    for folder in folders:
        folder.mkdir(parents=True, exist_ok=True)
        for file, text in texts.items():
            (folder / file).write_text(text)
    status = 0
    if args.check:
        for file, text in texts.items():
            committed = RESULTS / file
            old = committed.read_text() if committed.exists() else ""
            if old != text:
                status = 1
                sys.stdout.writelines(difflib.unified_diff(
                    old.splitlines(keepends=True), text.splitlines(keepends=True),
                    f"differential/check/results/{file} (committed)", f"{file} (regenerated)"))
        print("make_atlas.py: " + ("the committed atlas is up to date" if status == 0 else
                                   "the committed atlas differs from the reports: regenerate it "
                                   "with --results-file"))
        if atlas["unconfirmed"]:
            status = 1
            print("make_atlas.py: failing checks no test confirms (state the weakness in "
                  "library.json and show it in weakness_test, or fix what fails): "
                  + ", ".join(f"{u['library']} {u['check']}" for u in atlas["unconfirmed"]))
    return status


if __name__ == "__main__":
    sys.exit(main())
