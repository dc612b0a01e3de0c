// Run options shared by every differential executable, from flags or the
// environment (a flag wins over its variable):
//
//   --seed=N | --seed=random     TRANSFORMS_DIFF_SEED        default 0
//   --samples=N                  TRANSFORMS_DIFF_SAMPLES     default kDefaultSamples
//   --first-sample=K             (replay one sample: --first-sample=K --samples=1)
//   --report=FILE                TRANSFORMS_DIFF_REPORT_DIR  default <executable
//   dir>/reports/<suite>.json
//                                (a directory: <dir>/<suite>.json)
//   --max-failures=N             failures kept with full detail, default 5
//
// "random" draws a seed from std::random_device; it is printed like any other,
// so the run can be replayed.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "transforms_diff/comparison.h"

namespace transforms::diff {

struct Options {
  RunConfig run;
  std::filesystem::path report;
  /// Arguments this parser did not recognise, in order (argv[0] first).
  std::vector<std::string> rest;
  /// Problems with the arguments or variables; non-empty means do not run.
  std::vector<std::string> errors;
};

/// Reads a seed: a non-negative decimal integer, or "random" (a fresh one
/// from std::random_device). False, and `seed` untouched, on anything else.
bool parse_seed(std::string_view text, std::uint64_t& seed);

/// The directory holding the running executable (the build tree, for ours).
std::filesystem::path executable_directory(int argc, const char* const* argv);

/// Parses argv[1..argc) and the environment. `suite` names the default report.
Options parse_options(int argc, const char* const* argv, const std::string& suite);

/// The command line that replays this run (seed and samples made explicit).
std::string replay_command(const std::string& program, const Options& options);

}  // namespace transforms::diff
