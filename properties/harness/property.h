// The property harness: one law per GoogleTest test, checked by RapidCheck on
// generated input after the checked-in regression cases.
//
//   TRANSFORMS_PROPERTY(QuatMultiply, PreservesUnitNorm, (const Quaternion& a, const Quaternion&
//   b)) {
//     REQUIRE_WITHIN("| |a b| - 1 |", std::fabs(length(quat_multiply(a, b)) - 1.0),
//     kProductNormTol);
//   }
//
// Each argument is drawn from the generator of its type (generators/*.h) and
// printed by name when the law fails. A run:
//   1. prints its seed and case count;
//   2. replays every line of regressions/<unit>.txt that names this property
//      (the file next to the test source: quaternion_properties.cc reads
//      regressions/quaternion.txt), each a counterexample some earlier run shrank;
//   3. checks the law on generated cases; on failure it prints the shrunk
//      counterexample, its one-line regression entry, and the command that
//      replays the run.
//
// Environment:
//   TRANSFORMS_PROPERTY_CASES=N   cases per property (default kDefaultCases)
//   RC_PARAMS="seed=S max_success=N"  replays a run exactly (RapidCheck's own
//                                 variable; max_success overrides the above,
//                                 reproduce=... is honoured too)
//   TRANSFORMS_PROPERTY_REGRESSIONS=<dir>  reads the regression files from <dir>
//
// The seed is fixed by default (kDefaultSeed): every run is the same run
// unless RC_PARAMS names another seed.
//
// TRANSFORMS_WITNESS is the existential twin: its body states a claim that is
// expected to be FALSE (e.g. "a b == b a"), calling witness() when a case
// refutes it. The test passes when a refuting case is found, and prints the
// smallest one shrinking reaches; it fails if every case upholds the claim.
#pragma once

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "codec.h"
#include "laws.h"

namespace transforms::properties {

/// The seed of every run that does not name one in RC_PARAMS.
inline constexpr std::uint64_t kDefaultSeed = 20240603;

/// Cases per property by default; `ctest -L property` stays well under 30 s
/// on two cores with it (README: measured).
inline constexpr int kDefaultCases = 10000;

/// RapidCheck's sizes above 100 hit an undefined shift in the packaged
/// version; our generators ignore size, so larger values buy nothing.
inline constexpr int kMaxSize = 100;

enum class Kind { kLaw, kWitness };

struct PropertyInfo {
  std::string name;         ///< "QuatMultiply.PreservesUnitNorm"
  std::string source_file;  ///< __FILE__ of the test source
  std::string arguments;    ///< the parameter list as written, for argument names
};

// ---- run settings ------------------------------------------------------------------

struct Settings {
  rc::detail::TestParams params;
  std::unordered_map<std::string, rc::detail::Reproduce> reproduce;
  std::string seed_origin;
  std::string cases_origin;
};

inline bool has_key(const std::string& rc_params, const std::string& key) {
  std::istringstream words(rc_params);
  std::string word;
  while (words >> word) {
    if (word == key || word.rfind(key + "=", 0) == 0) return true;
  }
  return false;
}

inline int parse_case_count(const char* text) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  if (end == text || *end != '\0' || v < 1 || v > 100000000) {
    throw std::invalid_argument(
        std::string("TRANSFORMS_PROPERTY_CASES must be a whole number from 1 to 1e8, got '") +
        text + "'");
  }
  return static_cast<int>(v);
}

inline Settings load_settings() {
  rc::detail::Configuration defaults;
  defaults.testParams.seed = kDefaultSeed;
  defaults.testParams.maxSuccess = -1;  // "not given", filled in below
  const char* rc_params = std::getenv("RC_PARAMS");
  const rc::detail::Configuration config =
      rc_params != nullptr ? rc::detail::configFromString(rc_params, defaults) : defaults;
  Settings s{config.testParams, config.reproduce, "default", "default"};
  if (rc_params != nullptr && has_key(rc_params, "seed")) s.seed_origin = "from RC_PARAMS";
  if (s.params.maxSuccess >= 0) {
    s.cases_origin = "from RC_PARAMS";
  } else if (const char* cases = std::getenv("TRANSFORMS_PROPERTY_CASES")) {
    s.params.maxSuccess = parse_case_count(cases);
    s.cases_origin = "from TRANSFORMS_PROPERTY_CASES";
  } else {
    s.params.maxSuccess = kDefaultCases;
  }
  s.params.maxSize = std::min(s.params.maxSize, kMaxSize);
  return s;
}

