// The demo's command line: the fuzzer's bytes, split at NUL bytes, are argv.
// Documented outcomes (options.h, README): a validated Options; --help on
// `out` and status 0; or one line "transforms_demo: error: ..." on `err` and
// status 2. Never an exception, never a crash, never a half-valid Options.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "options.h"

namespace {

[[noreturn]] void broken(const char* what, const std::vector<std::string>& args) {
  std::fprintf(stderr, "fuzz invariant broken: %s; argv:", what);
  for (const std::string& a : args) std::fprintf(stderr, " '%s'", a.c_str());
  std::fprintf(stderr, "\n");
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace transforms::demo;
  std::vector<std::string> args{"transforms_demo"};
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(data[i]));
    }
  }
  if (!current.empty()) args.push_back(current);
  if (args.size() > 16) return 0;  // long command lines add nothing but time
  std::vector<const char*> argv;
  for (const std::string& a : args) argv.push_back(a.c_str());

  std::ostringstream out, err;
  std::variant<Options, ParseExit> parsed;
  try {
    parsed = parse_options(static_cast<int>(argv.size()), argv.data(), out, err);
  } catch (...) { broken("parse_options threw", args); }
  if (const auto* exit = std::get_if<ParseExit>(&parsed)) {
    if (exit->status == kExitOk) {
      if (out.str().find("Exit status") == std::string::npos || !err.str().empty())
        broken("status 0 without the help text, or with an error", args);
      return 0;
    }
    const std::string e = err.str();
    if (exit->status != kExitBadInput) broken("a parse exit other than 0 or 2", args);
    if (e.rfind("transforms_demo: error: ", 0) != 0) broken("error without its prefix", args);
    if (e.find('\n') != e.size() - 1) broken("error not exactly one line", args);
    if (!out.str().empty()) broken("stdout written on a bad input", args);
    return 0;
  }
  const Options& o = std::get<Options>(parsed);
  if (o.samples == 0) broken("samples 0 accepted", args);
  if (o.smoke && o.samples != kSmokeSamples) broken("--smoke without 512 samples", args);
  if (o.out.empty()) broken("empty --out accepted", args);
  if (!out.str().empty() || !err.str().empty()) broken("output on a valid command line", args);
  // "--out X" with X starting with '-' must have been refused (issue 15).
  for (std::size_t i = 1; i + 1 < args.size(); ++i) {
    if (args[i] == "--") break;
    if (args[i] == "--out" && !args[i + 1].empty() && args[i + 1][0] == '-')
      broken("--out took a flag-like value", args);
  }
  return 0;
}
