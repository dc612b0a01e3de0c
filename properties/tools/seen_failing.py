"""Seen failing: every property against deliberately broken toolkits.

Builds a scratch project (never touching lib/): a copy of lib/src, one variant
library per bug -- each TRANSFORMS_MUTANT_* block already guarded in lib/src,
plus the text edits listed below applied to a copy -- and links the property
test objects of an existing build (cmake --build <build> --target
properties_<unit>) against each. With --run it builds, runs every suite against
every variant and prints, per bug, the properties that failed and, per
property, the bugs it caught. The shrunk counterexamples are in
<scratch>/out/<bug>/<unit>.txt. README.md ("Seen failing") was written from a
run of this script.

  python3 properties/tools/seen_failing.py --run
"""
import argparse, pathlib, re, shutil, subprocess, sys

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument('--repo', default='/work/main', help='the checkout (its lib/src is copied, never edited)')
parser.add_argument('--build', default='/work/main/build-props', help='build folder with the property test objects')
parser.add_argument('--scratch', default='/tmp/props-bugs', help='scratch folder for the copies, libraries and logs')
parser.add_argument('--run', action='store_true', help='also build every variant, run every suite, print the matrix')
args = parser.parse_args()
root = pathlib.Path(args.scratch)
root.mkdir(parents=True, exist_ok=True)
src = root / 'src'
if src.exists(): shutil.rmtree(src)
shutil.copytree(pathlib.Path(args.repo) / 'lib' / 'src', src)
files = sorted(p.name for p in src.glob('*.cc'))

# The mutation suite's mutants, as guarded in lib/src.
existing = sorted({m for f in files for m in re.findall(r'defined\(TRANSFORMS_MUTANT_([A-Z0-9_]+)\)', (src / f).read_text())})

# Our own bugs, as text edits of a copy: name -> (file, old text, new text).
R = {}
def bug(name, file, old, new): R[name] = (file, old, new)
bug('HAMILTON_W_TERM', 'quaternion.cc', 'a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,  // x', 'a.w * b.x - a.x * b.w + a.y * b.z - a.z * b.y,')
bug('HAMILTON_NO_CROSS', 'quaternion.cc', '''      a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,  // x
#endif
      a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,  // y
      a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,  // z''', '''      a.w * b.x + a.x * b.w,
#endif
      a.w * b.y + a.y * b.w,
      a.w * b.z + a.z * b.w,''')
bug('HAMILTON_Z_W_SIGN', 'quaternion.cc', 'a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,  // z', 'a.w * b.z + a.x * b.y - a.y * b.x - a.z * b.w,')
bug('CONJUGATE_KEEPS_Z', 'quaternion.cc', 'return Quaternion{q.w, -q.x, -q.y, -q.z};\n}', 'return Quaternion{q.w, -q.x, -q.y, q.z};\n}')
bug('NORMALIZE_ONLY_ZERO_IS_TINY', 'quaternion.cc', '  if (n < kMinNorm) return Quaternion::identity();', '  if (n == 0.0) return Quaternion::identity();')
bug('CHECKED_SKIPS_FINITE', 'quaternion.cc', 'if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) {', 'if (false) {')
bug('CHECKED_THRESHOLD_TOO_HIGH', 'quaternion.cc', '  if (quat_norm(q) < kMinNorm) {', '  if (quat_norm(q) < 1e-12) {')
bug('CANONICAL_W_ONLY', 'quaternion.cc', 'const double lead = q.w != 0.0 ? q.w : q.x != 0.0 ? q.x : q.y != 0.0 ? q.y : q.z;', 'const double lead = q.w;')
bug('NORMALIZE3_SQUARED', 'vector.cc', '  return (1.0 / n) * v;\n}\n\nResult', '  return (1.0 / (n * n)) * v;\n}\n\nResult')
bug('CHECKED3_SKIPS_FINITE', 'vector.cc', 'if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {', 'if (false) {')
bug('CHECKED3_THRESHOLD_TOO_HIGH', 'vector.cc', '  if (n < kMinNorm) {\n    return Error', '  if (n < 1e-12) {\n    return Error')
bug('TRANSPOSE_COPIES', 'vector.cc', 'for (int c = 0; c < 3; ++c) result(r, c) = a(c, r);', 'for (int c = 0; c < 3; ++c) result(r, c) = a(r, c);')
bug('MATRIX_DIAGONAL_MISSING_TWO', 'rotation.cc', '''  return Mat3{{
      1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),''', '''  return Mat3{{
      1.0 - (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),''')