/// Read once per process; a bad RC_PARAMS or TRANSFORMS_PROPERTY_CASES throws
/// from every property (each fails naming the problem).
inline const Settings& settings() {
  static const Settings s = load_settings();
  return s;
}

/// The RC_PARAMS value that replays this run.
inline std::string replay_params() {
  const Settings& s = settings();
  std::string r = "seed=" + std::to_string(s.params.seed) +
                  " max_success=" + std::to_string(s.params.maxSuccess);
  if (s.params.maxSize != kMaxSize) r += " max_size=" + std::to_string(s.params.maxSize);
  if (s.params.disableShrinking) r += " noshrink=1";
  return r;
}

inline std::string this_executable() {
  std::error_code ec;
  const auto path = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("<this test binary>") : path.string();
}

// ---- regression files ----------------------------------------------------------------

/// The test source as the compiler named it. A relative name (ccache with
/// CCACHE_BASEDIR rewrites the source path, and so __FILE__, relative to the
/// compiler's working directory, the build root) is resolved against the
/// first of the working directory and the folders above this binary in which
/// it exists: CTest runs each binary in its own folder, below the build root.
inline std::filesystem::path resolved_source(const std::filesystem::path& source) {
  std::error_code ec;
  if (source.is_absolute() || std::filesystem::exists(source, ec)) return source;
  std::filesystem::path dir = std::filesystem::path(this_executable()).parent_path();
  for (int up = 0; up < 4 && !dir.empty(); ++up, dir = dir.parent_path()) {
    if (std::filesystem::exists(dir / source, ec)) return dir / source;
  }
  return source;
}

/// regressions/<unit>.txt next to the test source <unit>_properties.cc.
inline std::filesystem::path regression_file(const std::string& source_file) {
  const std::filesystem::path source = resolved_source(source_file);
  std::string unit = source.stem().string();
  const std::string suffix = "_properties";
  if (unit.size() > suffix.size() &&
      unit.compare(unit.size() - suffix.size(), suffix.size(), suffix) == 0) {
    unit.resize(unit.size() - suffix.size());
  }
  std::filesystem::path folder = source.parent_path() / "regressions";
  if (const char* override_folder = std::getenv("TRANSFORMS_PROPERTY_REGRESSIONS"))
    folder = override_folder;
  return folder / (unit + ".txt");
}

struct RegressionLine {
  int number;        ///< line number in the file, from 1
  std::string name;  ///< the property it belongs to
  std::string text;  ///< its arguments, as tokens
};

/// The regression lines of a file: "<Unit.Law> <argument tokens>", one per
/// line; blank lines and anything after '#' are ignored. Read once per file;
/// a missing file throws (a property whose regression cases silently vanished
/// would pass for the wrong reason).
inline const std::vector<RegressionLine>& regression_lines(const std::filesystem::path& file) {
  static std::map<std::string, std::vector<RegressionLine>> cache;
  const auto found = cache.find(file.string());
  if (found != cache.end()) return found->second;
  std::ifstream in(file);
  if (!in) {
    throw std::runtime_error(
        "regression file " + file.string() +
        " cannot be read (TRANSFORMS_PROPERTY_REGRESSIONS names another folder)");
  }
  std::vector<RegressionLine> lines;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream words(line);
    std::string name;
    if (!(words >> name)) continue;
    std::string rest;
    std::getline(words, rest);
    lines.push_back({number, name, rest});
  }
  return cache.emplace(file.string(), std::move(lines)).first->second;
}

/// Properties defined per source file, for the check that every regression
/// line names one.
inline std::map<std::string, std::set<std::string>>& registered_properties() {
  static std::map<std::string, std::set<std::string>> by_file;
  return by_file;
}

