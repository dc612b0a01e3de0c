// mutation_driver: runs the mutation suite described by a manifest (written by
// mutants/CMakeLists.txt) against the signatures in mutants/signatures.json.
//
//   1. Baseline: every suite and the scene program, linked with the real
//      toolkit, must pass (scene figures ~0). If not, it stops and says so.
//   2. Each mutant: every suite relinked against it, and the scene program,
//      each with a time limit of max(factor * its baseline time, minimum).
//      A crash or hang is localized to the test and reported as such.
//   3. Each mutant's results are checked against its signature; the kill
//      matrix is printed and written as kill_matrix.json / kill_matrix.md.
// Exit status: 0 all as documented, 1 a mutant does not match its signature,
// 2 the baseline is not green, 3 bad manifest or signatures.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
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
};

struct ManifestMutant {
  std::string id;
  std::string define;
  std::vector<std::string> sources;
  std::map<std::string, std::filesystem::path> suites;
  std::filesystem::path scene;
};

struct Manifest {
  std::filesystem::path signatures;
  std::filesystem::path output_dir;
  std::vector<std::string> scene_measurements;
  std::filesystem::path scene;
  std::vector<ManifestSuite> suites;
  std::vector<ManifestMutant> mutants;
};

Manifest load_manifest(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read manifest " + path.string());
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) throw std::runtime_error(path.string() + " is not valid JSON");
  Manifest m;
  m.signatures = j.at("signatures").get<std::string>();
  m.output_dir = j.at("output_dir").get<std::string>();
  m.scene = j.at("scene").get<std::string>();
  m.scene_measurements = j.at("scene_measurements").get<std::vector<std::string>>();
  for (const auto& s : j.at("suites")) {
    ManifestSuite suite{s.at("name").get<std::string>(),
                        s.at("label").get<std::string>(),
                        s.at("executable").get<std::string>(),
                        {}};
    for (const auto& assignment : s.value("environment", nlohmann::json::array())) {
      const std::string text = assignment.get<std::string>();
      const auto equals = text.find('=');
      if (equals == std::string::npos)
        throw std::runtime_error("suite " + suite.name + ": bad environment " + text);
      suite.environment[text.substr(0, equals)] = text.substr(equals + 1);
    }
    m.suites.push_back(std::move(suite));
  }
  for (const auto& x : j.at("mutants")) {
    ManifestMutant mutant;
    mutant.id = x.at("id").get<std::string>();
    mutant.define = x.at("define").get<std::string>();
    mutant.sources = x.at("sources").get<std::vector<std::string>>();
    for (const auto& [suite, exe] : x.at("suites").items())
      mutant.suites[suite] = exe.get<std::string>();
    mutant.scene = x.at("scene").get<std::string>();
    m.mutants.push_back(std::move(mutant));
  }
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

std::string joined_command(int argc, char** argv) {
  std::string command;
  for (int i = 0; i < argc; ++i)
    command += (i ? " " : "") + std::string(i == 0 ? "mutation_driver" : argv[i]);
  return command;
}

