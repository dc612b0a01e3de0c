#include "transforms_accuracy/mp.h"

namespace transforms::accuracy {
namespace {
thread_local long working_bits = 256;
}  // namespace

Precision::Precision(long bits) : previous_(working_bits) { working_bits = bits; }
Precision::~Precision() { working_bits = previous_; }
long Precision::bits() { return working_bits; }

Real::Real() {
  mpfr_init2(v_, working_bits);
  mpfr_set_zero(v_, 1);
}
Real::Real(double value) {
  mpfr_init2(v_, working_bits);
  mpfr_set_d(v_, value, MPFR_RNDN);  // exact: working_bits >= 53
}
Real::Real(const Real& other) {
  mpfr_init2(v_, mpfr_get_prec(other.v_));
  mpfr_set(v_, other.v_, MPFR_RNDN);
}
Real::Real(Real&& other) noexcept {
  mpfr_init2(v_, MPFR_PREC_MIN);
  mpfr_swap(v_, other.v_);
}
Real& Real::operator=(const Real& other) {
  if (this != &other) {
    mpfr_set_prec(v_, mpfr_get_prec(other.v_));
    mpfr_set(v_, other.v_, MPFR_RNDN);
  }
  return *this;
}
Real& Real::operator=(Real&& other) noexcept {
  mpfr_swap(v_, other.v_);
  return *this;
}
Real::~Real() { mpfr_clear(v_); }

Real operator+(const Real& a, const Real& b) {
  Real r;
  mpfr_add(r.v_, a.v_, b.v_, MPFR_RNDN);
  return r;
}
Real operator-(const Real& a, const Real& b) {
  Real r;
  mpfr_sub(r.v_, a.v_, b.v_, MPFR_RNDN);
  return r;
}
Real operator*(const Real& a, const Real& b) {
  Real r;
  mpfr_mul(r.v_, a.v_, b.v_, MPFR_RNDN);
  return r;
}
Real operator/(const Real& a, const Real& b) {
  Real r;
  mpfr_div(r.v_, a.v_, b.v_, MPFR_RNDN);
  return r;
}
Real operator-(const Real& a) {
  Real r;
  mpfr_neg(r.v_, a.v_, MPFR_RNDN);
  return r;
}

Real sqrt(const Real& a) {
  Real r;
  mpfr_sqrt(r.get(), a.get(), MPFR_RNDN);
  return r;
}
Real abs(const Real& a) {
  Real r;
  mpfr_abs(r.get(), a.get(), MPFR_RNDN);
  return r;
}
Real sin(const Real& a) {
  Real r;
  mpfr_sin(r.get(), a.get(), MPFR_RNDN);
  return r;
}
Real cos(const Real& a) {
  Real r;
  mpfr_cos(r.get(), a.get(), MPFR_RNDN);
  return r;
}
Real atan2(const Real& y, const Real& x) {
  Real r;
  mpfr_atan2(r.get(), y.get(), x.get(), MPFR_RNDN);
  return r;
}
Real acos(const Real& a) {
  Real r;
  mpfr_acos(r.get(), a.get(), MPFR_RNDN);
  return r;
}
Real pi() {
  Real r;
  mpfr_const_pi(r.get(), MPFR_RNDN);
  return r;
}
Real wrap_angle(const Real& a) {
  // remainder(a, 2 pi) lies in [-pi, pi]; -pi is moved to pi.
  Real two_pi = pi() * Real(2.0);
  Real r;
  mpfr_remainder(r.get(), a.get(), two_pi.get(), MPFR_RNDN);
  if (r <= -pi()) r += two_pi;
  return r;
}
Real pow2(long k) {
  Real r;
  mpfr_set_ui_2exp(r.get(), 1, k, MPFR_RNDN);
  return r;
}

}  // namespace transforms::accuracy
