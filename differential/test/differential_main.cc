// main() of every differential test executable: GoogleTest's flags, then the
// harness's own (see transforms_diff/options.h); prints the seed before the
// run and the worst-case table after it, and writes the JSON report.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "diff_test.h"
#include "transforms_diff/options.h"
#include "transforms_diff/report.h"

namespace transforms::diff::testing {

RunConfig& run_config() {
  static RunConfig config;
  return config;
}

std::vector<Summary>& summaries() {
  static std::vector<Summary> all;
  return all;
}

}  // namespace transforms::diff::testing

int main(int argc, char** argv) {
  namespace diff = transforms::diff;
  ::testing::InitGoogleTest(&argc, argv);  // takes out the --gtest_* flags
  const std::string program = argc > 0 ? argv[0] : "differential";
  const std::string suite = std::filesystem::path(program).filename().string();
  const diff::Options options = diff::parse_options(argc, argv, suite);
  for (std::size_t i = 1; i < options.rest.size(); ++i) {
    std::cerr << suite << ": unknown argument '" << options.rest[i] << "'\n";
  }
  for (const std::string& error : options.errors) std::cerr << suite << ": " << error << '\n';
  if (!options.errors.empty() || options.rest.size() > 1) {
    std::cerr
        << "usage: " << suite
        << " [--seed=N|random] [--samples=N] [--first-sample=K] [--report=FILE] [--max-failures=N]"
           " [gtest flags]\n";
    return 2;
  }
  diff::testing::run_config() = options.run;
  const std::string replay = diff::replay_command(program, options);
  std::cout << "differential: seed " << options.run.seed << ", " << options.run.samples
            << " random samples per comparison (replay: " << replay << ")\n";

  const int result = RUN_ALL_TESTS();

  const auto& summaries = diff::testing::summaries();
  if (summaries.empty()) return result;  // e.g. --gtest_list_tests
  std::cout << "\nworst cases (" << suite << ", seed " << options.run.seed << "):\n";
  diff::print_table(std::cout, summaries);
  const diff::RunInfo info{.suite = suite,
                           .command = replay,
                           .seed = options.run.seed,
                           .samples = options.run.samples,
                           .first_sample = options.run.first_sample};
  if (const auto error =
          diff::write_json_atomically(options.report, diff::report_json(info, summaries))) {
    std::cerr << suite << ": could not write the report: " << *error << '\n';
    return result == 0 ? 1 : result;
  }
  std::cout << "report: " << std::filesystem::absolute(options.report).string() << '\n';
  return result;
}
