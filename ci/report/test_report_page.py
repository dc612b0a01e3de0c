"""The harness report page in a real browser (headless chromium), against its JSON.

    test_report_page.py --report transforms_harness_report --summary transforms_harness_summary
        --demo transforms_demo --differential-run differential_run --bench-plot plot.svg
        --work DIR --screenshots DIR

Makes the inputs the main job would have, as far as a test can afford them: a
suites.tsv, a real (short) differential run's report, a real demo run, and a small
kill matrix in the mutation suite's schema (the real one takes the whole mutation suite).
Writes the text summary and the HTML report from them, then checks in the browser:
  - at 1280 x 800 the page is no wider than the window (a wide table scrolls in its own
    box), no number breaks across lines, and the benchmark's path is given relative to
    the page (not the path of the machine that wrote it);
  - the page renders every section (suites, differential, kill matrix, benchmark plot,
    demo with its picture, live figure link), with no console errors or warnings;
  - every number on it equals the JSON's (this script reads and aggregates the JSON
    itself), and the text summary prints the same;
  - a screenshot is saved.
Ends with "N passed, N failed".
"""

import argparse
import json
import os
import shutil
import subprocess
import sys

import chromium
from selenium.webdriver.common.by import By

SECTIONS = ("suites", "differential", "kill-matrix", "bench", "demo", "live")
LIVE_HREF = "demo/live.html"
SUITES = [("unit", "PASS", 12, 12, 1.4), ("property", "FAIL", 59, 60, 31.2),
          ("browser", "PASS", 2, 2, 95.0)]


def id_of(text):
    return "".join(c if c.isascii() and c.isalnum() else "-" for c in text)


# The real kill matrix has a column per suite, about this many: wider than a laptop's
# window.
EXTRA_SUITES = 60
# A laptop's window, where the page must fit.
LAPTOP = (1280, 800)


def kill_matrix():
    """A kill matrix in the schema transforms.kill_matrix/1 (mutants/driver/report.cc):
    five mutants, as many suites as the real one (the extra ones survive every mutant)."""
    suites = [{"name": "unit_frame_test", "label": "unit"},
              {"name": "properties_frame", "label": "property"},
              {"name": "differential_mujoco_frame_test", "label": "differential"}]
    suites += [{"name": f"unit_extra_{i:02d}_test", "label": "unit"} for i in range(EXTRA_SUITES)]
    mutants = [
        {"id": "compose-order", "kind": "chapter", "outcome": "killed", "signature_ok": True,
         "scene": {"compose_order": 0.09122, "compose_rotation_bit_identical": True}},
        {"id": "quat-convention", "kind": "chapter", "outcome": "killed", "signature_ok": False,
         "scene": {"quat_convention": 0.097297}},
        {"id": "matrix-transposed", "kind": "classic", "outcome": "survived",
         "signature_ok": True, "scene": {}},
        {"id": "normalize-squared-norm", "kind": "classic", "outcome": "crashed",
         "signature_ok": True, "scene": {}},
        {"id": "conjugate-flips-w", "kind": "classic", "outcome": "equivalent",
         "signature_ok": True, "scene": {}},
    ]
    matrix = {
        "compose-order": {"unit_frame_test": "killed", "properties_frame": "killed",
                          "differential_mujoco_frame_test": "survived"},
        "quat-convention": {"unit_frame_test": "killed", "properties_frame": "survived",
                            "differential_mujoco_frame_test": "killed"},
        "matrix-transposed": {"unit_frame_test": "survived", "properties_frame": "survived",
                              "differential_mujoco_frame_test": "survived"},
        "normalize-squared-norm": {"unit_frame_test": "crashed", "properties_frame": "killed",
                                   "differential_mujoco_frame_test": "hung"},
        "conjugate-flips-w": {"unit_frame_test": "survived", "properties_frame": "survived",
                              "differential_mujoco_frame_test": "survived"},
    }
    for row in matrix.values():
        row.update({suite["name"]: "survived" for suite in suites[3:]})
    return {"schema": "transforms.kill_matrix/1", "passed": False, "suites": suites,
            "mutants": mutants, "matrix": matrix,
            "score": {"mutants": 5, "killed": 2, "crashed": 1, "hung": 0, "survived": 1,
                      "equivalent": 1, "score": 3 / 4}}


def aggregate(folder):
    """The differential reports' comparisons, per (name, library): what the page shows."""
    rows = {}
    for name in sorted(os.listdir(folder)):
        if not name.endswith(".json"):
            continue
        for c in chromium.read_json(os.path.join(folder, name)).get("comparisons", []):
            key = (c["name"], c["library"])
            row = rows.setdefault(key, {"samples": 0, "fraction": 0.0, "case": None,
                                        "worst": 0.0, "passed": True})
            row["samples"] += c.get("samples", 0)
            row["worst"] = max(row["worst"], c.get("worst_absolute", 0.0))
            row["passed"] = row["passed"] and c.get("passed", False)
            if c.get("worst_fraction_of_bound", 0.0) >= row["fraction"]:
                row["fraction"] = c.get("worst_fraction_of_bound", 0.0)
                row["case"] = c.get("worst_fraction_of_bound_case", row["case"])
    return rows


