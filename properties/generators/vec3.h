// Vectors (Arbitrary<Vec3>) and translations: magnitudes 1e-6 to 1e6
// (log-uniform, so every decade is as likely), with zero, axis-aligned and
// mixed-scale vectors among them, shrinking component-wise towards 0, 1 and
// one-digit numbers, so a failure reads "v = (1, 0, 0)" where it can.
#pragma once

#include "generator.h"

namespace transforms::properties {

inline int vector_plainness(const Vec3& v) {
  return plainness(v.x) + plainness(v.y) + plainness(v.z);
}

inline std::vector<Vec3> plainer_vectors(const Vec3& v) {
  const auto any = [](double) { return true; };
  std::vector<Vec3> candidates{
      Vec3{0.0, 0.0, 0.0},
      Vec3{round_significant(v.x, 1), round_significant(v.y, 1), round_significant(v.z, 1)},
      Vec3{round_significant(v.x, 2), round_significant(v.y, 2), round_significant(v.z, 2)}};
  for (double c : plainer_numbers(v.x, any)) candidates.push_back({c, v.y, v.z});
  for (double c : plainer_numbers(v.y, any)) candidates.push_back({v.x, c, v.z});
  for (double c : plainer_numbers(v.z, any)) candidates.push_back({v.x, v.y, c});
  std::vector<Vec3> out;
  const int current = vector_plainness(v);
  for (const Vec3& c : candidates) {
    if (c == v || vector_plainness(c) >= current) continue;
    if (std::find(out.begin(), out.end(), c) != out.end()) continue;
    out.push_back(c);
  }
  return out;
}

/// Smallest and largest magnitude of generated vectors and translations.
inline constexpr double kMinMagnitudeExp10 = -6.0;
inline constexpr double kMaxMagnitudeExp10 = 6.0;

inline double draw_magnitude(Bits& bits) {
  return bits.log_uniform(kMinMagnitudeExp10, kMaxMagnitudeExp10);
}

/// Shares in percent: zero, coordinate axis times a magnitude, uniform
/// direction times a magnitude, independent magnitudes per component (some
/// zero), uniform direction at exactly 1e-6 or 1e6, unit length.
inline constexpr std::array<int, 6> kVectorKindPercent = {6, 10, 56, 18, 6, 4};

inline Vec3 draw_vector(Bits& bits) {
  switch (bits.weighted(kVectorKindPercent)) {
    case 0: return {0.0, 0.0, 0.0};
    case 1: return draw_magnitude(bits) * coordinate_axis(bits);
    case 2: return draw_magnitude(bits) * uniform_axis(bits);
    case 3: {
      double c[3];
      for (double& v : c) v = bits.below(5) == 0 ? 0.0 : bits.sign() * draw_magnitude(bits);
      return {c[0], c[1], c[2]};
    }
    case 4: return (bits.below(2) == 0 ? 1e-6 : 1e6) * uniform_axis(bits);
    default: return uniform_axis(bits);
  }
}

inline rc::Gen<Vec3> vectors() { return drawn_and_shrunk<Vec3>(draw_vector, plainer_vectors); }

template <>
struct Text<Vec3> {
  static std::string token(const Vec3& v) { return vector_token(v); }
  static Vec3 read(Reader& in) {
    const auto in_domain = [](const Vec3& v) { return all_finite(v); };
    return read_within(in, read_vector, in_domain, "vector must be finite");
  }
  static std::string describe(const Vec3& v) { return describe_length(v); }
};

}  // namespace transforms::properties
TRANSFORMS_PROPERTIES_ARBITRARY(transforms::Vec3, vectors);
