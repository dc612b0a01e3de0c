// A C ABI library (rotate_vector only) that is right except for one way of
// misbehaving, chosen by the environment variable TC_HOSTILE_LIB_MODE, for
// the runner's part of the hostile suite (hostile_suite.py):
//   print_at_load  prints to stdout when loaded (a constructor), no newline
//   print_in_call  prints to stdout on every call
//   setsid_crash   on the first call, a child calls setsid() and sleeps with
//                  the runner's stdout open; the runner then crashes (SIGSEGV)
//   (unset)        nothing: the twin that proves the suite can pass
#include <transforms_check/abi.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "transforms/transforms.h"

namespace {

bool mode_is(const char* mode) {
  const char* set = std::getenv("TC_HOSTILE_LIB_MODE");
  return set != nullptr && std::strcmp(set, mode) == 0;
}

constexpr unsigned kSleepSeconds = 600;  // longer than any test: a process left behind shows

[[gnu::constructor]] void at_load() {
  if (mode_is("print_at_load")) {
    std::printf("hostile library loaded; ");
    std::fflush(stdout);
  }
}

}  // namespace

extern "C" void tc_rotate_vector(double res[3], const double q[4], const double v[3]) {
  if (mode_is("print_in_call")) std::printf("rotating\n");
  static bool first = true;
  if (mode_is("setsid_crash") && first) {
    first = false;
    if (fork() == 0) {
      setsid();
      sleep(kSleepSeconds);
      _exit(0);
    }
    usleep(100000);
    std::raise(SIGSEGV);
  }
  const transforms::Vec3 r = transforms::rotate_vector_fast(
      transforms::Quaternion{q[0], q[1], q[2], q[3]}, {v[0], v[1], v[2]});
  res[0] = r.x;
  res[1] = r.y;
  res[2] = r.z;
}