inline bool register_property(const char* source_file, const char* name) {
  registered_properties()[source_file].insert(name);
  return true;
}

// ---- arguments: names, drawing, reading, writing ------------------------------------------

/// The parameter names of "(const Quaternion& a, const Vec3& p_b)": {"a", "p_b"}.
inline std::vector<std::string> argument_names(const std::string& parameter_list,
                                               std::size_t count) {
  std::vector<std::string> names;
  std::string current;
  int depth = 0;
  const auto finish = [&] {
    std::size_t end = current.size();
    while (end > 0 && current[end - 1] == ' ') --end;
    std::size_t begin = end;
    while (begin > 0 && (std::isalnum(static_cast<unsigned char>(current[begin - 1])) ||
                         current[begin - 1] == '_')) {
      --begin;
    }
    names.push_back(current.substr(begin, end - begin));
    current.clear();
  };
  for (std::size_t i = 1; i + 1 < parameter_list.size(); ++i) {  // inside the outer parentheses
    const char c = parameter_list[i];
    if (c == '<' || c == '(' || c == '[') ++depth;
    if (c == '>' || c == ')' || c == ']') --depth;
    if (c == ',' && depth == 0) {
      finish();
    } else {
      current += c;
    }
  }
  if (!current.empty()) finish();
  if (names.size() != count) {
    names.clear();
    for (std::size_t i = 0; i < count; ++i) names.push_back("argument " + std::to_string(i + 1));
  }
  return names;
}

template <class Tuple, std::size_t... I>
Tuple draw_arguments(const std::vector<std::string>& names, std::index_sequence<I...>) {
  // Braced initialization draws left to right, so the draws are reproducible.
  return Tuple{*rc::gen::arbitrary<std::tuple_element_t<I, Tuple>>().as(names[I])...};
}

template <class Tuple, std::size_t... I>
Tuple read_arguments(const std::string& text, std::index_sequence<I...>) {
  Reader in(text);
  Tuple args;
  ((std::get<I>(args) = Text<std::tuple_element_t<I, Tuple>>::read(in)), ...);
  if (!in.at_end()) in.fail("unexpected text after the arguments");
  return args;
}

template <class Tuple, std::size_t... I>
std::string argument_tokens(const Tuple& args, std::index_sequence<I...>) {
  std::string out;
  ((out += " " + Text<std::tuple_element_t<I, Tuple>>::token(std::get<I>(args))), ...);
  return out;
}

template <class Tuple, std::size_t... I>
std::string argument_display(const Tuple& args, const std::vector<std::string>& names,
                             std::index_sequence<I...>) {
  std::string out;
  ((out += "    " + names[I] + " = " + show(std::get<I>(args)) + "\n"), ...);
  return out;
}

// ---- running ------------------------------------------------------------------------------

/// A listener that prints nothing: the harness reports for itself.
class QuietListener final : public rc::detail::TestListener {
 public:
  void onTestCaseFinished(const rc::detail::CaseDescription&) override {}
  void onShrinkTried(const rc::detail::CaseDescription&, bool) override {}
  void onTestFinished(const rc::detail::TestMetadata&, const rc::detail::TestResult&) override {}
};

inline std::string describe_result(const rc::detail::TestResult& result) {
  std::ostringstream out;
  rc::detail::printResultMessage(result, out);
  return out.str();
}

inline std::string closest_approach_summary() {
  std::string out;
  for (const auto& [name, ratio] : closest_approach()) {
    out += out.empty() ? "" : ", ";
    out += name + " " + (ratio == 0.0 ? std::string("exact") : g_string(ratio, 2));
  }
  return out;
}

