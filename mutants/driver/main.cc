// mutation_driver: runs the mutation suite described by a manifest (written by
// mutants/CMakeLists.txt) against the signatures in the mutant catalog
// (mutants/catalog/mutation.json).
//
//   1. Baseline: every suite and the scene program, linked with the real
//      toolkit, must pass (scene figures ~0). If not, it stops and says so.
//   2. Each mutant: every suite relinked against it, and the scene program,
//      each with a time limit of max(factor * its baseline time, minimum).
//      A crash or hang is localized to the test and reported as such.
//   3. Each mutant's results are checked against its signature; the kill
//      matrix is printed and written as kill_matrix.json / kill_matrix.md.
// Exit status: 0 all as documented, 1 a mutant does not match its signature,
// 2 the baseline is not green, 3 bad manifest or catalog.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "process.h"
#include "report.h"
#include "signatures.h"
#include "suite_run.h"

namespace mutation {
namespace {

struct ManifestSuite {
  std::string name;
  std::string label;
  std::filesystem::path executable;
  std::map<std::string, std::string> environment;
  std::vector<std::string> launcher;  // see SuiteJob::launcher
};

struct ManifestMutant {
  std::string id;
  std::vector<std::string> sources;
  std::vector<std::string> recompiled;  // what a header mutant compiled again
  // Set over each suite's own (a shared-library mutant: LD_LIBRARY_PATH).
  std::map<std::string, std::string> environment;
  std::map<std::string, std::filesystem::path> suites;
  std::filesystem::path scene;
};

struct Manifest {
  std::filesystem::path catalog;
  std::filesystem::path output_dir;
  std::vector<std::string> scene_measurements;
  std::filesystem::path scene;
  std::vector<ManifestSuite> suites;
  std::vector<ManifestMutant> mutants;
  std::vector<StaleEntry> stale;  // catalog entries left out (their text was not found)
  bool debug_checks = true;       // the toolkit was built without NDEBUG
  bool sanitized = false;         // ... and with AddressSanitizer
};

// A manifest entry's "environment": NAME=VALUE strings, as a map; `owner`
// ("suite unit", "mutant quat-convention") names the entry in the error.
std::map<std::string, std::string> environment_of(const nlohmann::json& entry,
                                                  const std::string& owner) {
  std::map<std::string, std::string> environment;
  for (const auto& assignment : entry.value("environment", nlohmann::json::array())) {
    const std::string text = assignment.get<std::string>();
    const auto equals = text.find('=');
    if (equals == std::string::npos) throw std::runtime_error(owner + ": bad environment " + text);
    environment[text.substr(0, equals)] = text.substr(equals + 1);
  }
  return environment;
}

Manifest load_manifest(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read manifest " + path.string());
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) throw std::runtime_error(path.string() + " is not valid JSON");
  Manifest m;
  m.catalog = j.at("catalog").get<std::string>();
  m.output_dir = j.at("output_dir").get<std::string>();
  m.scene = j.value("scene", "");
  m.scene_measurements = j.at("scene_measurements").get<std::vector<std::string>>();
  for (const auto& s : j.at("suites")) {
    ManifestSuite suite{s.at("name").get<std::string>(),
                        s.at("label").get<std::string>(),
                        s.at("executable").get<std::string>(),
                        {},
                        {}};
    suite.environment = environment_of(s, "suite " + suite.name);
    suite.launcher = s.value("launcher", std::vector<std::string>());
    m.suites.push_back(std::move(suite));
  }
  for (const auto& x : j.at("mutants")) {
    ManifestMutant mutant;
    mutant.id = x.at("id").get<std::string>();
    mutant.sources = x.at("sources").get<std::vector<std::string>>();
    for (const auto& [suite, exe] : x.at("suites").items())
      mutant.suites[suite] = exe.get<std::string>();
    mutant.scene = x.value("scene", "");
    mutant.recompiled = x.value("recompiled", std::vector<std::string>());
    mutant.environment = environment_of(x, "mutant " + mutant.id);
    m.mutants.push_back(std::move(mutant));
  }
  m.debug_checks = j.value("debug_checks", true);
  m.sanitized = j.value("sanitized", false);
  for (const auto& x : j.value("stale", nlohmann::json::array()))
    m.stale.push_back({x.at("id").get<std::string>(), x.at("problem").get<std::string>()});
  return m;
}

// Runs tasks on `jobs` threads.
void run_all(std::vector<std::function<void()>>& tasks, int jobs) {
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (int i = 0; i < std::max(1, jobs); ++i) {
    workers.emplace_back([&] {
      for (std::size_t k = next++; k < tasks.size(); k = next++) tasks[k]();
    });
  }
  for (std::thread& worker : workers) worker.join();
}

// The scene program's stdout, parsed; null (and `detail`) if it failed.
nlohmann::json run_scene(const std::filesystem::path& exe, const std::filesystem::path& dir,
                         double limit, std::string& detail, double& seconds) {
  std::filesystem::create_directories(dir);
  const ProcessResult r =
      run_process({exe.string()}, {}, dir / "scene.json", dir / "scene.err", limit);
  detail = r.describe();
  seconds = r.seconds;
  if (r.outcome != ProcessResult::Outcome::kExited || r.exit_code != 0) return nullptr;
  std::ifstream in(dir / "scene.json");
  nlohmann::json scene = nlohmann::json::parse(in, nullptr, false);
  if (scene.is_discarded()) {
    detail = "scene output is not JSON";
    return nullptr;
  }
  return scene;
}

// The command line as the results file shows it: paths under the working
// folder relative to it (no machine's absolute paths in a committed file),
// led by the harnesses' case counts when the environment sets them (the
// suites inherit them: ci/sanitize.sh's pass runs fewer cases), so the line
// replays the run.
std::string joined_command(int argc, char** argv) {
  const std::string here = std::filesystem::current_path().string() + "/";
  std::string command;
  for (const char* name : {"TRANSFORMS_PROPERTY_CASES", "TRANSFORMS_DIFF_SAMPLES"}) {
    if (const char* value = std::getenv(name)) command += std::string(name) + "=" + value + " ";
  }
  for (int i = 0; i < argc; ++i) {
    std::string word = i == 0 ? "mutation_driver" : argv[i];
    for (std::size_t at; (at = word.find(here)) != std::string::npos;) word.erase(at, here.size());
    command += (i ? " " : "") + word;
  }
  return command;
}

struct Options {
  std::string manifest_path, output_dir, results_file;
  int jobs = 2;
  double time_factor = 10.0;
  // The floor is not start-up jitter alone: a failing suite can take far longer
  // than it does passing (unit_batch_test writes 26 MB of failure messages for
  // one failing test, ~2.5 s against 0.03 s green).
  double min_time_limit = 10.0;
  double baseline_time_limit = 600.0;
  std::optional<std::uint64_t> rc_seed;
  std::vector<std::string> only;
  std::vector<std::string> suite_patterns;
  double output_limit_mb = 32.0;
};

void add_options(CLI::App& app, Options& o) {
  app.add_option("--manifest", o.manifest_path, "manifest.json written by mutants/CMakeLists.txt")
      ->required();
  app.add_option("--jobs", o.jobs, "suites run at once")->check(CLI::Range(1, 64));
  app.add_option("--time-factor", o.time_factor,
                 "a mutant's suite may take this many times its baseline time")
      ->check(CLI::PositiveNumber);
  app.add_option("--min-time-limit", o.min_time_limit, "seconds; floor of the time limit")
      ->check(CLI::PositiveNumber);
  app.add_option("--baseline-time-limit", o.baseline_time_limit,
                 "seconds allowed to each baseline suite")
      ->check(CLI::PositiveNumber);
  app.add_option("--output-limit-mb", o.output_limit_mb,
                 "a run writing more than this (MB) is stopped and its tests run one by one; a "
                 "test stopped so counts as failed if it wrote GoogleTest failure messages")
      ->check(CLI::PositiveNumber);
  app.add_option("--rc-seed", o.rc_seed,
                 "RapidCheck seed for every suite whose RC_PARAMS names none (default: leave "
                 "RC_PARAMS alone, so each suite uses its own fixed default seed, exactly as "
                 "ctest runs it)");
  app.add_option("--only", o.only, "run only these mutant ids (the baseline always runs)");
  app.add_option("--suites", o.suite_patterns,
                 "run only the suites matching these globs (for iterating; the report says so, and "
                 "a signature naming a check outside them reports it as matching no check)");
  app.add_option("--output-dir", o.output_dir,
                 "where kill_matrix.{json,md} and the logs go (default: the manifest's)");
  app.add_option("--results-file", o.results_file,
                 "also write the Markdown kill matrix here (mutants/results/kill_matrix.md is "
                 "written so)");
}

// The problem that makes the manifest and the catalog disagree, or "".
std::string mismatch(const Manifest& manifest, const SignatureFile& signatures,
                     const std::vector<std::string>& only) {
  std::set<std::string> ids;
  for (const Signature& s : signatures.mutants) ids.insert(s.id);
  for (const ManifestMutant& m : manifest.mutants) {
    if (!ids.count(m.id)) return "mutant " + m.id + " was built but has no catalog entry";
  }
  for (const std::string& id : only) {
    if (!ids.count(id)) return "--only " + id + ": no such mutant";
  }
  return "";
}

// The baseline and every mutant see the same RapidCheck cases: the property
// harness's fixed default seed, or RC_PARAMS from the environment (the
// driver's or the suite's test ENVIRONMENT), or --rc-seed added to it.
// Returns the driver's own RC_PARAMS.
std::string apply_rc_seed(Manifest& manifest, const std::optional<std::uint64_t>& rc_seed) {
  std::string rc_params = std::getenv("RC_PARAMS") ? std::getenv("RC_PARAMS") : "";
  if (!rc_seed) return rc_params;
  const auto with_seed = [&](std::string params) {
    if (params.find("seed=") == std::string::npos)
      params += (params.empty() ? "" : " ") + ("seed=" + std::to_string(*rc_seed));
    return params;
  };
  for (ManifestSuite& suite : manifest.suites) {
    suite.environment["RC_PARAMS"] = with_seed(
        suite.environment.count("RC_PARAMS") ? suite.environment["RC_PARAMS"] : rc_params);
  }
  return with_seed(rc_params);
}

// Everything one run needs, shared by its stages.
struct Run {
  Options options;
  Manifest manifest;
  SignatureFile signatures;
  RunReport report;
  std::filesystem::path out;
  std::uintmax_t output_limit = 0;
  double scene_seconds = 0.0;
  std::string scene_detail;  // how the baseline scene run ended
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  std::mutex mutex;
};

// Writes kill_matrix.{json,md} (and --results-file), prints the Markdown;
// returns `status`, or 3 if a file cannot be written.
int finish(Run& run, int status) {
  RunReport& report = run.report;
  report.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - run.start).count();
  const std::string markdown = to_markdown(report);
  try {
    write_atomically(run.out / "kill_matrix.json", to_json(report).dump(2) + "\n");
    write_atomically(run.out / "kill_matrix.md", markdown);
    if (!run.options.results_file.empty()) write_atomically(run.options.results_file, markdown);
  } catch (const std::exception& error) {
    std::cerr << "mutation_driver: " << error.what() << "\n";
    return 3;
  }
  std::cout << "\n"
            << markdown << "\nwritten: " << (run.out / "kill_matrix.json").string() << ", "
            << (run.out / "kill_matrix.md").string()
            << (run.options.results_file.empty() ? "" : ", " + run.options.results_file) << "\n";
  return status;
}

