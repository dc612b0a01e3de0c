// batch.h: the containers' sizes are checked before any arithmetic
// (issue 15, L5); a batch equals the scalar rotation of each vector, or is
// rejected before anything is written.
#include <stdexcept>
#include <vector>

#include "fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace transforms;
  using namespace transforms::fuzz;
  // kMatrix against the sandwich: two correct evaluations, 16 eps |v| apart
  // at most (batch.h's ROUNDING), doubled for the unit drift's rounding.
  constexpr double kMethodsRel = 32 * kEps;
  Input in(data, size);

  // Impossible sizes: above the limit, length_error (never a wrapped size).
  const std::uint64_t big = in.u64() | (std::uint64_t{1} << 63);
  try {
    Vec3Arrays too_many(big);
    fail(__FILE__, __LINE__, "Vec3Arrays(%llu) did not throw",
         static_cast<unsigned long long>(big));
  } catch (const std::length_error&) {}
  try {
    QuaternionArrays too_many(big >> 1);  // >= 2^62: 4 arrays cannot fit
    fail(__FILE__, __LINE__, "QuaternionArrays(%llu) did not throw",
         static_cast<unsigned long long>(big >> 1));
  } catch (const std::length_error&) {}

  const Quaternion q = in.unit_quaternion();
  const std::size_t n = in.byte() % 40;
  std::vector<Vec3> v(n);
  for (Vec3& x : v) {
    x = in.vec3();
    if (!finite(x) || norm(x) > 1e300) x = Vec3{};
  }
  const Vec3Arrays soa = Vec3Arrays::from_vec3s(v);
  Vec3Arrays out(n);
  rotate_vectors(q, soa.view(), out.view(), BatchMethod::kSandwich);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 expected = rotate_vector_fast(q, v[i]);
    FUZZ_CHECK(max_abs_diff(out.get(i), expected) <= kMethodsRel * norm(v[i]) + kSubnormalSlack,
               "kSandwich batch differs from rotate_vector_fast at %zu", i);
  }
  rotate_vectors(q, soa.view(), out.view(), BatchMethod::kMatrix);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 expected = rotate_vector_fast(q, v[i]);
    FUZZ_CHECK(max_abs_diff(out.get(i), expected) <= kMethodsRel * norm(v[i]) + kSubnormalSlack,
               "kMatrix batch differs from rotate_vector_fast at %zu", i);
  }
  // Unequal lengths are rejected, before anything is written.
  if (n > 0) {
    std::vector<Vec3> shorter(n - 1, Vec3{7.0, 7.0, 7.0});
    try {
      rotate_vectors(q, std::span<const Vec3>(v), std::span<Vec3>(shorter));
      fail(__FILE__, __LINE__, "rotate_vectors accepted %zu inputs for %zu outputs", n, n - 1);
    } catch (const std::invalid_argument&) {}
    for (const Vec3& x : shorter)
      FUZZ_CHECK(x == (Vec3{7.0, 7.0, 7.0}), "written before rejecting");
  }
  return 0;
}
