#!/usr/bin/env python3
"""Shows every differential comparison failing against a deliberately broken toolkit.

For each bug below, a scratch copy of lib/ with that one change is compiled
(in --work, outside the repository; lib/ itself is never touched) and linked
with the differential suites' own sources, which are then run. A comparison
"caught" a bug if it went over its bound, or, where it expects bit-for-bit
agreement with MuJoCo, if it stopped being bit for bit.

    differential/tools/seen_to_fail.py                       # all bugs, 3000 samples
    differential/tools/seen_to_fail.py --only quat_conjugate # one bug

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

# (name, file under lib/, text to replace (must occur exactly once), replacement, what it breaks)
BUGS = [
    ("multiply_y_cross_sign", "src/quaternion.cc",
     "a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,",
     "a.w * b.y + a.x * b.z + a.y * b.w - a.z * b.x,",
     "quat_multiply: the cross term of y reversed"),
    ("conjugate_keeps_z", "src/quaternion.cc",
     "return Quaternion{q.w, -q.x, -q.y, -q.z};",
     "return Quaternion{q.w, -q.x, -q.y, q.z};",
     "quat_conjugate: z not negated"),
    ("normalize_threshold_1e-12", "src/quaternion.cc",
     "if (n < kMinNorm) return Quaternion::identity();",
     "if (n < 1e-12) return Quaternion::identity();",
     "normalize: zero threshold 1e-12 instead of mjMINVAL"),
    ("quat_norm_squared", "src/quaternion.cc",
     "double quat_norm(const Quaternion& q) { return std::sqrt(quat_dot(q, q)); }",
     "double quat_norm(const Quaternion& q) { return quat_dot(q, q); }",
     "quat_norm: the squared norm"),
    ("quat_dot_drops_z", "src/quaternion.cc",
     "return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;",
     "return a.w * b.w + a.x * b.x + a.y * b.y;",
     "quat_dot: z term lost"),
    ("norm_drops_z", "src/vector.cc",
     "double norm(const Vec3& v) { return std::sqrt(dot(v, v)); }",
     "double norm(const Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y); }",
     "norm: z lost (and everything built on it)"),
    ("normalize3_fallback_z", "src/vector.cc",
     "if (n < kMinNorm) return Vec3{1.0, 0.0, 0.0};",
     "if (n < kMinNorm) return Vec3{0.0, 0.0, 1.0};",
     "normalize3: tiny vectors fall back to +z, not MuJoCo's +x"),
    ("mat3_product_transposed_b", "src/vector.cc",
     "result(r, c) = a(r, 0) * b(0, c) + a(r, 1) * b(1, c) + a(r, 2) * b(2, c);",
     "result(r, c) = a(r, 0) * b(c, 0) + a(r, 1) * b(c, 1) + a(r, 2) * b(c, 2);",
     "Mat3 product: a * b^T"),
    ("transpose_is_identity", "src/vector.cc",
     "for (int c = 0; c < 3; ++c) result(r, c) = a(c, r);",
     "for (int c = 0; c < 3; ++c) result(r, c) = a(r, c);",
     "transpose: returns its input"),
    ("cross_x_sign", "include/transforms/vector.h",
     "return {a.y * b.z - a.z * b.y,",
     "return {a.z * b.y - a.y * b.z,",
     "cross (header, constexpr): x component negated"),
    ("dot_drops_z", "include/transforms/vector.h",
     "constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }",
     "constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y; }",
     "dot (header, constexpr): z lost"),
    ("to_wxyz_writes_xyzw", "include/transforms/quaternion.h",
     "constexpr std::array<double, 4> to_wxyz(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }",
     "constexpr std::array<double, 4> to_wxyz(const Quaternion& q) { return {q.x, q.y, q.z, q.w}; }",
     "to_wxyz (header): the chapter's bug #1, [x, y, z, w] handed over as [w, x, y, z]"),
    ("quat_to_matrix_01_sign", "src/rotation.cc",
     "      1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),\n      2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),\n      2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y),\n  }};\n}",
     "      1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z + w * y),\n      2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),\n      2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y),\n  }};\n}",
     "quat_to_matrix: entry (0, 1) with +wz"),
    ("mat2quat_w_branch_x_sign", "src/rotation.cc",
     "q.x = k * (r(2, 1) - r(1, 2));",
     "q.x = k * (r(1, 2) - r(2, 1));",
     "matrix_to_quat: trace > 0 branch, x from r12 - r21"),
    ("mat2quat_y_branch_z_sign", "src/rotation.cc",
     "q.z = k * (r(1, 2) + r(2, 1));\n  } else {",
     "q.z = k * (r(1, 2) - r(2, 1));\n  } else {",
     "matrix_to_quat: y-largest branch (rotations near pi), z from r12 - r21"),
    ("sandwich_inverse", "src/rotation.cc",
     "quat_multiply(quat_multiply(q, pure), quat_conjugate(q));",
     "quat_multiply(quat_multiply(quat_conjugate(q), pure), q);",
     "rotate_vector: q* v q, the inverse rotation"),
    ("rotate_fast_t_x_sign", "src/rotation.cc",
     "const Vec3 t{q.w * v.x + u.y * v.z - u.z * v.y,",
     "const Vec3 t{q.w * v.x - u.y * v.z + u.z * v.y,",
     "rotate_vector_fast (and every Frame operation): w v - u x v in x"),
    ("rotate_fast_reassociated", "src/rotation.cc",
     "return Vec3{v.x + 2.0 * (u.y * t.z - u.z * t.y),",
     "return Vec3{(v.x + 2.0 * (u.y * t.z)) - 2.0 * (u.z * t.y),",
     "rotate_vector_fast: the same value, rounded differently (only bit-identity can see it)"),
    ("rotate_by_matrix_columns", "src/rotation.cc",
     "return Vec3{dot(r.row(0), v), dot(r.row(1), v), dot(r.row(2), v)};\n}\n\nVec3 rotate_by_matrix_transpose",
     "return Vec3{dot(r.column(0), v), dot(r.column(1), v), dot(r.column(2), v)};\n}\n\nVec3 rotate_by_matrix_transpose",
     "rotate_by_matrix: R^T v"),
    ("rotate_by_matrix_transpose_rows", "src/rotation.cc",
     "return Vec3{dot(r.column(0), v), dot(r.column(1), v), dot(r.column(2), v)};",
     "return Vec3{dot(r.row(0), v), dot(r.row(1), v), dot(r.row(2), v)};",
     "rotate_by_matrix_transpose: R v"),
    ("axis_angle_sin_full_angle", "src/rotation.cc",
     "const double s = std::sin(half);",
     "const double s = std::sin(angle);",
     "axis_angle_to_quat: sin of the full angle"),
    ("yaw_full_angle_cos", "src/rotation.cc",
     "return Quaternion{std::cos(0.5 * yaw), 0.0, 0.0, std::sin(0.5 * yaw)};",
     "return Quaternion{std::cos(yaw), 0.0, 0.0, std::sin(0.5 * yaw)};",
     "yaw_quaternion: cos of the full angle"),
    ("z_to_vec_atan2_swapped", "src/rotation.cc",
     "const double angle = std::atan2(sin_angle, direction.z);",
     "const double angle = std::atan2(direction.z, sin_angle);",
     "quat_z_to_vec: atan2 arguments swapped"),
    ("z_to_vec_antiparallel_about_y", "src/rotation.cc",
     "return direction.z < 0.0 ? Quaternion{0.0, 1.0, 0.0, 0.0} : Quaternion::identity();",
     "return direction.z < 0.0 ? Quaternion{0.0, 0.0, 1.0, 0.0} : Quaternion::identity();",
     "quat_z_to_vec: -z turned about +y, not MuJoCo's +x"),
    ("mul_quat_axis_yz_swapped", "src/kinematics.cc",
     "return quat_multiply(q, Quaternion{0.0, axis.x, axis.y, axis.z});",
     "return quat_multiply(q, Quaternion{0.0, axis.x, axis.z, axis.y});",
     "mul_quat_axis: axis y and z swapped (and deriv_quat with it)"),
    ("quat_to_vel_times_dt", "src/kinematics.cc",
     "return (angle / dt) * axis;",
     "return (angle * dt) * axis;",
     "quat_to_vel: multiplies by dt"),
    ("quat_to_vel_no_wrap", "src/kinematics.cc",
     "  if (angle > std::numbers::pi) angle -= 2.0 * std::numbers::pi;\n",
     "",
     "quat_to_vel (and sub_quat): the long way round past pi"),
    ("sub_quat_world_frame", "src/kinematics.cc",
     "return quat_to_vel(quat_multiply(quat_conjugate(qb), qa), 1.0);\n}",
     "return quat_to_vel(quat_multiply(qa, quat_conjugate(qb)), 1.0);\n}",
     "sub_quat: qa qb*, the difference in the world frame"),
    ("deriv_quat_no_half", "src/kinematics.cc",
     "return Quaternion{0.5 * product.w, 0.5 * product.x, 0.5 * product.y, 0.5 * product.z};",
     "return product;",
     "deriv_quat: the 1/2 lost"),
    ("quat_integrate_ignores_dt", "src/kinematics.cc",
     "axis_angle_to_quat(axis, scale * speed)",
     "axis_angle_to_quat(axis, speed)",
     "quat_integrate: the time step ignored"),
    ("quat_integrate_normalizes_first", "src/kinematics.cc",
     "return normalize(quat_multiply(q, axis_angle_to_quat(axis, scale * speed)));",
     "return quat_multiply(normalize(q), axis_angle_to_quat(axis, scale * speed));",
     "quat_integrate: the pre-52b97fa order (q normalised before the product)"),
    ("transform_point_translate_first", "src/frame.cc",
     "return rotate_vector_fast(rotation_, p_b) + translation_;",
     "return rotate_vector_fast(rotation_, p_b + translation_);",
     "Frame::transform_point: translate, then rotate"),
    ("transform_vector_translates", "src/frame.cc",
     "Vec3 Frame::transform_vector(const Vec3& v_b) const { return rotate_vector_fast(rotation_, v_b); }",
     "Vec3 Frame::transform_vector(const Vec3& v_b) const { return rotate_vector_fast(rotation_, v_b) + translation_; }",
     "Frame::transform_vector: a direction translated like a point"),
    ("inverse_point_adds_t", "src/frame.cc",
     "return rotate_vector_fast(quat_conjugate(rotation_), p_a - translation_);",
     "return rotate_vector_fast(quat_conjugate(rotation_), p_a + translation_);",
     "Frame::inverse_transform_point: p + t"),
    ("compose_order", "src/frame.cc",
     "return Frame(quat_multiply(rotation_, b_from_c.rotation_), transform_point(b_from_c.translation_));",
     "return Frame(quat_multiply(b_from_c.rotation_, rotation_), transform_point(b_from_c.translation_));",
     "Frame::compose: rotations multiplied in the reversed order (the chapter's bug #2, rotation half)"),
    ("compose_translation_unrotated", "src/frame.cc",
     "return Frame(quat_multiply(rotation_, b_from_c.rotation_), transform_point(b_from_c.translation_));",
     "return Frame(quat_multiply(rotation_, b_from_c.rotation_), translation_ + b_from_c.translation_);",
     "Frame::compose: translations added without rotating"),
    ("inverse_negates_translation", "src/frame.cc",
     "return Frame(inverse_rotation, -rotate_vector_fast(inverse_rotation, translation_));",
     "return Frame(inverse_rotation, -translation_);",
     "Frame::inverse: -t, not -R^T t (the chapter's point-vs-frame family)"),
    ("inverse_keeps_rotation", "src/frame.cc",
     "return Frame(inverse_rotation, -rotate_vector_fast(inverse_rotation, translation_));",
     "return Frame(rotation_, -rotate_vector_fast(inverse_rotation, translation_));",
     "Frame::inverse: rotation not inverted"),
    ("quat_exp_series_sign", "src/lie.cc",
     "sin_half_over_angle = 0.5 - angle * angle / 48.0;",
     "sin_half_over_angle = 0.5 + angle * angle / 48.0;",
     "quat_exp: small-angle series with the wrong sign (relative 4e-14 at 1e-6 rad)"),
    ("quat_exp_full_angle_cos", "src/lie.cc",
     "return Quaternion{std::cos(0.5 * angle), sin_half_over_angle * r.x,",
     "return Quaternion{std::cos(angle), sin_half_over_angle * r.x,",
     "quat_exp: cos of the full angle"),
    ("quat_log_half_angle", "src/lie.cc",
     "const double angle = 2.0 * std::atan2(sin_half, p.w);",
     "const double angle = std::atan2(sin_half, p.w);",
     "quat_log: the half angle"),
    ("slerp_from_the_wrong_end", "src/lie.cc",
     "return quat_multiply(a, quat_exp(t * quat_log(a_to_b)));",
     "return quat_multiply(a, quat_exp((1.0 - t) * quat_log(a_to_b)));",
     "slerp: t measured from b"),
    ("angular_distance_no_abs", "src/lie.cc",
     "return 2.0 * std::atan2(norm(d.vec()), std::fabs(d.w));",
     "return 2.0 * std::atan2(norm(d.vec()), d.w);",
     "angular_distance: q and -q apart"),
]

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

# One build of the harness (support + suite objects) per include directory.
function(harness tag include_dir)
  add_library(support_${tag} STATIC ${DIFF}/support/src/metrics.cc ${DIFF}/support/src/options.cc
    ${DIFF}/support/src/report.cc ${DIFF}/support/src/samples.cc)
  target_include_directories(support_${tag} PUBLIC ${DIFF}/support/include ${include_dir})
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
                     "lib/ has changed, update the bug")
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
