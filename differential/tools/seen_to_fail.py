#!/usr/bin/env python3
"""Shows every differential comparison failing against a deliberately broken toolkit.

For each bug of the mutant catalog that names this script in used_by
(mutants/catalog/*.json), a scratch copy of lib/ with that one change is compiled
(in --work, outside the repository; lib/ itself is never touched) and linked
with the differential suites' own sources, which are then run. A comparison
"caught" a bug if it went over its bound, or, where it expects bit-for-bit
agreement with MuJoCo, if it stopped being bit for bit.

    differential/tools/seen_to_fail.py                       # all bugs, 3000 samples
    differential/tools/seen_to_fail.py --only conjugate-keeps-z # one bug

Prints, and writes to <work>/seen_to_fail.md and .json: each bug and the
comparisons that caught it, each comparison and the bugs that caught it, and
any comparison no bug caught (the script exits 1 if there is one, or if the
unbroken copy fails anything).
"""
import argparse
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
DIFF = REPO / "differential"
SUITES = ["mujoco_quaternion", "mujoco_rotation", "mujoco_kinematics", "mujoco_frame", "eigen_oracle"]

TOOL = "differential/tools/seen_to_fail.py"


def catalog_bugs():
    """The mutant catalog's entries whose used_by names this script (mutants/catalog/*.json):
    (id, file under lib/, text to replace (must occur exactly once), replacement, what it breaks)."""
    bugs = []
    for catalog in sorted((REPO / "mutants" / "catalog").glob("*.json")):
        for entry in json.loads(catalog.read_text())["mutants"]:
            if TOOL in entry.get("used_by", []):
                if not entry["file"].startswith("lib/"):
                    sys.exit(f"seen_to_fail: catalog entry {entry['id']}: {entry['file']} is not under lib/")
                bugs.append((entry["id"], entry["file"][len("lib/"):], entry["find"], entry["replace"], entry["bug"]))
    return bugs


BUGS = catalog_bugs()

