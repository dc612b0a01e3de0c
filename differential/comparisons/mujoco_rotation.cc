// Rotations against MuJoCo: quaternion <-> matrix, rotating vectors, building
// quaternions from axis-angle and from a direction.
#include <array>
#include <cmath>

#include "comparisons.h"
#include "inputs.h"
#include "transforms/transforms.h"
#include "transforms_diff/own_math.h"
#include "transforms_mujoco/mujoco_adapter.h"

namespace transforms::diff {
namespace {

namespace mj = transforms::mujoco;

// A matrix times a vector: |v| times the largest row length (1 for a rotation).
double matrix_vector_scale(const Sample& x) {
  double row = 1.0;
  for (int r = 0; r < 3; ++r) row = std::fmax(row, own::length(x.m.row(r)));
  return row * own::length(x.va);
}

void draw_matrix_and_vector(Sampler& s, Sample& x) {
  // rotate_by_matrix has no precondition: a quarter of the uniform samples use
  // an arbitrary matrix (entries in [-1, 1]) instead of a rotation.
  if (s.family() == Family::kUniform && s.chance(0.25)) {
    for (double& e : x.m.m) e = s.uniform(-1.0, 1.0);
  } else {
    x.m = s.rotation_matrix();
  }
  x.va = s.vector();
}

void fixed_matrices_and_vectors(std::vector<Sample>& cases) {
  fixed::every_pair(cases, FixedCases::rotations(), FixedCases::vectors(),
                    [](Sample& s, const Quaternion& q, const Vec3& v) {
                      s.m = own::matrix_of(q);
                      s.va = v;
                    });
}

// The fixed rotations as matrices, and every signed permutation matrix with
// determinant +1 (the 24 rotations of the cube: each Shepperd branch, and the
// ties between diagonal entries that pick between branches).
void fixed_rotation_matrices(std::vector<Sample>& cases) {
  fixed::each(cases, FixedCases::rotations(),
              [](Sample& s, const Quaternion& q) { s.m = own::matrix_of(q); });
  static constexpr std::array<std::array<int, 3>, 6> kPermutations{
      {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};
  for (std::size_t p = 0; p < kPermutations.size(); ++p) {
    const double parity = p < 3 ? 1.0 : -1.0;
    for (const double s0 : {1.0, -1.0}) {
      for (const double s1 : {1.0, -1.0}) {
        Sample s;
        s.m = Mat3{{0, 0, 0, 0, 0, 0, 0, 0, 0}};
        s.m(0, kPermutations[p][0]) = s0;
        s.m(1, kPermutations[p][1]) = s1;
        s.m(2, kPermutations[p][2]) = parity * s0 * s1;
        cases.push_back(s);
      }
    }
  }
}

void fixed_directions(std::vector<Sample>& cases) {
  fixed::vectors(cases);
  const std::vector<Vec3> near_z = {Vec3{0, 0, 1},      Vec3{0, 0, -1},
                                    Vec3{0, 0, -1e-20}, Vec3{1e-17, 0, -1},
                                    Vec3{0, 1e-16, 1},  Vec3{1e-300, 1e-300, 1e-300}};
  fixed::each(cases, near_z, [](Sample& s, const Vec3& v) { s.va = v; });
}

void fixed_yaws(std::vector<Sample>& cases) {
  fixed::each(cases, FixedCases::angles(), [](Sample& s, double angle) { s.s = angle; });
}

constexpr Inputs kMatrixAndVector{.fields = {.va = "v", .m = "R"},
                                  .draw = draw_matrix_and_vector,
                                  .fixed = fixed_matrices_and_vectors};

// mju_rotVecQuat, the oracle of each of our rotations of a vector.
Output<3> mujoco_rotated(const Sample& x) { return out(mj::rot_vec_quat(x.qa, x.va)); }

}  // namespace

std::vector<Comparison> mujoco_rotation_comparisons() {
  const char* lib = mj::library_name();
  return {
      Spec<9>{
          .labels = {"quat_to_matrix", "quat_to_matrix(q)", "mju_quat2Mat(res, q)",
                     "row-major [9]"},
          .library = lib,
          .inputs = inputs::rotation,
          .run_ours = [](const Sample& x) { return out(quat_to_matrix(x.qa)); },
          .run_oracle = [](const Sample& x) { return out(mj::quat_to_mat(x.qa)); },
          .scale = unit_scale,
          .note =
              "diagonal: ours 1 - 2(y^2 + z^2), MuJoCo w^2 + x^2 - y^2 - z^2: equal for unit q, "
              "a few ulps apart in rounding",
      },
      Spec<4>{
          .labels = {"matrix_to_quat", "matrix_to_quat(R)", "mju_mat2Quat(res, R)",
                     "[w, x, y, z] up to sign"},
          .library = lib,
          .inputs = {.fields = {.m = "R"},
                     .draw = [](Sampler& s, Sample& x) { x.m = s.rotation_matrix(); },
                     .fixed = fixed_rotation_matrices},
          .run_ours = [](const Sample& x) { return out(matrix_to_quat(x.m)); },
          .run_oracle = [](const Sample& x) { return out(mj::mat_to_quat(x.m)); },
          .scale = unit_scale,
          .up_to_sign = true,
          .note = "q and -q are one rotation: compared against whichever of +-oracle is closer",
      },
      Spec<3>{
          .labels = {"rotate_vector_fast", "rotate_vector_fast(q, v)", "mju_rotVecQuat(res, v, q)",
                     "(x, y, z)"},
          .library = lib,
          .inputs = inputs::rotation_and_vector,
          .run_ours = [](const Sample& x) { return out(rotate_vector_fast(x.qa, x.va)); },
          .run_oracle = mujoco_rotated,
          .scale = vector_scale,
          .bit_identical = true,
          .note = "same formula and order as MuJoCo 2.2.2 (v + 2 u x (w v + u x v))",
      },
      Spec<3>{
          .labels = {"rotate_vector", "rotate_vector(q, v) (sandwich)", "mju_rotVecQuat(res, v, q)",
                     "(x, y, z)"},
          .library = lib,
          .inputs = inputs::rotation_and_vector,
          .run_ours = [](const Sample& x) { return out(rotate_vector(x.qa, x.va)); },
          .run_oracle = mujoco_rotated,
          .scale = vector_scale,
          .bound = kDifferentFormulaBound,
          .note = "two Hamilton products against the two-cross-product form: equal in exact "
                  "arithmetic, a few ulps of |v| apart in rounding",
      },
      Spec<3>{
          .labels = {"frame_transform_vector", "Frame(q, t).transform_vector(v)",
                     "mju_rotVecQuat(res, v, q)", "(x, y, z)"},
          .library = lib,
          .inputs = {.fields = {.qa = "q", .va = "v", .vb = "t"},
                     .draw =
                         [](Sampler& s, Sample& x) {
                           draw_rotation_and_vector(s, x);
                           x.vb = s.vector();  // a direction must not feel the translation
                         },
                     .fixed =
                         [](std::vector<Sample>& cases) {
                           fixed::rotations_with_vectors(cases);
                           for (std::size_t i = 0; i < cases.size(); ++i) {
                             cases[i].vb =
                                 FixedCases::vectors()[(i + 1) % FixedCases::vectors().size()];
                           }
                         }},
          .run_ours = [](const Sample& x) { return out(Frame(x.qa, x.vb).transform_vector(x.va)); },
          .run_oracle = mujoco_rotated,
          .scale = vector_scale,
          .bit_identical = true,
      },
      Spec<3>{
          .labels = {"rotate_by_matrix", "rotate_by_matrix(R, v)", "mju_rotVecMat(res, v, R)",
                     "(x, y, z)"},
          .library = lib,
          .inputs = kMatrixAndVector,
          .run_ours = [](const Sample& x) { return out(rotate_by_matrix(x.m, x.va)); },
          .run_oracle = [](const Sample& x) { return out(mj::rot_vec_mat(x.m, x.va)); },
          .scale = matrix_vector_scale,
          .bit_identical = true,
      },
      Spec<3>{
          .labels = {"rotate_by_matrix_transpose", "rotate_by_matrix_transpose(R, v)",
                     "mju_rotVecMatT(res, v, R)", "(x, y, z)"},
          .library = lib,
          .inputs = kMatrixAndVector,
          .run_ours = [](const Sample& x) { return out(rotate_by_matrix_transpose(x.m, x.va)); },
          .run_oracle = [](const Sample& x) { return out(mj::rot_vec_mat_t(x.m, x.va)); },
          .scale = matrix_vector_scale,
          .bit_identical = true,
      },
      Spec<4>{
          .labels = {"axis_angle_to_quat", "axis_angle_to_quat(axis, angle)",
                     "mju_axisAngle2Quat(res, axis, angle)", "[w, x, y, z]"},
          .library = lib,
          .inputs = inputs::axis_angle,
          .run_ours = [](const Sample& x) { return out(axis_angle_to_quat(x.va, x.s)); },
          .run_oracle = [](const Sample& x) { return out(mj::axis_angle_to_quat(x.va, x.s)); },
          .scale = unit_scale,
          .bit_identical = true,
          .note = "angle == 0 (and -0.0) is the exact identity on both sides",
      },
      Spec<4>{
          .labels = {"yaw_quaternion", "yaw_quaternion(yaw)",
                     "mju_axisAngle2Quat(res, (0, 0, 1), yaw)", "[w, x, y, z]"},
          .library = lib,
          .inputs = {.fields = {.s = "yaw"},
                     .draw = [](Sampler& s, Sample& x) { x.s = s.angle(); },
                     .fixed = fixed_yaws},
          .run_ours = [](const Sample& x) { return out(yaw_quaternion(x.s)); },
          .run_oracle =
              [](const Sample& x) {
                return out(mj::axis_angle_to_quat(Vec3{0, 0, 1}, x.s));
              },
          .scale = unit_scale,
      },
      Spec<4>{
          .labels = {"quat_z_to_vec", "quat_z_to_vec(v)", "mju_quatZ2Vec(res, v)", "[w, x, y, z]"},
          .library = lib,
          .inputs = {.fields = {.va = "v"},
                     .draw =
                         [](Sampler& s, Sample& x) {
                           // Directions near +z (tiny_angle) and -z (near_pi) are where
                           // the shortest rotation degenerates; everything else as vector().
                           const double length = s.chance(0.5) ? 1.0 : s.uniform(0.0, 10.0);
                           if (s.family() == Family::kTinyAngle || s.family() == Family::kNearPi) {
                             const double side = s.family() == Family::kTinyAngle ? 1.0 : -1.0;
                             const double off = s.log_uniform(1e-18, 1e-3);
                             const Vec3 u = s.unit_vector();
                             x.va = own::scaled(Vec3{off * u.x, off * u.y, side}, length);
                           } else {
                             x.va = s.vector();
                           }
                         },
                     .fixed = fixed_directions},
          .run_ours = [](const Sample& x) { return out(quat_z_to_vec(x.va)); },
          .run_oracle = [](const Sample& x) { return out(mj::quat_z_to_vec(x.va)); },
          .scale = unit_scale,
          .bit_identical = true,
          .note = "v anti-parallel to +z gives the half turn about +x on both sides",
      },
  };
}

}  // namespace transforms::diff
