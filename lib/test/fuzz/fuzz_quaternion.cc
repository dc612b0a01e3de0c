// quaternion.h and vector.h: norms, normalization (plain and checked),
// canonical form, products. Every bit pattern is an input.
#include <optional>
#include <random>

#include "fuzz_support.h"

namespace transforms::fuzz {
namespace {

// A norm is within a few roundings of the exact one (sum of 4 squares,
// a sqrt, an exact power-of-two scaling): 4 eps relative, 8 to be safe
// against the bound's own rounding.
constexpr double kNormRel = 8 * kEps;

// |a b| against |a| |b| for unit a, b: the product's four-term sums move its
// norm by ~2 eps, and each of the three norms adds ~1.5 eps: ~6.5 eps, 8 to
// be safe against the bound's own rounding.
constexpr double kProductNormTol = 8 * kEps;

template <class T>
void check_norm(double n, const T& v, const char* what) {
  if (!finite(v)) {
    FUZZ_CHECK(!std::isfinite(n), "%s of a non-finite input is finite: %.17g", what, n);
    return;
  }
  // max |c| <= |v| <= 2 max |c| (4 components: sqrt(4) = 2).
  const double m = max_abs(v);
  FUZZ_CHECK(n >= m * (1 - kNormRel), "%s %.17g below the largest component %.17g", what, n, m);
  FUZZ_CHECK(std::isinf(2 * m) || n <= 2 * m * (1 + kNormRel),
             "%s %.17g above twice the largest component %.17g", what, n, m);
  FUZZ_CHECK(m == 0 || n > 0, "%s underflowed to 0 for a nonzero input (largest %.17g)", what, m);
}

// normalize_checked against normalize, or normalize3_checked against
// normalize3 (`checked_name`, `checked`, `plain`), on any input v: a
// non-finite v rejected as kNonFinite; a tiny one as kZeroNorm, the plain
// form giving `tiny_result`; any other accepted, the plain form unit.
// Returns the normalized v, or nothing when v is rejected.
template <class T, class Checked, class Plain>
std::optional<T> check_normalization(const T& v, const char* checked_name, Checked checked,
                                     Plain plain, const T& tiny_result) {
  const Result<T> got = checked(v);
  const double n = norm_of(v);
  if (!finite(v)) {
    FUZZ_CHECK(!got && got.error().code == ErrorCode::kNonFinite, "%s accepted a non-finite input",
               checked_name);
    return std::nullopt;
  }
  if (n < kMinNorm) {
    FUZZ_CHECK(!got && got.error().code == ErrorCode::kZeroNorm,
               "%s accepted a norm of %.17g < kMinNorm", checked_name, n);
    FUZZ_CHECK(plain(v) == tiny_result, "the plain form of %s is not its tiny-input answer",
               checked_name);
    return std::nullopt;
  }
  FUZZ_CHECK(got.ok(), "%s rejected a usable input (norm %.17g)", checked_name, n);
  const T u = plain(v);
  FUZZ_CHECK(finite(u) && std::fabs(norm_of(u) - 1.0) <= kMadeUnitTol,
             "the plain form of %s is not unit: norm %.17g in, |result| - 1 = %.3g", checked_name,
             n, norm_of(u) - 1.0);
  return u;
}

void check_normalize(const Quaternion& q) {
  const auto u = check_normalization(
      q, "normalize_checked", [](const Quaternion& x) { return normalize_checked(x); },
      [](const Quaternion& x) { return normalize(x); }, Quaternion::identity());
  if (!u) return;
  FUZZ_CHECK(normalize_checked(q).value() == *u, "normalize_checked and normalize differ");
  FUZZ_CHECK(is_unit(*u), "is_unit rejects normalize(q)");
  const Quaternion c = canonical(*u);
  FUZZ_CHECK(c.w >= 0.0 && (c == *u || c == quat_negate(*u)), "canonical is not +-q with w >= 0");
}

void check_normalize3(const Vec3& v) {
  check_normalization(
      v, "normalize3_checked", [](const Vec3& x) { return normalize3_checked(x); },
      [](const Vec3& x) { return normalize3(x); }, Vec3{1.0, 0.0, 0.0});
}

}  // namespace
}  // namespace transforms::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace transforms;
  using namespace transforms::fuzz;
  Input in(data, size);
  const Quaternion q = in.quaternion();
  const Vec3 v = in.vec3();
  check_norm(quat_norm(q), q, "quat_norm");
  check_norm(norm(v), v, "norm");
  check_normalize(q);
  check_normalize3(v);
  FUZZ_CHECK(quat_conjugate(quat_conjugate(q)) == q || !finite(q), "conjugate twice is not q");
  // The product of two unit quaternions is unit (|a b| = |a| |b|).
  const Quaternion a = in.unit_quaternion(), b = in.unit_quaternion();
  const double nab = quat_norm(quat_multiply(a, b));
  FUZZ_CHECK(std::fabs(nab - quat_norm(a) * quat_norm(b)) <= kProductNormTol,
             "|a b| = %.17g is not |a| |b|", nab);
  // random.h: a random unit quaternion from any seed is unit.
  std::mt19937_64 generator(in.u64());
  FUZZ_CHECK(is_unit(random_unit_quaternion(generator)), "random_unit_quaternion is not unit");
  return 0;
}