CMAKE = r"""
cmake_minimum_required(VERSION 3.25)
project(transforms_seen_to_fail LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
find_package(mujoco REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(GTest REQUIRED)
set(DIFF "@DIFF@")
set(LIB_SOURCES @LIB_SOURCES@)
set(SUITES @SUITES@)

# One build of the harness (support, the reference layer it draws on, and the
# suite objects) per include directory.
file(GLOB REFERENCE_SOURCES ${DIFF}/reference/src/*.cc)
function(harness tag include_dir)
  add_library(support_${tag} STATIC ${DIFF}/support/src/metrics.cc ${DIFF}/support/src/options.cc
    ${DIFF}/support/src/report.cc ${DIFF}/support/src/samples.cc ${REFERENCE_SOURCES})
  target_include_directories(support_${tag} PUBLIC ${DIFF}/support/include ${DIFF}/reference/include
    ${include_dir})
  target_link_libraries(support_${tag} PUBLIC fmt::fmt nlohmann_json::nlohmann_json)
  foreach(suite IN LISTS SUITES)
    add_library(suite_${tag}_${suite} OBJECT ${DIFF}/comparisons/${suite}.cc ${DIFF}/test/${suite}_test.cc
      ${DIFF}/test/differential_main.cc)
    target_include_directories(suite_${tag}_${suite} PRIVATE ${DIFF}/comparisons ${DIFF}/test
      ${DIFF}/adapter/include ${DIFF}/eigen_adapter/include)
    target_link_libraries(suite_${tag}_${suite} PRIVATE support_${tag} mujoco::mujoco Eigen3::Eigen GTest::gtest)
  endforeach()
endfunction()

# A toolkit variant: the pristine objects, except `file` compiled from `copy`.
function(variant name include_dir tag)
  set(objects "")
  set(own "")
  foreach(source IN LISTS LIB_SOURCES)
    if(EXISTS ${CMAKE_SOURCE_DIR}/bugs/${name}/src/${source} OR tag STREQUAL "header_${name}")
      list(APPEND own ${CMAKE_SOURCE_DIR}/bugs/${name}/src/${source})
    else()
      list(APPEND objects $<TARGET_OBJECTS:pristine_${source}>)
    endif()
  endforeach()
  add_library(lib_${name} STATIC ${objects} ${own})
  target_include_directories(lib_${name} PUBLIC ${include_dir})
  # The library's private headers (norm.h, lie_internal.h, ...), unchanged.
  target_include_directories(lib_${name} PRIVATE ${CMAKE_SOURCE_DIR}/pristine/src)
  foreach(suite IN LISTS SUITES)
    add_executable(${name}__${suite} $<TARGET_OBJECTS:suite_${tag}_${suite}>)
    target_link_libraries(${name}__${suite} PRIVATE lib_${name} support_${tag} mujoco::mujoco Eigen3::Eigen
      GTest::gtest Threads::Threads)
  endforeach()
endfunction()

find_package(Threads REQUIRED)
foreach(source IN LISTS LIB_SOURCES)
  add_library(pristine_${source} OBJECT ${CMAKE_SOURCE_DIR}/pristine/src/${source})
  target_include_directories(pristine_${source} PRIVATE ${CMAKE_SOURCE_DIR}/pristine/include
    ${CMAKE_SOURCE_DIR}/pristine/src)
  set_target_properties(pristine_${source} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endforeach()
harness(pristine ${CMAKE_SOURCE_DIR}/pristine/include)
variant(unbroken ${CMAKE_SOURCE_DIR}/pristine/include pristine)
@VARIANTS@
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--work", type=Path, default=Path("/tmp/transforms_seen_to_fail"))
    ap.add_argument("--samples", type=int, default=3000)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--only", default="", help="comma-separated: run only the bugs whose name contains one of these")
    ap.add_argument("--render", action="store_true",
                    help="only print the tables again from <work>/seen_to_fail.json (no build, no run)")
    args = ap.parse_args()
    if args.render:
        result = json.loads((args.work / "seen_to_fail.json").read_text())
        return render([b for b in BUGS if b[0] in result["catches"]], result, args.work)

    wanted = args.only.split(",")
    bugs = [b for b in BUGS if any(w in b[0] for w in wanted)]
    work = args.work
    work.mkdir(parents=True, exist_ok=True)
    pristine = work / "pristine"
    if pristine.exists():
        shutil.rmtree(pristine)
    shutil.copytree(REPO / "lib" / "include", pristine / "include")
    shutil.copytree(REPO / "lib" / "src", pristine / "src")
    lib_sources = sorted(p.name for p in (pristine / "src").glob("*.cc"))

    variants = []
    if (work / "bugs").exists():
        shutil.rmtree(work / "bugs")
    for name, rel, old, new, _ in bugs:
        text = (pristine / rel).read_text()
        if text.count(old) != 1:
            sys.exit(f"seen_to_fail: bug {name}: the text to replace occurs {text.count(old)} times in lib/{rel}; "
                     "lib/ has changed, update its catalog entry")
        bug_dir = work / "bugs" / name
        if rel.startswith("include/"):
            # A header bug: the whole toolkit and harness see the changed header.
            shutil.copytree(pristine / "include", bug_dir / "include")
            shutil.copytree(pristine / "src", bug_dir / "src")
            (bug_dir / rel).write_text(text.replace(old, new))
            variants.append(f"harness(header_{name} ${{CMAKE_SOURCE_DIR}}/bugs/{name}/include)\n"
                            f"variant({name} ${{CMAKE_SOURCE_DIR}}/bugs/{name}/include header_{name})")
        else:
            (bug_dir / rel).parent.mkdir(parents=True)
            (bug_dir / rel).write_text(text.replace(old, new))
            variants.append(f"variant({name} ${{CMAKE_SOURCE_DIR}}/pristine/include pristine)")
    # The bug copies of sources include "format.h" from their own folder.
    for name, rel, *_ in bugs:
        if rel.startswith("src/"):
            shutil.copy(pristine / "src" / "format.h", work / "bugs" / name / "src" / "format.h")

    cmake = (CMAKE.replace("@DIFF@", str(DIFF)).replace("@LIB_SOURCES@", " ".join(lib_sources))
             .replace("@SUITES@", " ".join(SUITES)).replace("@VARIANTS@", "\n".join(variants)))
    (work / "CMakeLists.txt").write_text(cmake)
    build = work / "build"
    subprocess.run(["cmake", "-S", str(work), "-B", str(build), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release"],
                   check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", str(build), f"-j{args.jobs}"], check=True, stdout=subprocess.DEVNULL)

    reports = work / "reports"
    if reports.exists():
        shutil.rmtree(reports)
    caught_by = {}       # comparison -> [bug]
    catches = {}         # bug -> [comparison]
    unbroken_failures = []
    for name in ["unbroken"] + [b[0] for b in bugs]:
        catches[name] = []
        for suite in SUITES:
            report = reports / name / f"{suite}.json"
            subprocess.run([str(build / f"{name}__{suite}"), f"--samples={args.samples}", f"--seed={args.seed}",
                            f"--report={report}", "--gtest_brief=1"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=600)
            if not report.exists():
                catches[name].append(f"{suite} (crashed: no report)")
                continue
            for c in json.loads(report.read_text())["comparisons"]:
                caught_by.setdefault(c["name"], [])
                over = not c["passed"]
                not_bitwise = c["bit_identical_expected"] and c["worst_ulps"] != 0
                if over or not_bitwise:
                    how = c["name"] if over else c["name"] + " (bit identity only)"
                    if name == "unbroken":
                        unbroken_failures.append(how)
                    else:
                        catches[name].append(how)
                        caught_by[c["name"]].append(name if over else name + " (bit identity)")

    result = {"seed": args.seed, "samples": args.samples, "catches": catches, "caught_by": caught_by,
              "unbroken_failures": unbroken_failures}
    (work / "seen_to_fail.json").write_text(json.dumps(result, indent=2) + "\n")
    return render(bugs, result, work)


def cell(text):
    """A Markdown table cell: a pipe would end it, even inside backticks."""
    return text.replace("|", "\\|")


def render(bugs, result, work):
    catches, caught_by, unbroken_failures = result["catches"], result["caught_by"], result["unbroken_failures"]
    seed, samples = result["seed"], result["samples"]
    lines = [f"# Seen to fail: {len(bugs)} deliberate bugs, seed {seed}, {samples} random samples",
             "", f"command: differential/tools/seen_to_fail.py --samples {samples} --seed {seed}", "",
             "| bug | what it breaks | comparisons over their bound |", "|---|---|---|"]
    for name, rel, _, _, what in bugs:
        lines.append(f"| `{name}` (lib/{rel}) | {cell(what)} | {len(catches[name])}: " +
                     ", ".join(f"`{c}`" for c in catches[name]) + " |")
    lines += ["", "| comparison | caught by |", "|---|---|"]
    for comparison, names in caught_by.items():
        lines.append(f"| `{comparison}` | " + (", ".join(f"`{n}`" for n in names) or "**nothing**") + " |")
    uncaught = [c for c, names in caught_by.items() if not names]
    lines += ["", f"unbroken copy: {'passes everything' if not unbroken_failures else 'FAILS ' + ', '.join(unbroken_failures)}",
              f"comparisons no bug caught: {', '.join(uncaught) if uncaught else 'none'}"]
    text = "\n".join(lines) + "\n"
    print(text)
    (work / "seen_to_fail.md").write_text(text)
    return 1 if uncaught or unbroken_failures else 0


if __name__ == "__main__":
    sys.exit(main())
