// average.h: quat_mean_checked accepts exactly the documented input, and then
// is unit and the same as quat_mean; the mean ignores each quaternion's sign
// and a power-of-two scale of the weights, bit for bit, over the whole range
// of weights (subnormal to DBL_MAX); nothing aborts.
#include <vector>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace transforms;
  using namespace transforms::fuzz;
  Input in(data, size);
  const std::size_t n = 1 + in.byte() % 6;
  const bool weighted = (in.byte() & 1U) != 0;
  std::vector<Quaternion> rotations;
  std::vector<double> weights;
  for (std::size_t i = 0; i < n; ++i) {
    rotations.push_back(in.unit_quaternion());
    if (weighted) weights.push_back(in.real());
  }
  bool good_weights = true;
  double largest = 0.0, smallest = std::numeric_limits<double>::infinity();
  for (const double w : weights) {
    good_weights = good_weights && std::isfinite(w) && w >= 0.0;
    largest = std::fmax(largest, w);
    if (w > 0.0) smallest = std::fmin(smallest, w);
  }
  const bool some_weight = !weighted || largest > 0.0;
  const Result<Quaternion> checked = quat_mean_checked(rotations, weights);
  if (!good_weights || !some_weight) {
    FUZZ_CHECK(!checked.ok() && checked.error().code == ErrorCode::kBadWeight,
               "quat_mean_checked did not refuse bad weights");
    return 0;
  }
  FUZZ_CHECK(checked.ok() || checked.error().code == ErrorCode::kNotUnique,
             "quat_mean_checked refused good input: %s", checked.error().message.c_str());
  const Quaternion mean = quat_mean(rotations, weights);
  FUZZ_CHECK(made_unit(mean), "quat_mean is not unit");
  if (checked.ok()) FUZZ_CHECK(checked.value() == mean, "quat_mean_checked differs from quat_mean");

  std::vector<Quaternion> flipped = rotations;
  for (std::size_t i = 0; i < n; ++i) {
    if ((in.byte() & 1U) != 0) flipped[i] = quat_negate(flipped[i]);
  }
  FUZZ_CHECK(quat_mean(flipped, weights) == mean, "the mean depends on the signs of its inputs");

  // 2^k, limited so that every positive weight stays normal and their sum
  // finite: an exact scale, which must change nothing, neither the mean nor
  // the checked verdict. Two of them: k from a byte, and the k that brings
  // the largest weight to 1 (weights of ordinary size, against which huge or
  // subnormal ones are compared).
  if (weighted) {
    const int low = std::numeric_limits<double>::min_exponent - std::ilogb(smallest);
    const int high = std::numeric_limits<double>::max_exponent - 4 - std::ilogb(largest);
    if (low <= high) {
      for (const int drawn : {static_cast<int>(in.byte()) * 8 - 1024, -std::ilogb(largest)}) {
        const int k = std::clamp(drawn, low, high);
        std::vector<double> scaled = weights;
        for (double& w : scaled) w = std::ldexp(w, k);
        FUZZ_CHECK(quat_mean(rotations, scaled) == mean, "weights times 2^%d change the mean", k);
        FUZZ_CHECK(quat_mean_checked(rotations, scaled).ok() == checked.ok(),
                   "weights times 2^%d change quat_mean_checked's verdict", k);
      }
    }
  }
  return 0;
}
