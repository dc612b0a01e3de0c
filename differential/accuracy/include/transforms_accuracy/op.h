// An operation as the accuracy tool sees it: a flat list of double inputs
// (typed by slots, which say how to draw and perturb them), a candidate
// implementation writing a flat list of double outputs (typed by blocks,
// which say how to measure them), and the exact reference writing Reals in
// the same layout.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "transforms_accuracy/mp.h"

namespace transforms::accuracy {

/// What an input slot holds; the search draws and perturbs it accordingly.
enum class Slot {
  kUnitQuat,   ///< 4: a unit quaternion to rounding (| |q| - 1 | <= 2^-48)
  kAnyQuat,    ///< 4: any quaternion with |q| in [2^lo, 2^hi]
  kVec,        ///< 3: any vector with |v| in [2^lo, 2^hi] (or zero if lo == -inf)
  kUnitVec,    ///< 3: a unit axis to rounding (| |a| - 1 | <= 2^-48)
  kAngle,      ///< 1: radians, |a| <= 2^hi
  kFraction,   ///< 1: slerp's t, in [-1, 2]
  kTimeStep,   ///< 1: dt, |dt| in [1e-12, 1e6]
  kRotMatrix,  ///< 9: a rotation matrix, orthonormal to rounding
  kNearMatrix, ///< 9: a rotation plus noise (relative 0 .. 2^hi), scaled by 2^[-lo, lo]
  kSequence,   ///< 1: an Euler sequence, 0 .. 23 (all_euler_sequences' order)
  kWeight,     ///< 1: a weight in [2^-20, 1]
};
int slot_size(Slot slot);

struct SlotSpec {
  Slot kind;
  std::string name;  ///< as the witness prints it: "q", "v_b", "t"
  double lo = 0.0;   ///< log2 of the smallest magnitude (kAnyQuat, kVec, kNearMatrix)
  double hi = 0.0;   ///< log2 of the largest magnitude
};

/// How an output block is compared with the reference.
enum class Block {
  kPlain,     ///< component by component
  kQuatSign,  ///< a quaternion defined up to sign: the nearer of +ref and -ref
  kAngles,    ///< angles in radians: differences reduced to (-pi, pi]
  kIgnore,    ///< carried for the reference (a flag), not measured
};

struct BlockSpec {
  Block kind;
  int size;
  std::string name;  ///< "rotation", "translation", ...
};

/// The error of one evaluation: the bounded measure (the largest component
/// error over the block's scale, in units of eps = 2^-52) and the largest
/// error of a component in ulps of that component's exact value.
struct Error {
  double rel_eps = 0.0;
  double ulps = 0.0;
};

/// A candidate: inputs -> outputs (ours, a twin, a user's implementation).
using Candidate = std::function<void(const double* in, double* out)>;

struct Op {
  std::string name;    ///< "quat_multiply", "Frame::compose"
  std::string header;  ///< "quaternion.h"
  std::vector<SlotSpec> inputs;
  std::vector<BlockSpec> outputs;
  /// The exact value at the working precision. `candidate` is the output
  /// being measured: where the operation's own rule decides a discrete choice
  /// (a gimbal-lock flag, the arc of a half turn) within rounding of its
  /// threshold, the reference takes the candidate's choice (said per op).
  std::function<void(const double* in, const double* candidate, Real* out)> exact;
  /// Per block, the scale the error is divided by; empty: each block's exact
  /// 2-norm. (Ops whose result may cancel, e.g. a dot product, use the
  /// product of their inputs' norms.)
  std::function<void(const double* in, const Real* ref, double* scale)> scale;
  /// Extra domain rule beyond the slots' own (e.g. the angle |vel| dt <= 4 pi).
  std::function<bool(const double* in)> domain;
  /// Degree of the polynomial part in the inputs: the precision rule (see
  /// reference_bits) gives every product and sum of it exactly.
  int degree = 2;
  bool transcendental = false;
  std::string scale_doc;   ///< what the error is relative to, and why
  std::string domain_doc;  ///< the inputs drawn
  double bound = 0.0;      ///< eps units, the header's stated bound (accuracy.h)
  std::string bound_name;  ///< its constant
  Candidate ours;
  Candidate mujoco;  ///< the MuJoCo 2.2 twin, if any
  std::string mujoco_name;
  Candidate eigen;   ///< the Eigen 3.4 twin, if any
  std::string eigen_name;

  int input_size() const;
  int output_size() const;
};

/// Every public operation of lib/ (registry.cc and the ops_*.cc files).
const std::vector<Op>& all_ops();
/// The op of that name, or nullptr.
const Op* find_op(const std::string& name);

/// The precision the reference uses on input `in`: degree * (53 + spread)
/// + 128 bits, at least 256, where spread is the distance in binary exponents
/// between the largest and smallest nonzero input. With it every product and
/// sum of the polynomial part is exact; the transcendental steps then get 128
/// guard bits, checked by verify_reference at twice the precision.
long reference_bits(const Op& op, const double* in);

/// The error of `out` (a candidate's outputs on `in`), at reference_bits.
Error measure(const Op& op, const double* in, const double* out);
/// The same at a given precision.
Error measure_at(const Op& op, const double* in, const double* out, long bits);

/// True if every slot's and the op's domain rule holds.
bool in_domain(const Op& op, const double* in);

/// Witness text: "q=[0x1p+0, ...] v=[...]" in hex floats (exact).
std::string format_input(const Op& op, const double* in);
/// A double as a C99 hex float ("%a").
std::string hex(double x);

}  // namespace transforms::accuracy
