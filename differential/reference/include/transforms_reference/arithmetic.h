// The harness's own arithmetic: the little quaternion, vector and matrix
// algebra that the property generators and laws, the differential samplers
// and metrics, the mutation scene and the demo need, written here once and
// never taken from the toolkit. The toolkit under test may be a deliberately
// broken copy (a mutant); a broken normalize must not also bend the inputs it
// is tested on, nor the yardstick its errors are measured with.
//
// Only the toolkit's types are used (their fields, not their functions); the
// reference_link_check test proves that this library needs no toolkit symbol.
// Quaternions are [w, x, y, z]; matrices row-major, as in the toolkit.
#pragma once

#include "transforms/mat3.h"
#include "transforms/quaternion.h"
#include "transforms/vector.h"

namespace transforms::reference {

/// a . b, summed x, y, z in that order.
double dot(const Vec3& a, const Vec3& b);

/// Euclidean length, sqrt(x^2 + y^2 + z^2) (overflows above ~1e154).
double length(const Vec3& v);
/// Euclidean length of the four components (overflows above ~1e154).
double length(const Quaternion& q);

/// Euclidean length without overflow or underflow: max |c| times the length
/// of c / max |c|. 0 for zero; NaN if a component is NaN, else infinity if
/// one is infinite.
double safe_length(const Vec3& v);
double safe_length(const Quaternion& q);

/// Largest absolute component (the max norm).
double max_abs(const Vec3& v);

Vec3 scaled(const Vec3& v, double s);
Quaternion scaled(const Quaternion& q, double s);

/// v / |v| for any finite nonzero v, subnormal to DBL_MAX components: v * (1 /
/// |v|), after an exact power-of-two scaling where |v| is below 2^-500 or
/// above 2^500 (so neither 1 / |v| nor the squares overflow). NaN for zero.
Vec3 unit(const Vec3& v);
/// q / |q| for any finite nonzero q, the same way.
Quaternion unit(const Quaternion& q);

/// -q: the same rotation, the other quaternion.
Quaternion negated(const Quaternion& q);
/// [w, -x, -y, -z]: the inverse rotation of a unit q.
Quaternion conjugated(const Quaternion& q);

/// The Hamilton product a b (a applied after b), written independently of the toolkit's.
Quaternion hamilton(const Quaternion& a, const Quaternion& b);

/// [cos(radians / 2), sin(radians / 2) axis]: the turn by `radians` about the unit `axis`.
Quaternion turn(const Vec3& axis, double radians);

/// The rotation matrix of a unit quaternion, row-major, from the homogeneous
/// form (w^2 + x^2 - y^2 - z^2 on the diagonal): a different expansion from
/// the toolkit's 1 - 2(y^2 + z^2), so a shared slip cannot hide.
Mat3 matrix_of(const Quaternion& q);

/// Row-major matrix product a b.
Mat3 product(const Mat3& a, const Mat3& b);
/// The transpose of a.
Mat3 transposed(const Mat3& a);
/// The matrix a applied to v (each row dotted with v).
Vec3 times(const Mat3& a, const Vec3& v);

/// max |a_i - b_i| over the components; NaN if any difference is NaN (a
/// yardstick that skipped a NaN would pass a broken result).
double max_abs_diff(const Quaternion& a, const Quaternion& b);
double max_abs_diff(const Vec3& a, const Vec3& b);
double max_abs_diff(const Mat3& a, const Mat3& b);

/// Distance between two quaternions as rotations: q and -q are the same one,
/// so the smaller of max_abs_diff(a, b) and max_abs_diff(a, -b).
double rotation_diff(const Quaternion& a, const Quaternion& b);

}  // namespace transforms::reference
