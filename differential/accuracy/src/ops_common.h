// Shared helpers of the ops_*.cc files: reading typed inputs from the flat
// input array, writing outputs and exact values in the flat output layout.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "transforms/accuracy.h"
#include "transforms/transforms.h"
#include "transforms_accuracy/exact.h"
#include "transforms_accuracy/op.h"

// OURS(candidate): the toolkit's own function, except in the reference-only
// build of these files (TRANSFORMS_ACCURACY_REFERENCE_ONLY), which
// transforms_check links: the checker must not link the toolkit, so there
// every op's `ours` is empty and only the reference, scale and domain remain.
#ifdef TRANSFORMS_ACCURACY_REFERENCE_ONLY
#define OURS(...) ::transforms::accuracy::Candidate{}
#else
#define OURS(...) __VA_ARGS__
#endif

namespace transforms::accuracy::ops {

inline Quaternion Q(const double* x) { return {x[0], x[1], x[2], x[3]}; }
inline Vec3 V(const double* x) { return {x[0], x[1], x[2]}; }
inline Mat3 M(const double* x) {
  Mat3 m;
  for (int i = 0; i < 9; ++i) m.m[static_cast<std::size_t>(i)] = x[i];
  return m;
}
inline QuatR QR(const double* x) { return {x[0], x[1], x[2], x[3]}; }
inline VecR VR(const double* x) { return {x[0], x[1], x[2]}; }
inline MatR MR(const double* x) { return exact(M(x)); }

inline void put(double* out, const Quaternion& q) {
  out[0] = q.w, out[1] = q.x, out[2] = q.y, out[3] = q.z;
}
inline void put(double* out, const Vec3& v) { out[0] = v.x, out[1] = v.y, out[2] = v.z; }
inline void put(double* out, const Mat3& m) {
  for (int i = 0; i < 9; ++i) out[i] = m.m[static_cast<std::size_t>(i)];
}
inline void put(Real* out, const QuatR& q) { out[0] = q.w, out[1] = q.x, out[2] = q.y, out[3] = q.z; }
inline void put(Real* out, const VecR& v) { out[0] = v.x, out[1] = v.y, out[2] = v.z; }
inline void put(Real* out, const MatR& m) {
  for (std::size_t i = 0; i < 9; ++i) out[i] = m.m[i];
}

/// |x| of n doubles, in long double (no overflow for doubles).
inline double length(const double* x, int n) {
  long double s = 0.0L;
  for (int i = 0; i < n; ++i) s += static_cast<long double>(x[i]) * x[i];
  return static_cast<double>(std::sqrt(s));
}

// The slots, by the name a witness prints.
inline SlotSpec unit_quat(const char* name) { return {Slot::kUnitQuat, name}; }
inline SlotSpec any_quat(const char* name, double lo, double hi) {
  return {Slot::kAnyQuat, name, lo, hi};
}
inline SlotSpec vec(const char* name, double lo, double hi) { return {Slot::kVec, name, lo, hi}; }
inline SlotSpec unit_vec(const char* name) { return {Slot::kUnitVec, name}; }
inline SlotSpec angle(const char* name, double log2_max) { return {Slot::kAngle, name, 0, log2_max}; }
inline SlotSpec fraction(const char* name) { return {Slot::kFraction, name}; }
inline SlotSpec time_step(const char* name) { return {Slot::kTimeStep, name}; }
inline SlotSpec rot_matrix(const char* name) { return {Slot::kRotMatrix, name}; }
inline SlotSpec near_matrix(const char* name, double exponent, double log2_noise) {
  return {Slot::kNearMatrix, name, exponent, log2_noise};
}
inline SlotSpec sequence(const char* name) { return {Slot::kSequence, name}; }
inline SlotSpec weight(const char* name) { return {Slot::kWeight, name}; }

inline BlockSpec plain(int n, const char* name) { return {Block::kPlain, n, name}; }
inline BlockSpec quat_out(const char* name) { return {Block::kPlain, 4, name}; }
inline BlockSpec quat_up_to_sign(const char* name) { return {Block::kQuatSign, 4, name}; }
inline BlockSpec angles_out(int n, const char* name) { return {Block::kAngles, n, name}; }
inline BlockSpec ignored(int n, const char* name) { return {Block::kIgnore, n, name}; }

// Vector magnitudes (log2) used across ops.
inline constexpr double kAnyLo = -2000.0;  // zero and subnormals included
inline constexpr double kWideLo = -900.0, kWideHi = 900.0;

void add_algebra(std::vector<Op>& ops);
void add_rotation(std::vector<Op>& ops);
void add_lie(std::vector<Op>& ops);
void add_kinematics(std::vector<Op>& ops);
void add_frame(std::vector<Op>& ops);
void add_euler(std::vector<Op>& ops);
void add_nearest_mean(std::vector<Op>& ops);
void add_se3(std::vector<Op>& ops);
void add_batch(std::vector<Op>& ops);
void add_twins(std::vector<Op>& ops);

}  // namespace transforms::accuracy::ops
