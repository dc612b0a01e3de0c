// The second oracle: Eigen 3.4's geometry module, where it has the operation.
// Eigen's algorithms are its own (a vectorised quaternion product, its own
// matrix-to-quaternion and slerp, matrix-based isometries), so agreement here
// is not "the same formula twice" as it largely is with MuJoCo: it is two
// independent computations meeting within rounding.
//
// Every quaternion crosses through transforms_eigen/eigen_adapter.h.
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>

#include <Eigen/Geometry>

#include "comparisons.h"
#include "inputs.h"
#include "transforms/transforms.h"
#include "transforms_diff/own_math.h"
#include "transforms_eigen/eigen_adapter.h"

namespace transforms::diff {
namespace {

using eigen::from_eigen;
using eigen::to_eigen;
using eigen::to_isometry;

constexpr const char* kEigen = "eigen " EIGEN_MAKESTRING(EIGEN_WORLD_VERSION) "." EIGEN_MAKESTRING(
    EIGEN_MAJOR_VERSION) "." EIGEN_MAKESTRING(EIGEN_MINOR_VERSION);
constexpr double kEps = std::numeric_limits<double>::epsilon();

// Eigen's normalized() divides by the norm whatever it is (0 stays 0); ours
// has MuJoCo's rule (|q| < 1e-15 gives the identity). The two agree by design
// only above that threshold, so inputs shorter than kNormalizeFloor are
// replaced by a rotation. The rule itself is checked against MuJoCo.
constexpr double kNormalizeFloor = 1e-13;

// quat_z_to_vec against FromTwoVectors(z, v). Eigen computes
// s = sqrt(2 (1 + cos)), which cancels as v turns towards -z: its result then
// carries an error of about eps / (1 + cos) (we measured below 1.2 eps / (1 + cos));
// ours uses atan2 and does not lose digits there. kZ2VecLoss allows Eigen's
// loss, so near -z this comparison is weak: MuJoCo's quatZ2Vec, which agrees
// with ours bit for bit, is the real check there. Below kZ2VecAntiparallel
// Eigen switches to an SVD-chosen axis (any axis is a shortest rotation), so
// those directions are not compared; nor are |v| < kNormalizeFloor (different
// zero rules, as for normalize).
constexpr double kZ2VecLoss = 4 * kEps;
constexpr double kZ2VecAntiparallel = 1e-10;

double one_plus_cos_from_z(const Vec3& v) { return 1.0 + v.z / own::length(v); }

// A rotation vector: half the time the family's angle about an axis (tiny
// angles reach quat_exp's series branch below 1e-6 rad), else the family's
// vector. Shorter than kExpFloor is redrawn: Eigen's norm() squares |r|,
// which underflows below ~1e-154, and it then takes r for zero.
constexpr double kExpFloor = 1e-150;

void draw_rotation_vector(Sampler& s, Sample& x) {
  x.va = s.chance(0.5) ? own::scaled(s.axis(), s.angle()) : s.vector();
  while (own::length(x.va) != 0.0 && own::length(x.va) < kExpFloor) x.va = s.in_ball(10.0);
}

Quaternion eigen_exp(const Vec3& rotation_vector) {
  const Eigen::Vector3d r = to_eigen(rotation_vector);
  const double angle = r.norm();
  if (angle == 0.0) return Quaternion::identity();
  return from_eigen(Eigen::Quaterniond(Eigen::AngleAxisd(angle, r / angle)));
}

// slerp: when a and b are half a turn apart (a . b ~ 0) the shorter arc is not
// unique and each library breaks the tie by the sign of its own rounded dot
// product; the two answers are then different rotations. Pairs with
// |a . b| < kSlerpTie are redrawn; everywhere else the arc is unique.
constexpr double kSlerpTie = 1e-9;

double own_dot(const Quaternion& a, const Quaternion& b) {
  return a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
}

constexpr Inputs kMatrixAndVector{.fields = {.va = "v", .m = "R"},
                                  .draw = [](Sampler& s, Sample& x) {
                                    x.m = s.rotation_matrix();
                                    x.va = s.vector();
                                  }};

constexpr Inputs kRotationVector{
    .fields = {.va = "r"}, .draw = draw_rotation_vector, .fixed = fixed::vectors};

constexpr Inputs kFramePair{.fields = {.qa = "qa", .qb = "qb", .va = "ta", .vb = "tb"},
                            .draw = draw_frame_pair};

// Quaterniond q * Vector3d v, the oracle of both of our rotations.
Output<3> eigen_rotated(const Sample& x) {
  return out(from_eigen(Eigen::Vector3d(to_eigen(x.qa) * to_eigen(x.va))));
}

}  // namespace

std::vector<Comparison> eigen_comparisons() {
  return {
      Spec<4>{
          .labels = {"eigen_quat_multiply", "quat_multiply(a, b)", "Quaterniond a * b",
                     "[w, x, y, z]"},
          .library = kEigen,
          .inputs = inputs::any_quaternion_pair,
          .run_ours = [](const Sample& x) { return out(quat_multiply(x.qa, x.qb)); },
          .run_oracle =
              [](const Sample& x) { return out(from_eigen(to_eigen(x.qa) * to_eigen(x.qb))); },
          .scale = quaternion_product_scale,
          .bound = kDifferentFormulaBound,
      },
      Spec<4>{
          .labels = {"eigen_quat_conjugate", "quat_conjugate(q)", "Quaterniond::conjugate()",
                     "[w, x, y, z]"},
          .library = kEigen,
          .inputs = inputs::any_quaternion,
          .run_ours = [](const Sample& x) { return out(quat_conjugate(x.qa)); },
          .run_oracle = [](const Sample& x) { return out(from_eigen(to_eigen(x.qa).conjugate())); },
          .scale = quaternion_scale,
      },
      Spec<4>{
          .labels = {"eigen_normalize", "normalize(q)", "Quaterniond::normalized()",
                     "[w, x, y, z]"},
          .library = kEigen,
          .inputs = {.fields = {.qa = "q"},
                     .draw =
                         [](Sampler& s, Sample& x) {
                           x.qa = s.any_quaternion();
                           if (own::length(x.qa) < kNormalizeFloor) x.qa = s.uniform_rotation();
                         },
                     .fixed = fixed::rotations},
          .run_ours = [](const Sample& x) { return out(normalize(x.qa)); },
          .run_oracle =
              [](const Sample& x) { return out(from_eigen(to_eigen(x.qa).normalized())); },
          .scale = unit_scale,
          .note = "only |q| >= 1e-13: the zero rules differ by design (MuJoCo's is ours)",
      },
      Spec<1>{
          .labels = {"eigen_quat_norm", "quat_norm(q)", "Quaterniond::norm()", "[norm]"},
          .library = kEigen,
          .inputs = inputs::any_quaternion,
          .run_ours = [](const Sample& x) { return out(quat_norm(x.qa)); },
          .run_oracle = [](const Sample& x) { return out(to_eigen(x.qa).norm()); },
          .scale = quaternion_scale,
          .bound = kDifferentFormulaBound,
      },
      Spec<1>{
          .labels = {"eigen_quat_dot", "quat_dot(a, b)", "Quaterniond::dot()", "[dot]"},
          .library = kEigen,
          .inputs = inputs::any_quaternion_pair,
          .run_ours = [](const Sample& x) { return out(quat_dot(x.qa, x.qb)); },
          .run_oracle = [](const Sample& x) { return out(to_eigen(x.qa).dot(to_eigen(x.qb))); },
          .scale = quaternion_product_scale,
          .bound = kDifferentFormulaBound,
      },
      Spec<9>{
          .labels = {"eigen_quat_to_matrix", "quat_to_matrix(q)", "Quaterniond::toRotationMatrix()",
                     "row-major [9]"},
          .library = kEigen,
          .inputs = inputs::rotation,
          .run_ours = [](const Sample& x) { return out(quat_to_matrix(x.qa)); },
          .run_oracle =
              [](const Sample& x) { return out(from_eigen(to_eigen(x.qa).toRotationMatrix())); },
          .scale = unit_scale,
      },
      Spec<4>{
          .labels = {"eigen_matrix_to_quat", "matrix_to_quat(R)", "Quaterniond(Matrix3d R)",
                     "[w, x, y, z] up to sign"},
          .library = kEigen,
          .inputs = inputs::rotation_matrix,
          .run_ours = [](const Sample& x) { return out(matrix_to_quat(x.m)); },
          .run_oracle =
              [](const Sample& x) { return out(from_eigen(Eigen::Quaterniond(to_eigen(x.m)))); },
          .scale = unit_scale,
          .up_to_sign = true,
          .note = "Eigen does not normalise its result; for matrices orthonormal to rounding the "
                  "difference stays within rounding",
      },
      Spec<3>{
          .labels = {"eigen_rotate_vector", "rotate_vector(q, v) (sandwich)",
                     "Quaterniond q * Vector3d v", "(x, y, z)"},
          .library = kEigen,
          .inputs = inputs::rotation_and_vector,
          .run_ours = [](const Sample& x) { return out(rotate_vector(x.qa, x.va)); },
          .run_oracle = eigen_rotated,
          .scale = vector_scale,
          .bound = kDifferentFormulaBound,
      },
      Spec<3>{
          .labels = {"eigen_rotate_vector_fast", "rotate_vector_fast(q, v)",
                     "Quaterniond q * Vector3d v", "(x, y, z)"},
          .library = kEigen,
          .inputs = inputs::rotation_and_vector,
          .run_ours = [](const Sample& x) { return out(rotate_vector_fast(x.qa, x.va)); },
          .run_oracle = eigen_rotated,
          .scale = vector_scale,
          .bound = kDifferentFormulaBound,
      },
      Spec<3>{
          .labels = {"eigen_rotate_by_matrix", "rotate_by_matrix(R, v)", "Matrix3d R * Vector3d v",
                     "(x, y, z)"},
          .library = kEigen,
          .inputs = kMatrixAndVector,
          .run_ours = [](const Sample& x) { return out(rotate_by_matrix(x.m, x.va)); },
          .run_oracle =
              [](const Sample& x) {
                return out(from_eigen(Eigen::Vector3d(to_eigen(x.m) * to_eigen(x.va))));
              },
          .scale = vector_scale,
          .bound = kDifferentFormulaBound,
      },
      Spec<3>{
          .labels = {"eigen_rotate_by_matrix_transpose", "rotate_by_matrix_transpose(R, v)",
                     "Matrix3d R.transpose() * Vector3d v", "(x, y, z)"},
          .library = kEigen,
          .inputs = kMatrixAndVector,
          .run_ours = [](const Sample& x) { return out(rotate_by_matrix_transpose(x.m, x.va)); },
          .run_oracle =
              [](const Sample& x) {
                return out(from_eigen(Eigen::Vector3d(to_eigen(x.m).transpose() * to_eigen(x.va))));
              },
          .scale = vector_scale,
          .bound = kDifferentFormulaBound,
      },
      Spec<4>{
          .labels = {"eigen_axis_angle_to_quat", "axis_angle_to_quat(axis, angle)",
                     "Quaterniond(AngleAxisd(angle, axis))", "[w, x, y, z]"},
          .library = kEigen,
          .inputs = inputs::axis_angle,
          .run_ours = [](const Sample& x) { return out(axis_angle_to_quat(x.va, x.s)); },
          .run_oracle =
              [](const Sample& x) {
                return out(from_eigen(Eigen::Quaterniond(Eigen::AngleAxisd(x.s, to_eigen(x.va)))));
              },
          .scale = unit_scale,
      },
      Spec<4>{
          .labels = {"eigen_yaw_quaternion", "yaw_quaternion(yaw)",
                     "Quaterniond(AngleAxisd(yaw, Vector3d::UnitZ()))", "[w, x, y, z]"},
          .library = kEigen,
          .inputs = {.fields = {.s = "yaw"},
                     .draw = [](Sampler& s, Sample& x) { x.s = s.angle(); }},
          .run_ours = [](const Sample& x) { return out(yaw_quaternion(x.s)); },
          .run_oracle =
              [](const Sample& x) {
                return out(from_eigen(
                    Eigen::Quaterniond(Eigen::AngleAxisd(x.s, Eigen::Vector3d::UnitZ()))));
              },
          .scale = unit_scale,
      },
      Spec<4>{
          .labels = {"eigen_quat_exp", "quat_exp(r)", "Quaterniond(AngleAxisd(|r|, r / |r|))",
                     "[w, x, y, z]"},
          .library = kEigen,
          .inputs = kRotationVector,
          .run_ours = [](const Sample& x) { return out(quat_exp(x.va)); },
          .run_oracle = [](const Sample& x) { return out(eigen_exp(x.va)); },
          // The half angle's rounding, eps |r| / 2, moves cos and sin by as
          // much: for angles beyond 1 rad the error is relative to |r|.
          .scale = [](const Sample& x) { return std::fmax(1.0, own::length(x.va)); },
      },
      Spec<3>{
          .labels = {"eigen_quat_exp_vector", "quat_exp(r) vector part",
                     "Quaterniond(AngleAxisd(|r|, r / |r|)).vec()", "(x, y, z)"},
          .library = kEigen,
          .inputs = kRotationVector,
          .run_ours = [](const Sample& x) { return out(quat_exp(x.va).vec()); },
          .run_oracle = [](const Sample& x) { return out(eigen_exp(x.va).vec()); },
          // The vector part is about r / 2: relative to |r| (so for tiny r the
          // bound is relative, which the whole quaternion's w ~ 1 would hide).
          .scale = [](const Sample& x) { return std::fmax(own::length(x.va), 1e-300); },
          .note = "|r| >= 1e-150 only: below, Eigen's norm() underflows (|r|^2 < 1e-300)",
      },
      Spec<3>{
          .labels = {"eigen_quat_log", "quat_log(q)", "AngleAxisd(q): angle * axis", "(x, y, z)"},
          .library = kEigen,
          .inputs = inputs::rotation,
          .run_ours = [](const Sample& x) { return out(quat_log(x.qa)); },
          .run_oracle =
              [](const Sample& x) {
                const Eigen::AngleAxisd aa(to_eigen(x.qa));
                return out(from_eigen(Eigen::Vector3d(aa.angle() * aa.axis())));
              },
          .scale = unit_scale,  // at most pi long
          .note = "both take the angle in [0, pi]; Eigen returns 0 for |vec| < eps (ours 2 vec, "
                  "below 4.5e-16)",
      },
      Spec<4>{
          .labels = {"eigen_slerp", "slerp(a, b, t)", "Quaterniond a.slerp(t, b)", "[w, x, y, z]"},
          .library = kEigen,
          .inputs = {.fields = {.qa = "a", .qb = "b", .s = "t"},
                     .draw =
                         [](Sampler& s, Sample& x) {
                           std::tie(x.qa, x.qb) = s.rotation_pair();
                           while (std::fabs(own_dot(x.qa, x.qb)) < kSlerpTie)
                             x.qb = s.uniform_rotation();
                           x.s = s.chance(0.125) ? s.uniform(-0.5, 1.5) : s.uniform(0.0, 1.0);
                         },
                     .fixed =
                         [](std::vector<Sample>& cases) {
                           fixed::rotation_pairs(cases);
                           std::erase_if(cases, [](const Sample& x) {
                             return std::fabs(own_dot(x.qa, x.qb)) < kSlerpTie;
                           });
                           for (std::size_t i = 0; i < cases.size(); ++i)
                             cases[i].s = static_cast<double>(i % 5) / 4.0;
                         }},
          .run_ours = [](const Sample& x) { return out(slerp(x.qa, x.qb, x.s)); },
          .run_oracle =
              [](const Sample& x) {
                return out(from_eigen(to_eigen(x.qa).slerp(x.s, to_eigen(x.qb))));
              },
          .scale = unit_scale,
          .note =
              "pairs half a turn apart (|a.b| < 1e-9: the shorter arc is a tie) are not compared",
      },
      Spec<1>{
          .labels = {"eigen_angular_distance", "angular_distance(a, b)",
                     "Quaterniond a.angularDistance(b)", "[angle]"},
          .library = kEigen,
          .inputs = {.fields = {.qa = "a", .qb = "b"},
                     .draw = [](Sampler& s,
                                Sample& x) { std::tie(x.qa, x.qb) = s.rotation_pair(); },
                     .fixed = fixed::rotation_pairs},
          .run_ours = [](const Sample& x) { return out(angular_distance(x.qa, x.qb)); },
          .run_oracle =
              [](const Sample& x) { return out(to_eigen(x.qa).angularDistance(to_eigen(x.qb))); },
          .scale = unit_scale,
      },
      Spec<4>{
          .labels = {"eigen_quat_z_to_vec", "quat_z_to_vec(v)",
                     "Quaterniond::FromTwoVectors(UnitZ, v)", "[w, x, y, z]"},
          .library = kEigen,
          .inputs = {.fields = {.va = "v"},
                     .draw =
                         [](Sampler& s, Sample& x) {
                           if (s.family() ==
                               Family::kNearPi) {  // towards -z, down to the SVD switch
                             const double off =
                                 std::sqrt(2.0 * s.log_uniform(kZ2VecAntiparallel, 1e-2));
                             const Vec3 u = s.unit_vector();
                             x.va = own::unit(Vec3{off * u.x, off * u.y, -1.0});
                           } else {
                             x.va = s.vector();
                           }
                           while (own::length(x.va) < kNormalizeFloor ||
                                  one_plus_cos_from_z(x.va) < kZ2VecAntiparallel) {
                             x.va = s.unit_vector();
                           }
                         },
                     .fixed =
                         [](std::vector<Sample>& cases) {
                           fixed::vectors(cases);
                           std::erase_if(cases, [](const Sample& x) {
                             return own::length(x.va) < kNormalizeFloor ||
                                    one_plus_cos_from_z(x.va) < kZ2VecAntiparallel;
                           });
                         }},
          .run_ours = [](const Sample& x) { return out(quat_z_to_vec(x.va)); },
          .run_oracle =
              [](const Sample& x) {
                return out(from_eigen(
                    Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), to_eigen(x.va))));
              },
          .scale = unit_scale,
          .note = "near -z Eigen loses digits (allowance 4 eps / (1 + cos)); within 1e-10 of -z "
                  "and below |v| = 1e-13 not compared",
          .allowance = [](const Sample& x) { return kZ2VecLoss / one_plus_cos_from_z(x.va); },
      },
      Spec<3>{
          .labels = {"eigen_frame_transform_point", "a_from_b.transform_point(p_b)",
                     "Isometry3d T * p_b", "(x, y, z)"},
          .library = kEigen,
          .inputs = {.fields = {.qa = "q", .va = "t", .vc = "p_b"}, .draw = draw_frame_and_point},
          .run_ours = [](const Sample& x) { return out(Frame(x.qa, x.va).transform_point(x.vc)); },
          .run_oracle =
              [](const Sample& x) {
                return out(from_eigen(Eigen::Vector3d(to_isometry(x.qa, x.va) * to_eigen(x.vc))));
              },
          .scale = point_scale,
          .bound = kDifferentFormulaBound,
      },
      Spec<3>{
          .labels = {"eigen_frame_inverse_transform_point", "a_from_b.inverse_transform_point(p_a)",
                     "Isometry3d T.inverse(Isometry) * p_a", "(x, y, z)"},
          .library = kEigen,
          .inputs = {.fields = {.qa = "q", .va = "t", .vc = "p_a"}, .draw = draw_frame_and_point},
          .run_ours =
              [](const Sample& x) { return out(Frame(x.qa, x.va).inverse_transform_point(x.vc)); },
          .run_oracle =
              [](const Sample& x) {
                return out(from_eigen(Eigen::Vector3d(
                    to_isometry(x.qa, x.va).inverse(Eigen::Isometry) * to_eigen(x.vc))));
              },
          .scale = intermediate_scale,
          .bound = kDifferentFormulaBound,
      },
      Spec<3>{
          .labels = {"eigen_frame_compose_translation", "a_from_b.compose(b_from_c).translation()",
                     "(Isometry3d Ta * Tb).translation()", "(x, y, z)"},
          .library = kEigen,
          .inputs = kFramePair,
          .run_ours =
              [](const Sample& x) {
                return out(Frame(x.qa, x.va).compose(Frame(x.qb, x.vb)).translation());
              },
          .run_oracle =
              [](const Sample& x) {
                return out(from_eigen(Eigen::Vector3d(
                    (to_isometry(x.qa, x.va) * to_isometry(x.qb, x.vb)).translation())));
              },
          .scale = [](const Sample& x) { return std::fmax(own::length(x.va), own::length(x.vb)); },
          .bound = kDifferentFormulaBound,
      },
      Spec<4>{
          .labels = {"eigen_frame_compose_rotation", "a_from_b.compose(b_from_c).rotation()",
                     "Quaterniond((Isometry3d Ta * Tb).linear())", "[w, x, y, z] up to sign"},
          .library = kEigen,
          .inputs = kFramePair,
          .run_ours =
              [](const Sample& x) {
                return out(Frame(x.qa, x.va).compose(Frame(x.qb, x.vb)).rotation());
              },
          .run_oracle =
              [](const Sample& x) {
                const Eigen::Matrix3d r =
                    (to_isometry(x.qa, x.va) * to_isometry(x.qb, x.vb)).linear();
                return out(from_eigen(Eigen::Quaterniond(r)));
              },
          .scale = unit_scale,
          .up_to_sign = true,
          .note = "through matrices: product of two rotation matrices, then Eigen's "
                  "matrix-to-quaternion",
      },
      Spec<3>{
          .labels = {"eigen_frame_inverse_translation", "a_from_b.inverse().translation()",
                     "Isometry3d T.inverse(Isometry).translation()", "(x, y, z)"},
          .library = kEigen,
          .inputs = {.fields = {.qa = "q", .va = "t"}, .draw = draw_frame_and_point},
          .run_ours =
              [](const Sample& x) { return out(Frame(x.qa, x.va).inverse().translation()); },
          .run_oracle =
              [](const Sample& x) {
                return out(from_eigen(Eigen::Vector3d(
                    to_isometry(x.qa, x.va).inverse(Eigen::Isometry).translation())));
              },
          .scale = vector_scale,
          .bound = kDifferentFormulaBound,
      },
      Spec<3>{
          .labels = {"eigen_frame_round_trip", "f.inverse().transform_point(f.transform_point(p))",
                     "T.inverse(Isometry) * (T * p)", "(x, y, z)"},
          .library = kEigen,
          .inputs = {.fields = {.qa = "q", .va = "t", .vc = "p"}, .draw = draw_frame_and_point},
          .run_ours =
              [](const Sample& x) {
                const Frame f(x.qa, x.va);
                return out(f.inverse().transform_point(f.transform_point(x.vc)));
              },
          .run_oracle =
              [](const Sample& x) {
                const Eigen::Isometry3d t = to_isometry(x.qa, x.va);
                return out(
                    from_eigen(Eigen::Vector3d(t.inverse(Eigen::Isometry) * (t * to_eigen(x.vc)))));
              },
          .scale = round_trip_scale,
          .bound = kDifferentFormulaBound,
      },
  };
}

}  // namespace transforms::diff
