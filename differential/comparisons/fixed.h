// Fixed-case builders shared by the comparison files: the MuJoCo-test-style
// rotations, axes, angles and vectors of samples.h, combined into inputs.
#pragma once

#include <vector>

#include "transforms_diff/samples.h"

namespace transforms::diff::fixed {

/// qa = each fixed rotation.
inline void rotations(std::vector<Sample>& cases) {
  for (const Quaternion& q : FixedCases::rotations()) {
    Sample s;
    s.qa = q;
    cases.push_back(s);
  }
}

/// (qa, qb) = every ordered pair of fixed rotations.
inline void rotation_pairs(std::vector<Sample>& cases) {
  for (const Quaternion& a : FixedCases::rotations()) {
    for (const Quaternion& b : FixedCases::rotations()) {
      Sample s;
      s.qa = a;
      s.qb = b;
      cases.push_back(s);
    }
  }
}

/// (qa, va) = every fixed rotation with every fixed vector.
inline void rotations_with_vectors(std::vector<Sample>& cases) {
  for (const Quaternion& q : FixedCases::rotations()) {
    for (const Vec3& v : FixedCases::vectors()) {
      Sample s;
      s.qa = q;
      s.va = v;
      cases.push_back(s);
    }
  }
}

/// va = each fixed vector.
inline void vectors(std::vector<Sample>& cases) {
  for (const Vec3& v : FixedCases::vectors()) {
    Sample s;
    s.va = v;
    cases.push_back(s);
  }
}

/// (va, vb) = every ordered pair of fixed vectors.
inline void vector_pairs(std::vector<Sample>& cases) {
  for (const Vec3& a : FixedCases::vectors()) {
    for (const Vec3& b : FixedCases::vectors()) {
      Sample s;
      s.va = a;
      s.vb = b;
      cases.push_back(s);
    }
  }
}

/// (va = axis, s = angle) = every fixed axis at every fixed angle.
inline void axis_angles(std::vector<Sample>& cases) {
  for (const Vec3& a : FixedCases::axes()) {
    for (const double angle : FixedCases::angles()) {
      Sample s;
      s.va = a;
      s.s = angle;
      cases.push_back(s);
    }
  }
}

/// Frames (qa, va) and (qb, vb): every pair of fixed rotations, the
/// translations cycling through the fixed vectors; vc a point likewise.
inline void frame_pairs(std::vector<Sample>& cases) {
  const auto& vectors = FixedCases::vectors();
  std::size_t k = 0;
  for (const Quaternion& a : FixedCases::rotations()) {
    for (const Quaternion& b : FixedCases::rotations()) {
      Sample s;
      s.qa = a;
      s.qb = b;
      s.va = vectors[k % vectors.size()];
      s.vb = vectors[(k / vectors.size() + 3 * k + 1) % vectors.size()];
      s.vc = vectors[(7 * k + 2) % vectors.size()];
      ++k;
      cases.push_back(s);
    }
  }
}

}  // namespace transforms::diff::fixed
