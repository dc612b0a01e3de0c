// A third oracle: ceres-solver 2.1's rotation.h (header-only use), where it
// has the operation. Its formulas are its own (Shoemake's matrix-to-quaternion,
// Rodrigues' matrix from an angle-axis, its own product and rotation), so as
// with Eigen, agreement is two computations meeting within rounding.
//
// Every value crosses through transforms_ceres/ceres_adapter.h.
#include <cmath>
#include <numbers>
#include <tuple>

#include "comparisons.h"
#include "inputs.h"
#include "transforms/transforms.h"
#include "transforms_ceres/ceres_adapter.h"
#include "transforms_diff/own_math.h"

namespace transforms::diff {
namespace {

namespace cr = transforms::ceres_adapter;

constexpr const char* kCeres = "ceres 2.1 rotation.h";

// A rotation vector: half the time the family's angle about an axis (tiny
// angles reach quat_exp's series branch), else the family's vector.
void draw_rotation_vector(Sampler& s, Sample& x) {
  x.va = s.chance(0.5) ? own::scaled(s.axis(), s.angle()) : s.vector();
}

// quat_log and ceres' QuaternionToAngleAxis both return the angle in [0, pi]
// (ceres flips w < 0 the same way); at exactly w = 0 both keep the vector
// part's sign. But just off a half turn, w's sign decides which of two
// rotation vectors of length ~pi is returned, and the two sides may decide on
// differently rounded w (the matrix comparisons go through matrix_to_quat and
// Shoemake's method): within kHalfTurnTie of pi the vectors are compared up to
// sign (both are the same rotation).
constexpr double kHalfTurnTie = 1e-12;

// ceres' angle-axis -> matrix uses Rodrigues' formula; below
// theta^2 = eps it switches to the first-order R = I + [r]x, whose dropped
// term, [r]x^2 / 2, is below eps / 2 there: within the default bound.

// Angles for the Euler comparison, in degrees: uniform, or a pitch at or
// within 1e-8 .. 1e-3 degrees of +-90 (gimbal lock for "xyz").
void draw_euler_degrees(Sampler& s, Sample& x) {
  x.va = Vec3{s.uniform(-180, 180), s.uniform(-90, 90), s.uniform(-180, 180)};
  if (s.family() == Family::kNearPi || s.family() == Family::kTinyAngle) {
    const double offset = s.chance(0.25) ? 0.0 : s.sign() * s.log_uniform(1e-8, 1e-3);
    x.va.y = s.sign() * (90.0 - std::fabs(offset));
    x.family = Family::kGimbalLock;
  }
}

Vec3 radians_of(const Vec3& degrees) {
  // The product ceres forms internally, so both sides see the same radians.
  const double to_radians = 3.14159265358979323846 / 180.0;
  return Vec3{degrees.x * to_radians, degrees.y * to_radians, degrees.z * to_radians};
}

constexpr Inputs kRotationVector{
    .fields = {.va = "r"}, .draw = draw_rotation_vector, .fixed = fixed::vectors};

// ceres' UnitQuaternionRotatePoint, the oracle of both of our rotations.
Output<3> ceres_rotated(const Sample& x) {
  return out(cr::unit_quaternion_rotate_point(x.qa, x.va));
}

}  // namespace

std::vector<Comparison> ceres_comparisons() {
  return {
      Spec<4>{
          .labels = {"ceres_angle_axis_to_quaternion", "quat_exp(r)",
                     "ceres::AngleAxisToQuaternion", "[w, x, y, z]"},
          .library = kCeres,
          .inputs = kRotationVector,
          .run_ours = [](const Sample& x) { return out(quat_exp(x.va)); },
          .run_oracle = [](const Sample& x) { return out(cr::angle_axis_to_quaternion(x.va)); },
          .scale = unit_scale,
      },
      Spec<3>{
          .labels = {"ceres_quaternion_to_angle_axis", "quat_log(q)",
                     "ceres::QuaternionToAngleAxis", "(x, y, z)"},
          .library = kCeres,
          .inputs = inputs::rotation,
          .run_ours = [](const Sample& x) { return out(quat_log(x.qa)); },
          .run_oracle = [](const Sample& x) { return out(cr::quaternion_to_angle_axis(x.qa)); },
          .scale = unit_scale,
      },
      Spec<4>{
          .labels = {"ceres_quaternion_product", "quat_multiply(a, b)", "ceres::QuaternionProduct",
                     "[w, x, y, z]"},
          .library = kCeres,
          .inputs = inputs::any_quaternion_pair,
          .run_ours = [](const Sample& x) { return out(quat_multiply(x.qa, x.qb)); },
          .run_oracle = [](const Sample& x) { return out(cr::quaternion_product(x.qa, x.qb)); },
          .scale = quaternion_product_scale,
          .bound = kDifferentFormulaBound,
      },
      Spec<3>{
          .labels = {"ceres_unit_quaternion_rotate_point", "rotate_vector(q, p) (sandwich)",
                     "ceres::UnitQuaternionRotatePoint", "(x, y, z)"},
          .library = kCeres,
          .inputs = inputs::rotation_and_point,
          .run_ours = [](const Sample& x) { return out(rotate_vector(x.qa, x.va)); },
          .run_oracle = ceres_rotated,
          .scale = vector_scale,
          .bound = kDifferentFormulaBound,
      },
      Spec<3>{
          .labels = {"ceres_unit_quaternion_rotate_point_fast", "rotate_vector_fast(q, p)",
                     "ceres::UnitQuaternionRotatePoint", "(x, y, z)"},
          .library = kCeres,
          .inputs = inputs::rotation_and_point,
          .run_ours = [](const Sample& x) { return out(rotate_vector_fast(x.qa, x.va)); },
          .run_oracle = ceres_rotated,
          .scale = vector_scale,
          .bound = kDifferentFormulaBound,
      },
      Spec<9>{
          .labels = {"ceres_quaternion_to_rotation", "quat_to_matrix(q)",
                     "ceres::QuaternionToRotation (row-major)", "row-major [9]"},
          .library = kCeres,
          .inputs = inputs::rotation,
          .run_ours = [](const Sample& x) { return out(quat_to_matrix(x.qa)); },
          .run_oracle = [](const Sample& x) { return out(cr::quaternion_to_rotation(x.qa)); },
          .scale = unit_scale,
          .note = "ceres divides by |q|^2; on unit q the difference is rounding",
      },
      Spec<4>{
          .labels = {"ceres_rotation_matrix_to_quaternion", "matrix_to_quat(R)",
                     "ceres::RotationMatrixToQuaternion (RowMajorAdapter3x3)",
                     "[w, x, y, z] up to sign"},
          .library = kCeres,
          .inputs = inputs::rotation_matrix,
          .run_ours = [](const Sample& x) { return out(matrix_to_quat(x.m)); },
          .run_oracle = [](const Sample& x) { return out(cr::rotation_matrix_to_quaternion(x.m)); },
          .scale = unit_scale,
          .up_to_sign = true,
          .note = "ceres (Shoemake) does not normalise; on matrices orthonormal to rounding the "
                  "difference is rounding",
      },
      Spec<9>{
          .labels = {"ceres_angle_axis_to_rotation_matrix", "quat_to_matrix(quat_exp(r))",
                     "ceres::AngleAxisToRotationMatrix (RowMajorAdapter3x3)", "row-major [9]"},
          .library = kCeres,
          .inputs = kRotationVector,
          .run_ours = [](const Sample& x) { return out(quat_to_matrix(quat_exp(x.va))); },
          .run_oracle =
              [](const Sample& x) { return out(cr::angle_axis_to_rotation_matrix(x.va)); },
          .scale = unit_scale,
          .bound = kDifferentFormulaBound,
          .note = "Rodrigues against the quaternion's matrix",
      },
      Spec<3>{
          .labels = {"ceres_rotation_matrix_to_angle_axis", "quat_log(matrix_to_quat(R))",
                     "ceres::RotationMatrixToAngleAxis (RowMajorAdapter3x3)",
                     "(x, y, z), up to sign within 1e-12 of a half turn"},
          .library = kCeres,
          .inputs = inputs::rotation_matrix,
          .run_ours =
              [](const Sample& x) {
                const Vec3 r = quat_log(matrix_to_quat(x.m));
                // Near a half turn the sign is a tie (see kHalfTurnTie): take
                // the one closer to ceres'.
                const Vec3 c = cr::rotation_matrix_to_angle_axis(x.m);
                if (std::fabs(std::numbers::pi - own::length(r)) < kHalfTurnTie &&
                    own::length(r + c) < own::length(r - c)) {
                  return out(-r);
                }
                return out(r);
              },
          .run_oracle = [](const Sample& x) { return out(cr::rotation_matrix_to_angle_axis(x.m)); },
          .scale = unit_scale,
          .bound = kDifferentFormulaBound,
          .note = "both pick a large quaternion component first (Shepperd, Shoemake), so near a "
                  "half turn neither loses the axis",
      },
      Spec<9>{
          .labels = {"ceres_euler_angles_to_rotation_matrix",
                     "quat_to_matrix(rpy_to_quat({x, y, z} deg -> rad))",
                     "ceres::EulerAnglesToRotationMatrix (degrees, Rz Ry Rx)", "row-major [9]"},
          .library = kCeres,
          .inputs = {.fields = {.va = "xyz_degrees"}, .draw = draw_euler_degrees},
          .run_ours =
              [](const Sample& x) {
                const Vec3 r = radians_of(x.va);
                return out(quat_to_matrix(rpy_to_quat(RollPitchYaw{r.x, r.y, r.z})));
              },
          .run_oracle =
              [](const Sample& x) { return out(cr::euler_degrees_to_rotation_matrix(x.va)); },
          .scale = unit_scale,
          .bound = kDifferentFormulaBound,
          .note = "our extrinsic \"xyz\" (Drake's roll-pitch-yaw) against ceres' one convention; "
                  "gimbal-lock pitches included",
      },
  };
}

}  // namespace transforms::diff
