#include "transforms_diff/options.h"

#include <charconv>
#include <cstdlib>
#include <random>
#include <string_view>

#include <fmt/format.h>

namespace transforms::diff {
namespace {

// A whole non-negative decimal number, or nothing.
bool parse_count(std::string_view text, std::uint64_t& value) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

void set_seed(std::string_view text, const char* source, Options& o) {
  if (!parse_seed(text, o.run.seed)) {
    o.errors.push_back(
        fmt::format("{} expects a non-negative integer or 'random', got '{}'", source, text));
  }
}

void set_count(std::string_view text, const char* source, std::uint64_t& target, Options& o) {
  if (!parse_count(text, target)) {
    o.errors.push_back(fmt::format("{} expects a non-negative integer, got '{}'", source, text));
  }
}

}  // namespace

bool parse_seed(std::string_view text, std::uint64_t& seed) {
  if (text == "random") {
    std::random_device device;
    seed = (static_cast<std::uint64_t>(device()) << 32) ^ device();
    return true;
  }
  return parse_count(text, seed);
}

// /proc/self/exe rather than argv[0], so the default report lands in the build
// tree wherever the program is started from.
std::filesystem::path executable_directory(int argc, const char* const* argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) return self.parent_path();
  if (argc > 0) return std::filesystem::absolute(argv[0], ec).parent_path();
  return std::filesystem::current_path(ec);
}

Options parse_options(int argc, const char* const* argv, const std::string& suite) {
  Options o;
  o.report = executable_directory(argc, argv) / "reports" / (suite + ".json");
  if (const char* e = std::getenv("TRANSFORMS_DIFF_SEED"); e != nullptr)
    set_seed(e, "TRANSFORMS_DIFF_SEED", o);
  if (const char* e = std::getenv("TRANSFORMS_DIFF_SAMPLES"); e != nullptr) {
    set_count(e, "TRANSFORMS_DIFF_SAMPLES", o.run.samples, o);
  }
  if (const char* e = std::getenv("TRANSFORMS_DIFF_REPORT_DIR"); e != nullptr) {
    if (*e == '\0') {
      o.errors.push_back("TRANSFORMS_DIFF_REPORT_DIR is set but empty");
    } else {
      o.report = std::filesystem::path(e) / (suite + ".json");
    }
  }
  if (argc > 0) o.rest.emplace_back(argv[0]);
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const auto value_of = [&arg](std::string_view flag, std::string_view& value) {
      if (arg.substr(0, flag.size()) != flag) return false;
      value = arg.substr(flag.size());
      return true;
    };
    std::string_view value;
    std::uint64_t max_failures = 0;
    if (value_of("--seed=", value)) {
      set_seed(value, "--seed", o);
    } else if (value_of("--samples=", value)) {
      set_count(value, "--samples", o.run.samples, o);
    } else if (value_of("--first-sample=", value)) {
      set_count(value, "--first-sample", o.run.first_sample, o);
    } else if (value_of("--report=", value)) {
      if (value.empty()) {
        o.errors.push_back("--report expects a file name");
      } else {
        o.report = std::filesystem::path(value);
      }
    } else if (value_of("--max-failures=", value)) {
      set_count(value, "--max-failures", max_failures, o);
      o.run.max_failures_kept = static_cast<std::size_t>(max_failures);
    } else {
      o.rest.emplace_back(arg);
    }
  }
  if (o.run.first_sample > UINT64_MAX - o.run.samples) {
    o.errors.push_back("--first-sample + --samples overflows");
  }
  return o;
}

std::string replay_command(const std::string& program, const Options& options) {
  std::string command =
      fmt::format("{} --seed={} --samples={}", program, options.run.seed, options.run.samples);
  if (options.run.first_sample != 0)
    command += fmt::format(" --first-sample={}", options.run.first_sample);
  return command;
}

}  // namespace transforms::diff