bug('MATRIX_COLUMNS_SWAPPED', 'rotation.cc', '''  return Mat3{{
      1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),
      2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),
      2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y),
  }};
}''', '''  return Mat3{{
      2.0 * (x * y - w * z), 1.0 - 2.0 * (y * y + z * z), 2.0 * (x * z + w * y),
      1.0 - 2.0 * (x * x + z * z), 2.0 * (x * y + w * z), 2.0 * (y * z - w * x),
      2.0 * (y * z + w * x), 2.0 * (x * z - w * y), 1.0 - 2.0 * (x * x + y * y),
  }};
}''')
bug('MATRIX_ABS_W', 'rotation.cc', '  const double w = q.w, x = q.x, y = q.y, z = q.z;', '  const double w = std::fabs(q.w), x = q.x, y = q.y, z = q.z;')
bug('MAT2QUAT_TRACE_BRANCH_ALWAYS', 'rotation.cc', '  if (trace > 0.0) {', '  if (trace > -1.0) {')
bug('SANDWICH_CANONICAL_ONE_SIDE', 'rotation.cc', 'quat_multiply(quat_multiply(q, pure), quat_conjugate(q));', 'quat_multiply(quat_multiply(q, pure), quat_conjugate(canonical(q)));')
bug('SANDWICH_NO_CONJUGATE', 'rotation.cc', 'quat_multiply(quat_multiply(q, pure), quat_conjugate(q));', 'quat_multiply(quat_multiply(q, pure), q);')
bug('SANDWICH_NEGATED', 'rotation.cc', '  return rotated.vec();', '  return -rotated.vec();')
bug('FAST_INVERSE', 'rotation.cc', '''  const Vec3 t{q.w * v.x + u.y * v.z - u.z * v.y,   //
               q.w * v.y + u.z * v.x - u.x * v.z,   //
               q.w * v.z + u.x * v.y - u.y * v.x};''', '''  const Vec3 t{q.w * v.x - u.y * v.z + u.z * v.y,
               q.w * v.y - u.z * v.x + u.x * v.z,
               q.w * v.z - u.x * v.y + u.y * v.x};''')
bug('ROTATE_BY_MATRIX_USES_COLUMNS', 'rotation.cc', '''Vec3 rotate_by_matrix(const Mat3& r, const Vec3& v) {
  return Vec3{dot(r.row(0), v), dot(r.row(1), v), dot(r.row(2), v)};''', '''Vec3 rotate_by_matrix(const Mat3& r, const Vec3& v) {
  return Vec3{dot(r.column(0), v), dot(r.column(1), v), dot(r.column(2), v)};''')
bug('AXIS_ANGLE_W_FROM_SQRT', 'rotation.cc', '  return Quaternion{std::cos(half), s * axis.x, s * axis.y, s * axis.z};\n}', '  return Quaternion{std::sqrt(1.0 - s * s), s * axis.x, s * axis.y, s * axis.z};\n}')
bug('EXP_SERIES_TOO_EARLY', 'lie.cc', 'constexpr double kSeriesAngle = 1e-6;', 'constexpr double kSeriesAngle = 1e-2;')
bug('LOG_HALF_ANGLE', 'lie.cc', '  const double angle = 2.0 * std::atan2(sin_half, p.w);', '  const double angle = std::atan2(sin_half, p.w);')
bug('SLERP_NO_CONJUGATE', 'lie.cc', '  const Quaternion a_to_b = quat_multiply(quat_conjugate(a), b);', '  const Quaternion a_to_b = quat_multiply(a, b);')
bug('SLERP_T_SQUARED', 'lie.cc', 'quat_exp(t * quat_log(a_to_b))', 'quat_exp((t * t) * quat_log(a_to_b))')
bug('DISTANCE_NO_CONJUGATE', 'lie.cc', '''  const Quaternion d = quat_multiply(quat_conjugate(a), b);
  // 2 acos''', '''  const Quaternion d = quat_multiply(a, b);
  // 2 acos''')