// 1a. Every suite and the scene, linked with the real toolkit.
void run_baseline(Run& run) {
  const Options& o = run.options;
  std::vector<std::function<void()>> tasks;
  for (const ManifestSuite& suite : run.manifest.suites) {
    tasks.push_back([&run, &o, suite] {
      SuiteRun result =
          run_suite({suite.name, suite.executable, suite.environment, run.out / "baseline",
                     o.baseline_time_limit, run.output_limit, suite.launcher});
      std::lock_guard<std::mutex> lock(run.mutex);
      run.report.baseline[suite.name] = std::move(result);
    });
  }
  run_all(tasks, o.jobs);
  if (run.manifest.scene.empty()) return;  // a set without scene figures (generated)
  run.report.baseline_scene = run_scene(run.manifest.scene, run.out / "baseline",
                                        o.baseline_time_limit, run.scene_detail, run.scene_seconds);
}

// 1b. What is wrong with the baseline, into report.baseline_problems.
void judge_baseline(Run& run) {
  RunReport& report = run.report;
  for (const ManifestSuite& suite : run.manifest.suites) {
    const SuiteRun& result = report.baseline[suite.name];
    std::cout << "  " << suite.name << ": " << to_string(result.status) << ", "
              << result.tests.size() << " tests, " << result.seconds << " s\n";
    if (result.status != SuiteStatus::kPassed) {
      std::string failing;
      for (const TestResult& t : result.tests) {
        if (t.state != TestState::kPassed && t.state != TestState::kSkipped)
          failing += " " + t.name;
      }
      report.baseline_problems.push_back(suite.name + " is " + to_string(result.status) + " (" +
                                         result.detail + ")" +
                                         (failing.empty() ? "" : ":" + failing));
    } else if (result.tests.empty()) {
      report.baseline_problems.push_back(suite.name + " ran no test");
    }
  }
  if (run.manifest.scene.empty()) return;
  if (!report.baseline_scene.is_object()) {
    report.baseline_problems.push_back("the scene program failed: " + run.scene_detail);
    return;
  }
  const double tolerance = run.signatures.scene_baseline_tolerance;
  for (const std::string& key : run.manifest.scene_measurements) {
    const nlohmann::json value = report.baseline_scene.value(key, nlohmann::json());
    if (!value.is_number() || !(std::fabs(value.get<double>()) <= tolerance)) {
      report.baseline_problems.push_back("scene figure " + key + " of the real toolkit is " +
                                         value.dump() + ", not ~0 (tolerance " +
                                         std::to_string(tolerance) + ")");
    }
  }
}

