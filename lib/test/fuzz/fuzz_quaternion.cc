// quaternion.h and vector.h: norms, normalization (plain and checked),
// canonical form, products. Every bit pattern is an input.
#include <random>

#include "fuzz_support.h"

namespace transforms::fuzz {
namespace {

// A norm is within a few roundings of the exact one (sum of 4 squares,
// a sqrt, an exact power-of-two scaling): 4 eps relative, 8 to be safe
// against the bound's own rounding.
constexpr double kNormRel = 8 * kEps;
// |normalize(q)| - 1 for a finite q: a division and the norm's rounding.
constexpr double kUnitRel = 8 * kEps;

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

void check_normalize(const Quaternion& q) {
  const Result<Quaternion> checked = normalize_checked(q);
  const double n = quat_norm(q);
  if (!finite(q)) {
    FUZZ_CHECK(!checked && checked.error().code == ErrorCode::kNonFinite,
               "normalize_checked accepted a non-finite quaternion");
    return;
  }
  if (n < kMinNorm) {
    FUZZ_CHECK(!checked && checked.error().code == ErrorCode::kZeroNorm,
               "normalize_checked accepted |q| = %.17g < kMinNorm", n);
    FUZZ_CHECK(normalize(q) == Quaternion::identity(), "normalize of a tiny q is not the identity");
    return;
  }
  FUZZ_CHECK(checked.ok(), "normalize_checked rejected a usable q (|q| = %.17g)", n);
  const Quaternion u = normalize(q);
  FUZZ_CHECK(finite(u) && std::fabs(quat_norm(u) - 1.0) <= kUnitRel,
             "normalize(q) is not unit: |q| = %.17g, |result| - 1 = %.3g", n, quat_norm(u) - 1.0);
  FUZZ_CHECK(checked.value() == u, "normalize_checked and normalize differ");
  FUZZ_CHECK(is_unit(u), "is_unit rejects normalize(q)");
  const Quaternion c = canonical(u);
  FUZZ_CHECK(c.w >= 0.0 && (c == u || c == quat_negate(u)), "canonical is not +-q with w >= 0");
}

void check_normalize3(const Vec3& v) {
  const Result<Vec3> checked = normalize3_checked(v);
  const double n = norm(v);
  if (!finite(v)) {
    FUZZ_CHECK(!checked && checked.error().code == ErrorCode::kNonFinite,
               "normalize3_checked accepted a non-finite vector");
    return;
  }
  if (n < kMinNorm) {
    FUZZ_CHECK(!checked && checked.error().code == ErrorCode::kZeroNorm,
               "normalize3_checked accepted |v| = %.17g < kMinNorm", n);
    FUZZ_CHECK(normalize3(v) == (Vec3{1.0, 0.0, 0.0}), "normalize3 of a tiny v is not +x");
    return;
  }
  FUZZ_CHECK(checked.ok(), "normalize3_checked rejected a usable v (|v| = %.17g)", n);
  const Vec3 u = normalize3(v);
  FUZZ_CHECK(finite(u) && std::fabs(norm(u) - 1.0) <= kUnitRel,
             "normalize3(v) is not unit: |v| = %.17g, |result| - 1 = %.3g", n, norm(u) - 1.0);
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
  FUZZ_CHECK(std::fabs(nab - quat_norm(a) * quat_norm(b)) <= 8 * kEps,
             "|a b| = %.17g is not |a| |b|", nab);
  // random.h: a random unit quaternion from any seed is unit.
  std::mt19937_64 generator(in.u64());
  FUZZ_CHECK(is_unit(random_unit_quaternion(generator)), "random_unit_quaternion is not unit");
  return 0;
}
