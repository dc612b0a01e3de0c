// The functions of the C ABI (include/transforms_check/abi.h), as data: each
// one's name, whether it is core, and the shapes of its inputs and outputs.
// The checker, the C ABI runner and the protocol all read this one table, so
// a function's shape is written once. A batch line holds a sample's inputs
// (or outputs) concatenated in this order; normalize3_checked's status is
// its first output, as a number.
#pragma once

#include <array>
#include <span>
#include <string_view>

namespace transforms::check {

/// What an argument holds; a quaternion's four numbers are [w, x, y, z].
enum class Shape { kScalar, kVec3, kQuat, kMat3 };

constexpr int size_of(Shape shape) {
  switch (shape) {
    case Shape::kScalar: return 1;
    case Shape::kVec3: return 3;
    case Shape::kQuat: return 4;
    case Shape::kMat3: return 9;
  }
  return 0;
}

struct Argument {
  std::string_view name;
  Shape shape;
};

struct FunctionSpec {
  std::string_view name;  ///< without the tc_ prefix
  bool core;
  std::array<Argument, 4> inputs;  ///< the first input_count used
  int input_count;
  std::array<Argument, 2> outputs;  ///< the first output_count used
  int output_count;

  std::span<const Argument> input_args() const { return {inputs.data(), std::size_t(input_count)}; }
  std::span<const Argument> output_args() const {
    return {outputs.data(), std::size_t(output_count)};
  }
  int input_size() const;
  int output_size() const;
};

/// Every function of abi.h, the core ones first.
std::span<const FunctionSpec> all_functions();
/// The two Euler functions: no ABI convention, so no comparison; the
/// probe finds the library's (probes.h).
bool is_euler(const FunctionSpec& f);
/// The function called `name`, or nullptr.
const FunctionSpec* find_function(std::string_view name);

}  // namespace transforms::check