def make_inputs(args):
    work = args.work
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(os.path.join(work, "differential"))
    with open(os.path.join(work, "suites.tsv"), "w", encoding="utf-8") as f:
        for line in SUITES:
            f.write("\t".join(str(x) for x in line) + "\n")
    subprocess.run([args.differential_run, "--samples", "200", "--jobs", "1", "--report",
                    os.path.join(work, "differential", "run.json")], check=True,
                   stdout=subprocess.DEVNULL)
    with open(os.path.join(work, "kill_matrix.json"), "w", encoding="utf-8") as f:
        json.dump(kill_matrix(), f, indent=2)
    subprocess.run([args.demo, "--samples", "64", "--out", os.path.join(work, "demo")],
                   check=True, stdout=subprocess.DEVNULL)
    inputs = ["--suites", os.path.join(work, "suites.tsv"),
              "--differential", os.path.join(work, "differential"),
              "--kill-matrix", os.path.join(work, "kill_matrix.json"),
              "--demo", os.path.join(work, "demo", "metrics.json")]
    summary = subprocess.run([args.summary] + inputs, capture_output=True, text=True)
    report = subprocess.run([args.report, "--out", os.path.join(work, "report.html"),
                             "--bench-plot", args.bench_plot, "--live-figure", LIVE_HREF] + inputs,
                            capture_output=True, text=True)
    return summary, report