bug('QUAT_TO_VEL_TIMES_DT', 'kinematics.cc', '  return (angle / dt) * axis;', '  return (angle * dt) * axis;')
bug('INTEGRATE_WORLD_FRAME', 'kinematics.cc', 'return normalize(quat_multiply(q, axis_angle_to_quat(axis, scale * speed)));', 'return normalize(quat_multiply(axis_angle_to_quat(axis, scale * speed), q));')
bug('DERIV_QUAT_ONE_SCALAR', 'kinematics.cc', 'return Quaternion{0.5 * product.w, 0.5 * product.x, 0.5 * product.y, 0.5 * product.z};', 'return Quaternion{0.5 * (product.w + q.w), 0.5 * (product.x + q.x), 0.5 * (product.y + q.y), 0.5 * (product.z + q.z)};')
bug('MUL_QUAT_AXIS_REVERSED', 'kinematics.cc', 'return quat_multiply(q, Quaternion{0.0, axis.x, axis.y, axis.z});', 'return quat_multiply(Quaternion{0.0, axis.x, axis.y, axis.z}, q);')
bug('INVERSE_KEEPS_ROTATION', 'frame.cc', '  const Quaternion inverse_rotation = quat_conjugate(rotation_);', '  const Quaternion inverse_rotation = rotation_;')
bug('TRANSFORM_VECTOR_TRANSLATES', 'frame.cc', 'Vec3 Frame::transform_vector(const Vec3& v_b) const { return rotate_vector_fast(rotation_, v_b); }', 'Vec3 Frame::transform_vector(const Vec3& v_b) const { return transform_point(v_b); }')
bug('COMPOSE_TRANSLATION_UNROTATED', 'frame.cc', 'return Frame(quat_multiply(rotation_, b_from_c.rotation_), transform_point(b_from_c.translation_));', 'return Frame(quat_multiply(rotation_, b_from_c.rotation_), translation_ + b_from_c.translation_);')
bug('MAKE_CHECKED_SKIPS_TRANSLATION', 'frame.cc', '''  if (!std::isfinite(translation.x) || !std::isfinite(translation.y) ||
      !std::isfinite(translation.z)) {''', '''  if (false) {''')

for name, (f, old, new) in R.items():
    text = (src / f).read_text()
    assert text.count(old) >= 1, (name, old)
    d = root / 'variants' / name
    d.mkdir(parents=True, exist_ok=True)
    (d / f).write_text(text.replace(old, new, 1))

tests = ['quaternion', 'vector', 'rotation', 'lie', 'kinematics', 'frame']
cm = ['cmake_minimum_required(VERSION 3.25)', 'project(props_bugs CXX)', 'set(CMAKE_CXX_STANDARD 20)',
      'set(CMAKE_BUILD_TYPE Release)', 'find_package(GTest REQUIRED)', 'find_package(rapidcheck REQUIRED)',
      f'include_directories({args.repo}/lib/include ${{CMAKE_SOURCE_DIR}}/src)']
for f in files:
    stem = f[:-3]
    cm.append(f'add_library(base_{stem} OBJECT src/{f})')
bugs = [('M_' + m, None, 'TRANSFORMS_MUTANT_' + m) for m in existing] + [('P_' + n, R[n][0], None) for n in R]
for name, f, define in bugs:
    if define:
        # the file(s) that mention it
        hit = [x for x in files if ('defined(' + define + ')') in (src / x).read_text()]
        parts = [f'src/{x}' for x in hit]
        others = [x for x in files if x not in hit]
    else:
        parts = [f'variants/{name[2:]}/{f}']
        others = [x for x in files if x != f]
    objs = ' '.join(f'$<TARGET_OBJECTS:base_{x[:-3]}>' for x in others)
    cm.append(f'add_library(lib_{name} STATIC {" ".join(parts)} {objs})')
    if define:
        cm.append(f'target_compile_definitions(lib_{name} PRIVATE {define})')
    for t in tests:
        obj = f'{args.build}/properties/CMakeFiles/properties_{t}_objects.dir/{t}_properties.cc.o'
        cm.append(f'add_executable({t}__{name} {obj})')
        cm.append(f'target_link_libraries({t}__{name} PRIVATE lib_{name} rapidcheck GTest::gtest GTest::gtest_main)')
(root / 'CMakeLists.txt').write_text('\n'.join(cm) + '\n')
(root / 'bugs.txt').write_text('\n'.join(b[0] for b in bugs) + '\n')
print(len(bugs), 'bugs written to', root)

if args.run:
    subprocess.run(['cmake', '-S', str(root), '-B', str(root / 'build'), '-G', 'Ninja'], check=True,
                   stdout=subprocess.DEVNULL)
    subprocess.run(['cmake', '--build', str(root / 'build'), '-j2'], check=True, stdout=subprocess.DEVNULL)
    caught = {}
    for name, _, _ in bugs:
        (root / 'out' / name).mkdir(parents=True, exist_ok=True)
        failed = []
        for t in tests:
            run = subprocess.run([str(root / 'build' / f'{t}__{name}')], capture_output=True, text=True, timeout=600)
            (root / 'out' / name / f'{t}.txt').write_text(run.stdout + run.stderr)
            failed += re.findall(r'\[  FAILED  \] (\S+) \(', run.stdout)
        caught[name] = failed
        print(f'{name:38s} {len(failed):3d}  {" ".join(failed)}')
    missed = [n for n, f in caught.items() if not f]
    print('bugs no property caught:', missed or 'none')
    sys.exit(1 if missed else 0)
