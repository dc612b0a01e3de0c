// A C ABI library that is right except for one way of misbehaving, chosen at
// compile time (MISBEHAVE): it crashes (SIGSEGV), hangs, or returns NaN, in
// tc_rotate_vector only. transforms_check must report it as such, exit 1, and
// survive. (A short answer cannot happen through the C ABI; the protocol
// test, misbehaving_child.py, sends one.)
#include <transforms_check/abi.h>

#include <csignal>
#include <limits>

#include "transforms/transforms.h"

#define MISBEHAVE_CRASH 1
#define MISBEHAVE_HANG 2
#define MISBEHAVE_NAN 3

extern "C" void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
#if MISBEHAVE == MISBEHAVE_CRASH
  if (v[2] != 0.0) std::raise(SIGSEGV);  // on the first sample with a z component
#elif MISBEHAVE == MISBEHAVE_HANG
  if (v[2] != 0.0) {
    for (volatile bool forever = true; forever;) {}
  }
#elif MISBEHAVE == MISBEHAVE_NAN
  if (v[2] != 0.0) {
    res[0] = res[1] = res[2] = std::numeric_limits<double>::quiet_NaN();
    return;
  }
#endif
  const transforms::Vec3 r = transforms::rotate_vector_fast(
      transforms::Quaternion{q[0], q[1], q[2], q[3]}, {v[0], v[1], v[2]});
  res[0] = r.x;
  res[1] = r.y;
  res[2] = r.z;
}
