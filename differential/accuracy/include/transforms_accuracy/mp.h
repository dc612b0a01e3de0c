// Real: an MPFR number with value semantics, the reference's arithmetic.
//
// Every Real carries its own precision, taken from the thread's working
// precision (Precision below) when it is made; each operation rounds to
// nearest at the precision of its result. A Real made from a double holds
// that double exactly (any precision >= 53 bits does), so a reference
// computed from Reals starts from the inputs exactly as the doubles they are.
#pragma once

#include <mpfr.h>

#include <string>
#include <utility>

namespace transforms::accuracy {

/// The working precision of this thread, in bits: every Real made while a
/// Precision is alive (the innermost one) gets its bits.
class Precision {
 public:
  explicit Precision(long bits);
  ~Precision();
  Precision(const Precision&) = delete;
  Precision& operator=(const Precision&) = delete;
  /// The thread's working precision now (256 before any Precision).
  static long bits();

 private:
  long previous_;
};

class Real {
 public:
  Real();  ///< zero
  Real(double value);  // NOLINT: implicit, exact
  Real(const Real& other);
  Real(Real&& other) noexcept;
  Real& operator=(const Real& other);
  Real& operator=(Real&& other) noexcept;
  ~Real();

  /// Round to nearest double (ties to even); overflow gives an infinity.
  double to_double() const { return mpfr_get_d(v_, MPFR_RNDN); }
  bool is_zero() const { return mpfr_zero_p(v_) != 0; }
  bool is_finite() const { return mpfr_number_p(v_) != 0; }
  int sign() const { return mpfr_sgn(v_); }
  /// The binary exponent e with |x| = m 2^e, 1/2 <= m < 1 (x nonzero, finite).
  long exponent() const { return mpfr_get_exp(v_); }
  mpfr_srcptr get() const { return v_; }
  mpfr_ptr get() { return v_; }

  friend Real operator+(const Real& a, const Real& b);
  friend Real operator-(const Real& a, const Real& b);
  friend Real operator*(const Real& a, const Real& b);
  friend Real operator/(const Real& a, const Real& b);
  friend Real operator-(const Real& a);
  Real& operator+=(const Real& b) { return *this = *this + b; }
  Real& operator-=(const Real& b) { return *this = *this - b; }
  Real& operator*=(const Real& b) { return *this = *this * b; }
  friend bool operator<(const Real& a, const Real& b) { return mpfr_less_p(a.v_, b.v_) != 0; }
  friend bool operator>(const Real& a, const Real& b) { return mpfr_greater_p(a.v_, b.v_) != 0; }
  friend bool operator<=(const Real& a, const Real& b) { return mpfr_lessequal_p(a.v_, b.v_) != 0; }
  friend bool operator>=(const Real& a, const Real& b) {
    return mpfr_greaterequal_p(a.v_, b.v_) != 0;
  }
  friend bool operator==(const Real& a, const Real& b) { return mpfr_equal_p(a.v_, b.v_) != 0; }

 private:
  mpfr_t v_;
};

Real sqrt(const Real& a);
Real abs(const Real& a);
Real sin(const Real& a);
Real cos(const Real& a);
Real atan2(const Real& y, const Real& x);
Real acos(const Real& a);
Real pi();
/// a reduced to (-pi, pi] by a multiple of 2 pi.
Real wrap_angle(const Real& a);
/// 2^k exactly.
Real pow2(long k);

}  // namespace transforms::accuracy
