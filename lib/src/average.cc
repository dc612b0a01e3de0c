#include "transforms/average.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "format.h"
#include "transforms/detail/symmetric_eigen.h"

namespace transforms {
namespace {

struct MeanSolve {
  Quaternion q;
  double relative_gap;
};

MeanSolve solve(std::span<const Quaternion> rotations, std::span<const double> weights) {
  // The weights divided by 2^e, the largest in [1, 2): a scale of all the
  // weights is no scale of the mean, but unscaled, tiny weights lose their
  // digits in w q q^T (a subnormal keeps few) and huge ones overflow their
  // sum. A power of two divides exactly (up to weights below 2^-1022 times
  // the largest, which are negligible beside it).
  double largest = 0.0;
  for (const double w : weights) largest = std::fmax(largest, w);
  const int exponent = largest > 0.0 && std::isfinite(largest) ? std::ilogb(largest) : 0;
  detail::Matrix4 a{};
  double total = 0.0;
  for (std::size_t n = 0; n < rotations.size(); ++n) {
    const double weight = weights.empty() ? 1.0 : std::ldexp(weights[n], -exponent);
    const Quaternion& q = rotations[n];
    const double c[4] = {q.w, q.x, q.y, q.z};
    for (int r = 0; r < 4; ++r) {
      for (int s = r; s < 4; ++s) a[r][s] += weight * c[r] * c[s];  // upper triangle
    }
    total += weight;
  }
  if (!(total > 0.0)) return MeanSolve{Quaternion::identity(), 0.0};
  const detail::SymmetricEigen4 eigen = detail::symmetric_eigen4(a);
  const auto& v = eigen.vectors[0];
  return MeanSolve{canonical(normalize(Quaternion{v[0], v[1], v[2], v[3]})),
                   (eigen.values[0] - eigen.values[1]) / total};
}

std::string at(std::size_t n) { return std::to_string(n); }

}  // namespace

Quaternion quat_mean(std::span<const Quaternion> rotations, std::span<const double> weights) {
  if (!weights.empty() && weights.size() != rotations.size())
    throw std::invalid_argument("transforms::quat_mean: weights has " + at(weights.size()) +
                                " elements but rotations has " + at(rotations.size()));
  return solve(rotations, weights).q;
}

Result<Quaternion> quat_mean_checked(std::span<const Quaternion> rotations,
                                     std::span<const double> weights) {
  if (rotations.empty()) {
    return Error{ErrorCode::kEmpty, "quat_mean_checked: no quaternions to average"};
  }
  if (!weights.empty() && weights.size() != rotations.size()) {
    return Error{ErrorCode::kSizeMismatch, "quat_mean_checked: " + at(weights.size()) +
                                               " weights for " + at(rotations.size()) +
                                               " quaternions"};
  }
  double total = 0.0;
  for (std::size_t n = 0; n < rotations.size(); ++n) {
    const Quaternion& q = rotations[n];
    if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) {
      return Error{ErrorCode::kNonFinite, "quat_mean_checked: quaternion " + at(n) + " " +
                                              detail::format_wxyz(q) +
                                              " has a non-finite component"};
    }
    if (!is_unit(q)) {
      return Error{ErrorCode::kNotUnit, "quat_mean_checked: quaternion " + at(n) + " " +
                                            detail::format_wxyz(q) +
                                            " is not unit (| |q| - 1 | > 1e-9)"};
    }
    if (!weights.empty()) {
      if (!std::isfinite(weights[n]) || weights[n] < 0.0) {
        return Error{ErrorCode::kBadWeight, "quat_mean_checked: weight " + at(n) + " (" +
                                                std::to_string(weights[n]) +
                                                ") is negative or not finite"};
      }
      total += weights[n];
    }
  }
  if (!weights.empty() && !(total > 0.0)) {
    return Error{ErrorCode::kBadWeight, "quat_mean_checked: the weights sum to zero"};
  }
  const MeanSolve s = solve(rotations, weights);
  if (!(s.relative_gap >= kMeanMinGap)) {
    return Error{ErrorCode::kNotUnique,
                 "quat_mean_checked: the mean is not unique (the two largest eigenvalues of "
                 "sum w q q^T are within a relative 1e-8 of each other)"};
  }
  return s.q;
}

}  // namespace transforms