// 2. Every selected mutant: each suite relinked against it, and the scene.
void run_mutants(Run& run, const std::vector<const ManifestMutant*>& selected) {
  const Options& o = run.options;
  std::map<std::string, const Signature*> signature_of;
  for (const Signature& s : run.signatures.mutants) signature_of[s.id] = &s;
  run.report.mutants.resize(selected.size());
  std::vector<std::function<void()>> tasks;
  for (std::size_t i = 0; i < selected.size(); ++i) {
    const ManifestMutant& m = *selected[i];
    MutantReport& r = run.report.mutants[i];
    r.signature = *signature_of.at(m.id);
    r.sources = m.sources;
    r.recompiled = m.recompiled;
    for (const ManifestSuite& suite : run.manifest.suites) {
      const auto exe = m.suites.find(suite.name);
      if (exe == m.suites.end()) continue;
      const double limit =
          std::max(o.time_factor * run.report.baseline[suite.name].seconds, o.min_time_limit);
      std::map<std::string, std::string> environment = suite.environment;
      for (const auto& [key, value] : m.environment) environment[key] = value;
      tasks.push_back([&run, &m, &r, suite, limit, environment, exe_path = exe->second] {
        SuiteRun result = run_suite({suite.name, exe_path, environment, run.out / m.id, limit,
                                     run.output_limit, suite.launcher});
        std::lock_guard<std::mutex> lock(run.mutex);
        r.suites[suite.name] = std::move(result);
      });
    }
    if (m.scene.empty()) continue;
    const double scene_limit = std::max(o.time_factor * run.scene_seconds, o.min_time_limit);
    tasks.push_back([&run, &m, &r, scene_limit] {
      std::string detail;
      double seconds = 0.0;
      nlohmann::json scene = run_scene(m.scene, run.out / m.id, scene_limit, detail, seconds);
      std::lock_guard<std::mutex> lock(run.mutex);
      r.scene = std::move(scene);
      r.scene_detail = detail;
    });
  }
  std::cout << "mutants: " << selected.size() << ", " << tasks.size() << " runs on " << o.jobs
            << " jobs\n";
  run_all(tasks, o.jobs);
}

