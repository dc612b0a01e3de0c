// rotation.h: matrices, rotating vectors, axis-angle, quat_z_to_vec over the
// whole double range.
#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace transforms;
  using namespace transforms::fuzz;
  // Two evaluations of one rotation of a vector of length L differ by a few
  // roundings of L (the sandwich and its expansion, or a matrix of entries
  // rounded to an ulp): 32 eps L.
  constexpr double kRotationRel = 32 * kEps;
  // Shepperd's method and a normalization: a unit quaternion comes back to a
  // few ulps, 64 eps allowing for a rotation near pi (the x/y/z branches).
  constexpr double kRoundTrip = 64 * kEps;
  Input in(data, size);

  // quat_z_to_vec: any finite v. A unit result that sends +z to v / |v|.
  const Vec3 v = in.vec3();
  if (finite(v)) {
    const Quaternion q = quat_z_to_vec(v);
    FUZZ_CHECK(made_unit(q), "quat_z_to_vec(%.17g, %.17g, %.17g) is not unit", v.x, v.y, v.z);
    if (norm(v) >= kMinNorm) {
      const Vec3 z_turned = rotate_vector_fast(q, Vec3{0.0, 0.0, 1.0});
      const double err = max_abs_diff(z_turned, normalize3(v));
      FUZZ_CHECK(err <= kRotationRel, "quat_z_to_vec(%.17g, %.17g, %.17g) turns +z off by %.3g",
                 v.x, v.y, v.z, err);
    } else {
      FUZZ_CHECK(q == Quaternion::identity(), "quat_z_to_vec of a tiny v is not the identity");
    }
  }

  // A unit rotation: matrix round trip, the two rotate_vector forms, the matrix.
  const Quaternion q = in.unit_quaternion();
  const Mat3 r = quat_to_matrix(q);
  // The round trip on the normalized q: a drifted one gives a matrix that is
  // not orthonormal (by the drift), and Shepperd's result moves with it.
  const Quaternion u = normalize(q);
  const Quaternion back = matrix_to_quat(quat_to_matrix(u));
  FUZZ_CHECK(rotation_diff(back, u) <= kRoundTrip,
             "matrix_to_quat(quat_to_matrix(q)) is off by %.3g", rotation_diff(back, u));
  const Vec3 p = in.vec3();
  const double length = norm(p);
  if (finite(p) && length < 1e300) {  // room for the products' intermediate growth
    const Vec3 a = rotate_vector(q, p), b = rotate_vector_fast(q, p), c = rotate_by_matrix(r, p);
    // A drifted q (|q| - 1 up to 9e-10) scales the result by |q|^2: allowed.
    const double allowed = (kRotationRel + 4 * kUnitNormTolerance) * length + kSubnormalSlack;
    FUZZ_CHECK(max_abs_diff(a, b) <= allowed && max_abs_diff(a, c) <= allowed,
               "rotate_vector, rotate_vector_fast and the matrix disagree: %.3g, %.3g (|p| %.3g)",
               max_abs_diff(a, b), max_abs_diff(a, c), length);
    const Vec3 undone = rotate_by_matrix_transpose(r, c);
    // R of a drifted q is I + |q|^2 (R_unit - I): R^T R is off I by up to
    // 4 ||q|^2 - 1| ~ 8 drift, times |p|.
    const double allowed_undo = (kRotationRel + 8 * kUnitNormTolerance) * length + kSubnormalSlack;
    FUZZ_CHECK(max_abs_diff(undone, p) <= allowed_undo, "R^T R p is not p: %.3g (|p| %.3g)",
               max_abs_diff(undone, p), length);
  }

  // axis_angle_to_quat of a unit axis and a finite angle is unit.
  const Vec3 axis = normalize3(in.vec3());
  const double angle = in.real();
  if (finite(axis) && std::isfinite(angle)) {
    const Quaternion aa = axis_angle_to_quat(axis, angle);
    FUZZ_CHECK(made_unit(aa), "axis_angle_to_quat is not unit");
  }
  return 0;
}