int run(int argc, char** argv) {
  CLI::App app{
      "The mutation suite: baseline, then every mutant against its signature (mutants/README.md)."};
  std::string manifest_path, output_dir;
  int jobs = 2;
  double time_factor = 10.0;
  // The floor is not start-up jitter alone: a failing suite can take far longer
  // than it does passing (unit_batch_test writes 26 MB of failure messages for
  // one failing test, ~2.5 s against 0.03 s green).
  double min_time_limit = 10.0;
  double baseline_time_limit = 600.0;
  std::optional<std::uint64_t> rc_seed;
  std::vector<std::string> only;
  double output_limit_mb = 32.0;
  app.add_option("--manifest", manifest_path, "manifest.json written by mutants/CMakeLists.txt")
      ->required();
  app.add_option("--jobs", jobs, "suites run at once")->check(CLI::Range(1, 64));
  app.add_option("--time-factor", time_factor,
                 "a mutant's suite may take this many times its baseline time")
      ->check(CLI::PositiveNumber);
  app.add_option("--min-time-limit", min_time_limit, "seconds; floor of the time limit")
      ->check(CLI::PositiveNumber);
  app.add_option("--baseline-time-limit", baseline_time_limit,
                 "seconds allowed to each baseline suite")
      ->check(CLI::PositiveNumber);
  app.add_option("--output-limit-mb", output_limit_mb,
                 "a run writing more than this (MB) is stopped and its tests run one by one; a "
                 "test stopped so "
                 "counts as failed if it wrote GoogleTest failure messages")
      ->check(CLI::PositiveNumber);
  app.add_option("--rc-seed", rc_seed,
                 "RapidCheck seed for every suite whose RC_PARAMS names none (default: leave "
                 "RC_PARAMS alone, so "
                 "each suite uses its own fixed default seed, exactly as ctest runs it)");
  app.add_option("--only", only, "run only these mutant ids (the baseline always runs)");
  std::vector<std::string> suite_patterns;
  app.add_option("--suites", suite_patterns,
                 "run only the suites matching these globs (for iterating; the report says so, and "
                 "a signature "
                 "naming a check outside them reports it as matching no check)");
  app.add_option("--output-dir", output_dir,
                 "where kill_matrix.{json,md} and the logs go (default: the manifest's)");
  CLI11_PARSE(app, argc, argv);

  Manifest manifest;
  SignatureFile signatures;
  try {
    manifest = load_manifest(manifest_path);
    signatures = load_signatures(manifest.signatures);
  } catch (const std::exception& error) {
    std::cerr << "mutation_driver: " << error.what() << "\n";
    return 3;
  }
  if (!output_dir.empty()) manifest.output_dir = output_dir;
  if (!suite_patterns.empty()) {
    std::erase_if(manifest.suites, [&](const ManifestSuite& suite) {
      return std::none_of(suite_patterns.begin(), suite_patterns.end(),
                          [&](const std::string& pattern) { return matches(pattern, suite.name); });
    });
  }
  std::filesystem::create_directories(manifest.output_dir);

  // Every built mutant has a signature and every signature a built mutant.
  std::map<std::string, const Signature*> signature_of;
  for (const Signature& s : signatures.mutants) signature_of[s.id] = &s;
  for (const ManifestMutant& m : manifest.mutants) {
    const auto found = signature_of.find(m.id);
    if (found == signature_of.end() || found->second->define != m.define) {
      std::cerr << "mutation_driver: mutant " << m.id << " (" << m.define
                << ") has no matching signature\n";
      return 3;
    }
  }
  for (const std::string& id : only) {
    if (signature_of.find(id) == signature_of.end()) {
      std::cerr << "mutation_driver: --only " << id << ": no such mutant\n";
      return 3;
    }
  }

  // The baseline and every mutant see the same RapidCheck cases: the property
  // harness's fixed default seed, or RC_PARAMS from the environment (the
  // driver's or the suite's test ENVIRONMENT), or --rc-seed added to it.
  std::string rc_params = std::getenv("RC_PARAMS") ? std::getenv("RC_PARAMS") : "";
  if (rc_seed) {
    for (ManifestSuite& suite : manifest.suites) {
      std::string params =
          suite.environment.count("RC_PARAMS") ? suite.environment["RC_PARAMS"] : rc_params;
      if (params.find("seed=") == std::string::npos) {
        params += (params.empty() ? "" : " ") + ("seed=" + std::to_string(*rc_seed));
      }
      suite.environment["RC_PARAMS"] = params;
    }
    if (rc_params.find("seed=") == std::string::npos) {
      rc_params += (rc_params.empty() ? "" : " ") + ("seed=" + std::to_string(*rc_seed));
    }
  }

  const auto output_limit = static_cast<std::uintmax_t>(output_limit_mb * 1024.0 * 1024.0);
  RunReport report;
  report.command = joined_command(argc, argv);
  report.rc_params = rc_params;
  report.time_factor = time_factor;
  report.min_time_limit = min_time_limit;
  report.jobs = jobs;
  for (const ManifestSuite& suite : manifest.suites)
    report.suites.push_back({suite.name, suite.label});
  const auto start = std::chrono::steady_clock::now();
  const std::filesystem::path out = manifest.output_dir;
  std::mutex mutex;

  const auto finish = [&](int status) {
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string markdown = to_markdown(report);
    try {
      write_atomically(out / "kill_matrix.json", to_json(report).dump(2) + "\n");
      write_atomically(out / "kill_matrix.md", markdown);
    } catch (const std::exception& error) {
      std::cerr << "mutation_driver: " << error.what() << "\n";
      return 3;
    }
    std::cout << "\n"
              << markdown << "\nwritten: " << (out / "kill_matrix.json").string() << ", "
              << (out / "kill_matrix.md").string() << "\n";
    return status;
  };

  // 1. Baseline.
  std::cout << "baseline: " << manifest.suites.size() << " suites and the scene; RC_PARAMS "
            << (rc_params.empty() ? std::string("unset (each property suite's own fixed seed)")
                                  : "\"" + rc_params + "\"")
            << "\n";
  {
    std::vector<std::function<void()>> tasks;
    for (const ManifestSuite& suite : manifest.suites) {
      tasks.push_back([&, suite] {
        SuiteRun run = run_suite({suite.name, suite.executable, suite.environment, out / "baseline",
                                  baseline_time_limit, output_limit});
        std::lock_guard<std::mutex> lock(mutex);
        report.baseline[suite.name] = std::move(run);
      });
    }
    run_all(tasks, jobs);
  }
  std::string scene_detail;
  double scene_seconds = 0.0;
  report.baseline_scene =
      run_scene(manifest.scene, out / "baseline", baseline_time_limit, scene_detail, scene_seconds);
  for (const ManifestSuite& suite : manifest.suites) {
    const SuiteRun& run = report.baseline[suite.name];
    std::cout << "  " << suite.name << ": " << to_string(run.status) << ", " << run.tests.size()
              << " tests, " << run.seconds << " s\n";
    if (run.status != SuiteStatus::kPassed) {
      std::string failing;
      for (const TestResult& t : run.tests) {
        if (t.state != TestState::kPassed && t.state != TestState::kSkipped)
          failing += " " + t.name;
      }
      report.baseline_problems.push_back(suite.name + " is " + to_string(run.status) + " (" +
                                         run.detail + ")" + (failing.empty() ? "" : ":" + failing));
    } else if (run.tests.empty()) {
      report.baseline_problems.push_back(suite.name + " ran no test");
    }
  }
  if (!report.baseline_scene.is_object()) {
    report.baseline_problems.push_back("the scene program failed: " + scene_detail);
  } else {
    for (const std::string& key : manifest.scene_measurements) {
      const nlohmann::json value = report.baseline_scene.value(key, nlohmann::json());
      if (!value.is_number() ||
          !(std::fabs(value.get<double>()) <= signatures.scene_baseline_tolerance)) {
        report.baseline_problems.push_back(
            "scene figure " + key + " of the real toolkit is " + value.dump() +
            ", not ~0 (tolerance " + std::to_string(signatures.scene_baseline_tolerance) + ")");
      }
    }
  }
  report.baseline_passed = report.baseline_problems.empty();
  if (!report.baseline_passed) {
    std::cout << "BASELINE NOT GREEN -- the mutation suite stops here; fix the real toolkit's "
                 "suites first:\n";
    for (const std::string& problem : report.baseline_problems)
      std::cout << "  " << problem << "\n";
    return finish(2);
  }
  std::vector<std::string> universe;
  for (const ManifestSuite& suite : manifest.suites) {
    for (const TestResult& test : report.baseline[suite.name].tests)
      universe.push_back(suite.name + "/" + test.name);
  }

  // 2. Mutants.
  std::vector<const ManifestMutant*> selected;
  for (const ManifestMutant& m : manifest.mutants) {
    if (only.empty() || std::find(only.begin(), only.end(), m.id) != only.end())
      selected.push_back(&m);
  }
  report.mutants.resize(selected.size());
  std::vector<std::function<void()>> tasks;
  for (std::size_t i = 0; i < selected.size(); ++i) {
    const ManifestMutant& m = *selected[i];
    MutantReport& r = report.mutants[i];
    r.signature = *signature_of[m.id];
    r.sources = m.sources;
    for (const ManifestSuite& suite : manifest.suites) {
      const auto exe = m.suites.find(suite.name);
      if (exe == m.suites.end()) continue;
      const double limit =
          std::max(time_factor * report.baseline[suite.name].seconds, min_time_limit);
      tasks.push_back([&, suite, limit, exe_path = exe->second] {
        SuiteRun run =
            run_suite({suite.name, exe_path, suite.environment, out / m.id, limit, output_limit});
        std::lock_guard<std::mutex> lock(mutex);
        r.suites[suite.name] = std::move(run);
      });
    }
    const double scene_limit = std::max(time_factor * scene_seconds, min_time_limit);
    tasks.push_back([&, scene_limit] {
      std::string detail;
      double seconds = 0.0;
      nlohmann::json scene = run_scene(m.scene, out / m.id, scene_limit, detail, seconds);
      std::lock_guard<std::mutex> lock(mutex);
      r.scene = std::move(scene);
      r.scene_detail = detail;
    });
  }
  std::cout << "mutants: " << selected.size() << ", " << tasks.size() << " runs on " << jobs
            << " jobs\n";
  run_all(tasks, jobs);

  // 3. Signatures.
  for (std::size_t i = 0; i < selected.size(); ++i) {
    MutantReport& r = report.mutants[i];
    CheckStates states;
    std::vector<std::string> errors, unexplained;
    for (const auto& [suite, run] : r.suites) {
      bool died = false;
      for (const TestResult& test : run.tests) {
        died = died || test.state == TestState::kCrashed || test.state == TestState::kHung;
      }
      if (run.status == SuiteStatus::kError) errors.push_back(suite + " (" + run.detail + ")");
      if (run.status == SuiteStatus::kCrashed && !died)
        unexplained.push_back(suite + " (" + run.detail + ")");
      for (const TestResult& test : run.tests) states[suite + "/" + test.name] = test.state;
    }
    r.evaluation = evaluate(r.signature, states, universe, r.scene, errors, unexplained);
    std::cout << "  " << r.signature.id << ": " << r.evaluation.outcome << ", "
              << r.evaluation.failed.size() << " failing checks"
              << (r.evaluation.problems.empty() ? ", matches its signature" : ", MISMATCH") << "\n";
    for (const std::string& problem : r.evaluation.problems)
      std::cout << "      " << problem << "\n";
  }
  return finish(passed(report) ? 0 : 1);
}

}  // namespace
}  // namespace mutation

int main(int argc, char** argv) { return mutation::run(argc, argv); }