// 3. Each mutant's results against its signature.
void judge_mutants(Run& run, const std::vector<std::string>& universe) {
  for (MutantReport& r : run.report.mutants) {
    CheckStates states;
    std::vector<std::string> errors, unexplained;
    std::set<std::string> sanitizer_reports;
    for (const auto& [suite, result] : r.suites) {
      bool died = false;
      for (const TestResult& test : result.tests) {
        died = died || test.state == TestState::kCrashed || test.state == TestState::kHung;
      }
      if (result.status == SuiteStatus::kError)
        errors.push_back(suite + " (" + result.detail + ")");
      if (result.status == SuiteStatus::kCrashed && !died)
        unexplained.push_back(suite + " (" + result.detail + ")");
      for (const TestResult& test : result.tests) {
        states[suite + "/" + test.name] = test.state;
        if (test.state == TestState::kCrashed &&
            test.message.find(kSanitizerReport) != std::string::npos)
          sanitizer_reports.insert(suite + "/" + test.name);
      }
    }
    r.evaluation =
        evaluate(r.signature, states, universe, r.scene, errors, unexplained, sanitizer_reports);
    std::cout << "  " << r.signature.id << ": " << r.evaluation.outcome << ", "
              << r.evaluation.failed.size() << " failing checks"
              << (r.evaluation.problems.empty() ? ", matches its signature" : ", MISMATCH") << "\n";
    for (const std::string& problem : r.evaluation.problems)
      std::cout << "      " << problem << "\n";
  }
}