def run(args):
    checks = chromium.Checks()
    summary, report = make_inputs(args)
    checks.check("the text summary runs", summary.returncode == 0, summary.stderr.strip())
    checks.check("the report runs", report.returncode == 0, report.stderr.strip())
    page = os.path.join(args.work, "report.html")
    if not os.path.exists(page):
        return checks.close()

    driver = chromium.start()
    try:
        chromium.set_viewport(driver, *LAPTOP)
        driver.get("file://" + os.path.abspath(page))
        problems = chromium.console_problems(driver)
        width = driver.execute_script("return document.documentElement.scrollWidth")
        checks.check(f"at {LAPTOP[0]} x {LAPTOP[1]} the page is no wider than the window",
                     width <= LAPTOP[0], f"{width} px wide")
        broken = driver.execute_script("""
          const range = document.createRange();
          return [...document.querySelectorAll('td')].filter(td => /\\d/.test(td.textContent))
            .filter(td => { range.selectNodeContents(td);
                            return new Set([...range.getClientRects()].map(r => Math.round(r.top))).size > 1; })
            .map(td => td.textContent);""")
        checks.check("no number breaks across lines", not broken, f"broken: {broken[:5]}")
        shown = driver.find_element(By.CSS_SELECTOR, "#bench p").text
        path = next((w.rstrip(".,") for w in shown.split() if w.rstrip(".,").endswith(".svg")), "")
        resolved = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(page)), path))
        checks.check("the benchmark's path is relative to the page",
                     path and not os.path.isabs(path) and resolved == os.path.abspath(args.bench_plot),
                     f"{path!r} -> {resolved}")
        chromium.viewport_screenshot(driver, args.screenshots, "report-1280x800")
        driver.execute_script("document.getElementById('kill-matrix').scrollIntoView()")
        chromium.viewport_screenshot(driver, args.screenshots, "report-1280x800-kill-matrix")
        driver.execute_script("window.scrollTo(0, 0)")
        checks.check("no console errors or warnings", not problems, str(problems))
        for section in SECTIONS:
            found = driver.find_elements(By.ID, section)
            checks.check(f"section {section} renders", bool(found) and found[0].is_displayed()
                         and found[0].size["height"] > 0 and
                         not found[0].find_elements(By.CLASS_NAME, "missing"))
        for image in ("bench-plot", "demo-picture"):
            loaded = driver.execute_script(
                "const i = document.getElementById(arguments[0]);"
                "return i !== null && i.complete && i.naturalWidth > 0", image)
            checks.check(f"picture {image} is drawn", loaded)
        link = driver.find_elements(By.ID, "live-link")
        checks.check("the live figure is linked",
                     bool(link) and link[0].get_attribute("href").endswith(LIVE_HREF))

        def value(cell_id):
            cells = driver.find_elements(By.ID, cell_id)
            return float(cells[0].get_attribute("data-value")) if cells else None

        def text(cell_id):
            cells = driver.find_elements(By.ID, cell_id)
            return cells[0].text if cells else None

        # Suites.
        ok = all(text(f"suite-{id_of(label)}-status") == status and
                 value(f"suite-{id_of(label)}-passed") == passed and
                 value(f"suite-{id_of(label)}-total") == total and
                 value(f"suite-{id_of(label)}-seconds") == seconds
                 for label, status, passed, total, seconds in SUITES)
        checks.check("suites: every line of suites.tsv", ok)

        # Differential: aggregated here, from the JSON.
        rows = aggregate(os.path.join(args.work, "differential"))
        wrong = []
        for (name, library), row in rows.items():
            base = f"diff-{id_of(library)}-{id_of(name)}"
            case = row["case"] or {}
            expected = {"samples": row["samples"], "fraction": row["fraction"],
                        "error": case.get("absolute", row["worst"]),
                        "allowed": case.get("allowed", 0.0)}
            for key, number in expected.items():
                if value(f"{base}-{key}") != number:
                    wrong.append(f"{base}-{key}: page {value(f'{base}-{key}')}, JSON {number}")
            if text(f"{base}-passed") != ("within bound" if row["passed"] else "FAILED"):
                wrong.append(f"{base}-passed")
        checks.check(f"differential: {len(rows)} comparisons equal the JSON's",
                     bool(rows) and not wrong, "; ".join(wrong[:5]))
        shown_rows = len(driver.find_elements(By.CSS_SELECTOR, "#differential tr[id^=diff-]"))
        checks.check("differential: one row per comparison", shown_rows == len(rows),
                     f"{shown_rows} rows, {len(rows)} in the JSON")

        # Kill matrix.
        matrix = chromium.read_json(os.path.join(args.work, "kill_matrix.json"))
        wrong = []
        # Every cell's classes in one call (one call per cell takes ~0.1 s each).
        classes = driver.execute_script(
            "const out = {}; for (const td of document.querySelectorAll('td[id^=cell-]'))"
            " out[td.id] = td.className; return out;")
        for mutant, row in matrix["matrix"].items():
            for suite, cell in row.items():
                found = classes.get(f"cell-{id_of(mutant)}--{id_of(suite)}")
                if found is None or cell not in found.split():
                    wrong.append(f"{mutant} x {suite}")
        for m in matrix["mutants"]:
            base = f"mutant-{id_of(m['id'])}"
            if text(f"{base}-outcome") != m["outcome"]:
                wrong.append(f"{base}-outcome")
            if text(f"{base}-signature") != ("matches" if m["signature_ok"] else "MISMATCH"):
                wrong.append(f"{base}-signature")
            key = m["id"].replace("-", "_")
            if m["kind"] == "chapter" and key in m["scene"] and \
                    value(f"{base}-scene-error") != m["scene"][key]:
                wrong.append(f"{base}-scene-error")
        score = matrix["score"]
        caught = score["killed"] + score["crashed"] + score["hung"]
        countable = score["mutants"] - score["equivalent"]
        if (value("score-caught"), value("score-countable"), value("score-value"),
                value("score-survived")) != (caught, countable, score["score"], score["survived"]):
            wrong.append("score")
        checks.check("kill matrix: every cell, outcome, signature, scene error and the score",
                     not wrong, "; ".join(wrong[:5]))

        # Demo.
        metrics = chromium.read_json(os.path.join(args.work, "demo", "metrics.json"))
        wrong = [f"{key}[{i}]" for key in ("pusher_in_tee", "pusher_recovered")
                 for i, x in enumerate(metrics[key])
                 if value(f"demo-{id_of(key)}-{i}") != x]
        wrong += [key for key in ("quat_multiply_max_err", "quat_to_matrix_max_err",
                                  "rotate_vector_max_err", "frame_roundtrip_max_err")
                  if value(f"demo-{id_of(key)}") != metrics[key]]
        checks.check("demo: pusher and residuals equal metrics.json", not wrong, ", ".join(wrong))

        # The text summary prints the same numbers from the same files.
        text_summary = summary.stdout
        score_line = f"mutation score {caught}/{countable} ({100 * score['score']:.1f}%)"
        pusher = "[" + ", ".join(f"{x:.4f}" for x in metrics["pusher_in_tee"]) + "]"
        checks.check("the text summary agrees (score, pusher)",
                     score_line in text_summary and pusher in text_summary,
                     f"looked for '{score_line}' and '{pusher}'")
        print("screenshot:", chromium.screenshot(driver, args.screenshots, "report"))
    finally:
        chromium.stop(driver)
    return checks.close()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for flag in ("--report", "--summary", "--demo", "--differential-run", "--bench-plot",
                 "--work", "--screenshots"):
        parser.add_argument(flag, required=True)
    sys.exit(run(parser.parse_args()))


if __name__ == "__main__":
    main()