template <class... Args>
void check(const PropertyInfo& info, Kind kind, void (*law)(Args...)) {
  using Tuple = std::tuple<std::decay_t<Args>...>;
  using Indices = std::index_sequence_for<Args...>;
  const Settings& s = settings();
  const std::vector<std::string> names = argument_names(info.arguments, sizeof...(Args));
  const std::filesystem::path file = regression_file(info.source_file);
  std::vector<RegressionLine> lines;
  for (const RegressionLine& line : regression_lines(file)) {
    if (line.name == info.name) lines.push_back(line);
  }
  const char* what = kind == Kind::kLaw ? "law" : "witness search";
  std::cout << "[ property ] " << info.name << " (" << what << "): seed " << s.params.seed << " ("
            << s.seed_origin << "), " << s.params.maxSuccess << " cases (" << s.cases_origin
            << "), " << lines.size() << " regression case(s) from " << file.string() << "\n";
  closest_approach().clear();

  const auto regression_entry = [&](const Tuple& args) {
    return info.name + argument_tokens(args, Indices{});
  };
  const auto replay = [&] {
    return "RC_PARAMS=\"" + replay_params() + "\" " + this_executable() +
           " --gtest_filter=" + info.name;
  };
  const std::unordered_map<std::string, rc::detail::Reproduce> no_reproduce;
  QuietListener listener;

  // 1. The regression cases, each once.
  for (const RegressionLine& line : lines) {
    const std::string where = file.string() + ":" + std::to_string(line.number);
    Tuple args;
    try {
      args = read_arguments<Tuple>(line.text, Indices{});
    } catch (const ParseError& e) {
      ADD_FAILURE() << where << ": regression line for " << info.name
                    << " does not read: " << e.what();
      continue;
    }
    rc::detail::TestParams once;
    once.maxSuccess = 1;
    once.disableShrinking = true;
    rc::detail::TestMetadata metadata;
    metadata.id = info.name + "/regression";
    const auto result = rc::detail::checkTestable([&] { std::apply(law, args); }, metadata, once,
                                                  listener, no_reproduce);
    const auto* failure = result.template is<rc::detail::FailureResult>()
                              ? &result.template get<rc::detail::FailureResult>()
                              : nullptr;
    if (kind == Kind::kLaw && failure != nullptr) {
      ADD_FAILURE() << info.name << " fails its regression case " << where << ":\n"
                    << argument_display(args, names, Indices{}) << "  " << failure->description;
    } else if (kind == Kind::kWitness &&
               (failure == nullptr ||
                failure->description.find(kNotAWitness) != std::string::npos)) {
      ADD_FAILURE() << info.name << ": regression witness " << where
                    << " no longer refutes the claim:\n"
                    << argument_display(args, names, Indices{})
                    << (failure != nullptr ? "  " + failure->description
                                           : std::string("  (the claim held)"));
    }
  }

  // 2. Generated cases. The last failing arguments are the shrunk
  //    counterexample: shrinking adopts a candidate only if it fails, and the
  //    last one it adopts is where it stops.
  std::optional<Tuple> last_failure;
  const auto testable = [&] {
    const Tuple args = draw_arguments<Tuple>(names, Indices{});
    try {
      std::apply(law, args);
    } catch (const rc::detail::CaseResult& r) {
      if (r.type == rc::detail::CaseResult::Type::Failure) last_failure = args;
      throw;
    } catch (...) {
      last_failure = args;
      throw;
    }
  };
  if (!s.reproduce.empty() && s.reproduce.count(info.name) == 0) {
    std::cout << "[ property ] " << info.name
              << ": generated cases skipped (RC_PARAMS reproduce= names other properties)\n";
    return;
  }
  rc::detail::TestMetadata metadata;
  metadata.id = info.name;
  metadata.description = info.name;
  const rc::detail::TestResult result =
      rc::detail::checkTestable(testable, metadata, s.params, listener, s.reproduce);

  if (result.template is<rc::detail::SuccessResult>()) {
    const auto* success = &result.template get<rc::detail::SuccessResult>();
    if (kind == Kind::kLaw) {
      std::cout << "[ property ] " << info.name << ": holds for " << success->numSuccess
                << " cases; closest approach to each tolerance (error / tolerance): "
                << closest_approach_summary() << "\n";
    } else {
      ADD_FAILURE() << info.name << ": no witness in " << success->numSuccess
                    << " cases: the claim, expected to be false, held for every one.\nReplay: "
                    << replay();
    }
  } else if (result.template is<rc::detail::FailureResult>()) {
    const auto* failure = &result.template get<rc::detail::FailureResult>();
    const std::string counterexample =
        last_failure ? argument_display(*last_failure, names, Indices{}) : describe_result(result);
    const std::string entry =
        last_failure ? regression_entry(*last_failure) : std::string("(unavailable)");
    const std::size_t shrinks = failure->reproduce.shrinkPath.size();
    if (kind == Kind::kWitness && failure->description.find(kNotAWitness) == std::string::npos) {
      std::cout << "[ property ] " << info.name << ": witness found after " << failure->numSuccess
                << " cases, shrunk in " << shrinks << " step(s):\n"
                << counterexample << "  " << failure->description
                << "\n  regression line: " << entry << "\n";
    } else {
      ADD_FAILURE() << info.name << " is false. Counterexample, shrunk in " << shrinks
                    << " step(s) after " << failure->numSuccess << " passing cases:\n"
                    << counterexample << "  " << failure->description << "\n"
                    << "Keep it as a regression case: add this line to " << file.string() << ":\n  "
                    << entry << "\nReplay this run: " << replay();
    }
  } else {
    ADD_FAILURE() << info.name << ": " << describe_result(result) << "\nReplay: " << replay();
  }
}