// Reads the manifest and the catalog and sets up the run; 0, or the exit code.
int prepare(Run& run, int argc, char** argv) {
  Options& o = run.options;
  try {
    run.manifest = load_manifest(o.manifest_path);
    run.signatures = load_signatures(run.manifest.catalog);
  } catch (const std::exception& error) {
    std::cerr << "mutation_driver: " << error.what() << "\n";
    return 3;
  }
  if (const std::string problem = mismatch(run.manifest, run.signatures, o.only);
      !problem.empty()) {
    std::cerr << "mutation_driver: " << problem << "\n";
    return 3;
  }
  if (!o.output_dir.empty()) run.manifest.output_dir = o.output_dir;
  if (!o.suite_patterns.empty()) {
    std::erase_if(run.manifest.suites, [&](const ManifestSuite& suite) {
      return std::none_of(o.suite_patterns.begin(), o.suite_patterns.end(),
                          [&](const std::string& pattern) { return matches(pattern, suite.name); });
    });
  }
  run.out = run.manifest.output_dir;
  std::filesystem::create_directories(run.out);
  run.output_limit = static_cast<std::uintmax_t>(o.output_limit_mb * 1024.0 * 1024.0);
  RunReport& report = run.report;
  report.command = joined_command(argc, argv);
  report.rc_params = apply_rc_seed(run.manifest, o.rc_seed);
  report.time_factor = o.time_factor;
  report.min_time_limit = o.min_time_limit;
  report.jobs = o.jobs;
  report.set = run.signatures.set;
  report.stale = run.manifest.stale;
  for (const ManifestSuite& suite : run.manifest.suites)
    report.suites.push_back({suite.name, suite.label});
  return 0;
}

int run(int argc, char** argv) {
  Run run;
  CLI::App app{
      "The mutation suite: baseline, then every mutant against its signature (mutants/README.md)."};
  add_options(app, run.options);
  CLI11_PARSE(app, argc, argv);
  if (const int status = prepare(run, argc, argv); status != 0) return status;

  const std::string& rc_params = run.report.rc_params;
  std::cout << "baseline: " << run.manifest.suites.size() << " suites and the scene; RC_PARAMS "
            << (rc_params.empty() ? std::string("unset (each property suite's own fixed seed)")
                                  : "\"" + rc_params + "\"")
            << "\n";
  run_baseline(run);
  judge_baseline(run);
  run.report.baseline_passed = run.report.baseline_problems.empty();
  if (!run.report.baseline_passed) {
    std::cout << "BASELINE NOT GREEN -- the mutation suite stops here; fix the real toolkit's "
                 "suites first:\n";
    for (const std::string& problem : run.report.baseline_problems)
      std::cout << "  " << problem << "\n";
    return finish(run, 2);
  }
  std::vector<std::string> universe;
  for (const ManifestSuite& suite : run.manifest.suites) {
    for (const TestResult& test : run.report.baseline[suite.name].tests)
      universe.push_back(suite.name + "/" + test.name);
  }
  std::vector<const ManifestMutant*> selected;
  std::set<std::string> debug_only;
  for (const Signature& s : run.signatures.mutants) {
    if ((s.debug_only && !run.manifest.debug_checks) ||
        (s.needs_sanitizer && !run.manifest.sanitized))
      debug_only.insert(s.id);
  }
  for (const ManifestMutant& m : run.manifest.mutants) {
    const auto& only = run.options.only;
    if (!only.empty() && std::find(only.begin(), only.end(), m.id) == only.end()) continue;
    if (debug_only.count(m.id)) {
      run.report.debug_only_skipped.push_back(m.id);
      continue;
    }
    selected.push_back(&m);
  }
  run_mutants(run, selected);
  judge_mutants(run, universe);
  return finish(run, passed(run.report) ? 0 : 1);
}

}  // namespace
}  // namespace mutation

int main(int argc, char** argv) { return mutation::run(argc, argv); }
