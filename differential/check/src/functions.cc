#include "functions.h"

namespace transforms::check {
namespace {

constexpr Argument kQ{"q", Shape::kQuat};
constexpr Argument kRes4{"res", Shape::kQuat};
constexpr Argument kRes3{"res", Shape::kVec3};
constexpr Argument kRes9{"res", Shape::kMat3};
constexpr Argument kPos{"pos", Shape::kVec3};
constexpr Argument kQuat{"quat", Shape::kQuat};
constexpr Argument kNone{"", Shape::kScalar};

constexpr std::array<FunctionSpec, 22> kFunctions = {{
    {"quat_multiply",
     true,
     {{{"a", Shape::kQuat}, {"b", Shape::kQuat}, kNone, kNone}},
     2,
     {{kRes4, kNone}},
     1},
    {"quat_conjugate", true, {{kQ, kNone, kNone, kNone}}, 1, {{kRes4, kNone}}, 1},
    {"quat_to_matrix", true, {{kQ, kNone, kNone, kNone}}, 1, {{kRes9, kNone}}, 1},
    {"rotate_vector", true, {{kQ, {"v", Shape::kVec3}, kNone, kNone}}, 2, {{kRes3, kNone}}, 1},
    {"frame_compose",
     true,
     {{{"pos_ab", Shape::kVec3},
       {"quat_ab", Shape::kQuat},
       {"pos_bc", Shape::kVec3},
       {"quat_bc", Shape::kQuat}}},
     4,
     {{{"translation", Shape::kVec3}, {"rotation", Shape::kQuat}}},
     2},
    {"frame_inverse",
     true,
     {{kPos, kQuat, kNone, kNone}},
     2,
     {{{"translation", Shape::kVec3}, {"rotation", Shape::kQuat}}},
     2},
    {"frame_transform_point",
     true,
     {{kPos, kQuat, {"point", Shape::kVec3}, kNone}},
     3,
     {{kRes3, kNone}},
     1},
    {"frame_inverse_transform_point",
     false,
     {{kPos, kQuat, {"point", Shape::kVec3}, kNone}},
     3,
     {{kRes3, kNone}},
     1},
    {"quat_normalize", false, {{kQ, kNone, kNone, kNone}}, 1, {{kRes4, kNone}}, 1},
    {"normalize3_checked",
     false,
     {{{"v", Shape::kVec3}, kNone, kNone, kNone}},
     1,
     {{{"status", Shape::kScalar}, kRes3}},
     2},
    {"mat3_product",
     false,
     {{{"a", Shape::kMat3}, {"b", Shape::kMat3}, kNone, kNone}},
     2,
     {{kRes9, kNone}},
     1},
    {"rotate_by_matrix_transpose",
     false,
     {{{"mat", Shape::kMat3}, {"v", Shape::kVec3}, kNone, kNone}},
     2,
     {{kRes3, kNone}},
     1},
    {"matrix_to_quat",
     false,
     {{{"mat", Shape::kMat3}, kNone, kNone, kNone}},
     1,
     {{kRes4, kNone}},
     1},
    {"axis_angle_to_quat",
     false,
     {{{"axis", Shape::kVec3}, {"angle", Shape::kScalar}, kNone, kNone}},
     2,
     {{kRes4, kNone}},
     1},
    {"quat_z_to_vec", false, {{{"v", Shape::kVec3}, kNone, kNone, kNone}}, 1, {{kRes4, kNone}}, 1},
    {"quat_to_vel", false, {{kQ, {"dt", Shape::kScalar}, kNone, kNone}}, 2, {{kRes3, kNone}}, 1},
    {"sub_quat",
     false,
     {{{"qa", Shape::kQuat}, {"qb", Shape::kQuat}, kNone, kNone}},
     2,
     {{kRes3, kNone}},
     1},
    {"deriv_quat", false, {{kQ, {"vel", Shape::kVec3}, kNone, kNone}}, 2, {{kRes4, kNone}}, 1},
    {"quat_log", false, {{kQ, kNone, kNone, kNone}}, 1, {{kRes3, kNone}}, 1},
    {"angular_distance",
     false,
     {{{"a", Shape::kQuat}, {"b", Shape::kQuat}, kNone, kNone}},
     2,
     {{{"res", Shape::kScalar}, kNone}},
     1},
    // The library's own Euler convention: probed, not compared (probes.h).
    {"euler_to_quat",
     false,
     {{{"angles", Shape::kVec3}, kNone, kNone, kNone}},
     1,
     {{kRes4, kNone}},
     1},
    {"quat_to_euler", false, {{kQ, kNone, kNone, kNone}}, 1, {{kRes3, kNone}}, 1},
}};
}  // namespace

int FunctionSpec::input_size() const {
  int n = 0;
  for (const Argument& a : input_args()) n += size_of(a.shape);
  return n;
}

int FunctionSpec::output_size() const {
  int n = 0;
  for (const Argument& a : output_args()) n += size_of(a.shape);
  return n;
}

std::span<const FunctionSpec> all_functions() { return kFunctions; }

bool is_euler(const FunctionSpec& f) { return f.name == "euler_to_quat" || f.name == "quat_to_euler"; }

const FunctionSpec* find_function(std::string_view name) {
  for (const FunctionSpec& f : kFunctions) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

}  // namespace transforms::check