// ---- the check that every regression line names a property of its file ------------------------

class RegressionNamesTest : public ::testing::Test {
 public:
  void TestBody() override {
    for (const auto& [source, names] : registered_properties()) {
      const std::filesystem::path file = regression_file(source);
      for (const RegressionLine& line : regression_lines(file)) {
        if (names.count(line.name) == 0) {
          std::string known;
          for (const std::string& n : names) known += "\n  " + n;
          ADD_FAILURE() << file.string() << ":" << line.number << " names '" << line.name
                        << "', which is not a property of " << source
                        << "; its properties are:" << known;
        }
      }
    }
  }
};

/// Prints the run's seed and case count once, before any test.
class SettingsBanner : public ::testing::Environment {
 public:
  void SetUp() override {
    try {
      const Settings& s = settings();
      std::cout << "transforms properties: seed " << s.params.seed << " (" << s.seed_origin << "), "
                << s.params.maxSuccess << " cases per property (" << s.cases_origin
                << "). Replay with RC_PARAMS=\"" << replay_params()
                << "\"; TRANSFORMS_PROPERTY_CASES=N sets the case count.\n";
    } catch (const std::exception& e) {
      std::cout << "transforms properties: bad settings: " << e.what() << "\n";
    }
  }
};

inline const bool kHarnessRegistered = [] {
  ::testing::AddGlobalTestEnvironment(new SettingsBanner);
  ::testing::RegisterTest("PropertyRegressions", "EveryLineNamesAPropertyOfItsFile", nullptr,
                          nullptr, __FILE__, __LINE__,
                          []() -> ::testing::Test* { return new RegressionNamesTest; });
  return true;
}();

}  // namespace transforms::properties

#define TRANSFORMS_PROPERTY_DEFINE(Unit, Law, ArgList, kind)                         \
  static void transforms_property_##Unit##_##Law ArgList;                            \
  [[maybe_unused]] static const bool transforms_property_registered_##Unit##_##Law = \
      ::transforms::properties::register_property(__FILE__, #Unit "." #Law);         \
  TEST(Unit, Law) {                                                                  \
    ::transforms::properties::check({#Unit "." #Law, __FILE__, #ArgList}, kind,      \
                                    &transforms_property_##Unit##_##Law);            \
  }                                                                                  \
  static void transforms_property_##Unit##_##Law ArgList

/// A law: its body must hold for every generated argument list.
#define TRANSFORMS_PROPERTY(Unit, Law, ArgList) \
  TRANSFORMS_PROPERTY_DEFINE(Unit, Law, ArgList, ::transforms::properties::Kind::kLaw)

/// A witness search: its body states a claim expected to be false and calls
/// witness() on a case that refutes it; the test passes when one is found.
#define TRANSFORMS_WITNESS(Unit, Law, ArgList) \
  TRANSFORMS_PROPERTY_DEFINE(Unit, Law, ArgList, ::transforms::properties::Kind::kWitness)
