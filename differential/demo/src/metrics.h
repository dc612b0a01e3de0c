// metrics.json: the chapter's keys, sorted, every double rounded to 6 decimals.
//
// Why round (the chapter's reason): the four agreement errors are ~1e-15
// residues whose last bits depend on the compiler, the libm and the CPU, so a
// raw value is not portable and two machines would never produce the same
// file. Rounded to 6 decimals an agreeing operation reads 0.0, a real
// disagreement (> 1e-6) still shows, and the smoke run's file is byte-identical
// across runs and machines. The unrounded values go to stdout.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "scene.h"

namespace transforms::demo {

/// x rounded to 6 decimal places as Python's round(x, 6) does: the decimal
/// nearest to the exact binary value of x (ties to even), read back as the
/// nearest double. Not std::round(x * 1e6) / 1e6, whose product rounds first.
/// -0.0 becomes 0.0 (a negative zero carries no information here and would
/// print as "-0.0"). Non-finite x is returned unchanged.
double round_to_6_decimals(double x);

/// Everything metrics.json records.
struct Metrics {
  std::uint64_t seed = 0;
  std::uint64_t samples = 0;
  BreakMode break_mode = BreakMode::kNone;
  AgreementErrors agreement;
  double break_max_err = 0.0;
  Vec3 pusher_in_tee;
  Vec3 pusher_recovered;
};

/// The file's text: a JSON object with keys sorted, indented by 2, ending in a
/// newline; doubles rounded by round_to_6_decimals and printed in their
/// shortest round-trip form (as Python's json.dumps prints a float).
std::string metrics_json(const Metrics& metrics);

}  // namespace transforms::demo
