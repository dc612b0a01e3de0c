// transforms_check: is an implementation of the chapter's transforms right,
// and if not, which of the classic bugs is it? See differential/check/README.md.
//
//   transforms_check --lib libyours.so [options]      a C ABI library (abi.h)
//   transforms_check [options] -- <command> [args]   any language (PROTOCOL.md)
//
// Exit status: 0 correct, 1 wrong (a check failed, crashed or hung), 2 bad
// invocation, or an implementation that could not be loaded or run.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <random>

#include "diagnosis.h"
#include "implementation.h"
#include "output.h"
#include "probes.h"
#include "protocol.h"
#include "report.h"
#include "scene.h"

namespace {

namespace fs = std::filesystem;
using transforms::check::Run;

fs::path own_directory() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path(".") : self.parent_path();
}

// The installed catalog next to the installed command, else the source tree's.
std::string default_catalog() {
  const fs::path installed =
      own_directory() / ".." / "share" / "transforms" / "check" / "mutation.json";
  if (fs::exists(installed)) return installed.lexically_normal().string();
  return TRANSFORMS_CHECK_SOURCE_CATALOG;
}

// --seed: decimal digits only, 0 to 2^64 - 1 (std::stoull took "-1" as
// 2^64 - 1 and accepted " 7" and "+7").
std::optional<std::uint64_t> parse_seed(std::string_view text) {
  std::uint64_t value = 0;
  if (text.empty() || text.find_first_not_of("0123456789") != std::string_view::npos)
    return std::nullopt;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

std::string quoted(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) {
    const bool plain = w.find_first_of(" \t'\"\\$") == std::string::npos && !w.empty();
    text += (text.empty() ? "" : " ") + (plain ? w : "'" + w + "'");
  }
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  // Everything after "--" is the command to run (the batch protocol path).
  std::vector<std::string> command;
  int own_argc = argc;
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]) == "--") {
      command.assign(argv + i + 1, argv + argc);
      own_argc = i;
      break;
    }
  }
  CLI::App app{
      "transforms_check: checks an implementation of the chapter's transforms against the laws and "
      "MuJoCo 2.2's mju_*, and names the catalog bug its failures match.\n"
      "  transforms_check --lib libyours.so            (C ABI: transforms_check/abi.h)\n"
      "  transforms_check -- python3 adapter.py ...    (any language: the batch protocol)\n"
      "Exit 0 correct, 1 wrong, 2 bad invocation or not loadable/runnable."};
  std::string library, seed_text = "0", json_path, catalog = default_catalog(),
                       runner = (own_directory() / "transforms_check_runner").string();
  int samples = 2000, timeout_ms = 20000;
  std::vector<std::string> only;
  bool verbose = false;
  app.add_option("--lib", library,
                 "a shared library exporting the tc_* functions of transforms_check/abi.h");
  app.add_option("--seed", seed_text,
                 "seed of the random samples, or \"random\" (printed either way)");
  app.add_option("--samples", samples, "samples per check (the first 6 are fixed simple cases)")
      ->check(CLI::Range(6, 1000000));
  app.add_option("--only", only, "check only these functions (e.g. --only rotate_vector)")
      ->delimiter(',');
  app.add_option("--timeout-ms", timeout_ms,
                 "time limit of one batch call; the child is stopped after it")
      ->check(CLI::Range(100, 3600000));
  app.add_option("--json", json_path,
                 "also write the JSON report (schema transforms.check/2) here");
  app.add_option("--catalog", catalog, "the mutant catalog to diagnose with")
      ->check(CLI::ExistingFile);
  app.add_option("--runner", runner, "the C ABI runner (default: next to this command)");
  app.add_flag("--verbose", verbose, "list passing checks too");
  try {
    app.parse(own_argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }
  if (library.empty() == command.empty()) {
    std::cerr << "transforms_check: give exactly one implementation: --lib <library.so> or -- "
                 "<command>\n";
    return 2;
  }
  for (const std::string& name : only) {
    if (!transforms::check::find_function(name)) {
      std::cerr << "transforms_check: --only " << name
                << ": no such function in transforms_check/abi.h\n";
      return 2;
    }
  }
  Run run;
  if (seed_text == "random") {
    run.options.seed = std::random_device{}();
  } else {
    const auto seed = parse_seed(seed_text);
    if (!seed) {
      std::cerr << "transforms_check: --seed " << transforms::check::printable(seed_text)
                << ": not a whole number from 0 to 18446744073709551615, or \"random\"\n";
      return 2;
    }
    run.options.seed = *seed;
  }
  if (auto why = transforms::check::check_outputs(json_path)) {
    std::cerr << "transforms_check: " << *why << "\n";
    return 2;
  }
  run.options.samples = samples;
  run.options.only = only;
  std::vector<std::string> child = command;
  if (!library.empty()) {
    if (!fs::exists(library)) {
      std::cerr << "transforms_check: --lib " << library << ": no such file\n";
      return 2;
    }
    child = {runner, fs::absolute(library).string()};
    run.implementation = transforms::check::printable(library);
    run.via = "C ABI, run by transforms_check_runner in a child process";
  } else {
    run.implementation = transforms::check::printable(quoted(command));
    run.via = "batch protocol, child process";
  }
  std::vector<std::string> replay = {"transforms_check"};
  if (!library.empty()) replay.insert(replay.end(), {"--lib", library});
  replay.insert(replay.end(),
                {"--seed", std::to_string(run.options.seed), "--samples", std::to_string(samples)});
  if (!only.empty()) {
    std::string joined;
    for (const std::string& o : only) joined += (joined.empty() ? "" : ",") + o;
    replay.insert(replay.end(), {"--only", joined});
  }
  if (!command.empty()) {
    replay.push_back("--");
    replay.insert(replay.end(), command.begin(), command.end());
  }
  run.replay = transforms::check::printable(quoted(replay));

  std::vector<transforms::check::CatalogEntry> entries;
  try {
    entries = transforms::check::load_catalog(catalog);
  } catch (const std::exception& e) {
    std::cerr << "transforms_check: " << e.what() << "\n";
    return 2;
  }

  const auto start = std::chrono::steady_clock::now();
  try {
    transforms::check::Implementation impl(child, std::chrono::milliseconds(timeout_ms));
    // The ABI as a contract both ways: with TRANSFORMS_CHECK_ASSERT_PRECONDITIONS
    // set, every input sent is checked against abi.h's preconditions (exit 3
    // naming the first that breaks one; the test check_inputs_meet_preconditions).
    if (std::getenv("TRANSFORMS_CHECK_ASSERT_PRECONDITIONS")) {
      impl.observe_inputs([](const transforms::check::FunctionSpec& f,
                             const std::vector<double>& inputs, int count) {
        for (int i = 0; i < count; ++i) {
          const std::string why = transforms::check::precondition_violation(
              f, inputs.data() + static_cast<std::ptrdiff_t>(i) * f.input_size());
          if (why.empty()) continue;
          std::cerr << "transforms_check: precondition broken: " << f.name << " sample " << i
                    << ": " << why << "\n";
          std::exit(3);
        }
      });
    }
    std::vector<std::string> missing_core;
    for (const auto& f : transforms::check::all_functions()) {
      (impl.provides(f.name) ? run.provided : run.not_provided).emplace_back(f.name);
      if (f.core && !impl.provides(f.name) && only.empty()) missing_core.emplace_back(f.name);
    }
    if (!missing_core.empty()) {
      std::cerr << "transforms_check: " << run.implementation
                << " does not provide the core function(s)";
      for (const std::string& n : missing_core) std::cerr << " tc_" << n;
      std::cerr << " (transforms_check/abi.h; --only checks a part)\n";
      return 2;
    }
    if (!only.empty() && std::none_of(only.begin(), only.end(), [&impl](const std::string& n) {
          return impl.provides(n);
        })) {
      std::cerr << "transforms_check: " << run.implementation
                << " provides none of the functions --only asks for; nothing to check\n";
      return 2;
    }
    const auto selected = [&only](std::string_view name) {
      return only.empty() || std::find(only.begin(), only.end(), name) != only.end();
    };
    run.checks = transforms::check::run_checks(impl, run.options);
    // Then the conventions. The precision they find sets how near a half
    // turn the other branch of a rotation vector is accepted: for a single
    // precision library the rotation-vector comparisons are judged again.
    run.conventions = transforms::check::probe_conventions(impl, run.options, selected);
    if (run.conventions.precision != "double") {
      transforms::check::RunOptions again = run.options;
      again.half_turn_slack = run.conventions.precision == "single"
                                  ? transforms::check::kSingleAgreement
                                  : transforms::check::kFits;
      again.only.clear();
      for (const char* f : {"quat_log", "quat_to_vel", "sub_quat"})  // with their laws
        if (selected(f)) again.only.emplace_back(f);
      if (!again.only.empty()) {
        for (transforms::check::CheckResult& redone : transforms::check::run_checks(impl, again)) {
          for (transforms::check::CheckResult& r : run.checks)
            if (r.name == redone.name) r = std::move(redone);
        }
      }
    }
    run.scene = transforms::check::measure_scene(impl, selected);
    run.accuracy = transforms::check::measure_accuracy(impl, run.options.seed, run.options.only);
    run.probe = transforms::check::probe_component_order(impl, run.options.seed, selected);
    run.checks.insert(run.checks.end(), run.conventions.euler_checks.begin(),
                      run.conventions.euler_checks.end());
    run.calls = impl.calls();
    run.samples_sent = impl.samples();
    impl.quit();
    // Output after a complete answer, or an end nobody asked for: a failure
    // of the function answered last (the call after it got a fresh child).
    for (const auto& fault : impl.faults()) {
      transforms::check::CheckResult protocol;
      protocol.name = fault.function + ".protocol";
      protocol.function = fault.function;
      protocol.against = "PROTOCOL.md";
      protocol.outcome = transforms::check::Outcome::kMalformed;
      protocol.message = fault.message;
      run.checks.push_back(protocol);
    }
  } catch (const transforms::check::LoadError& e) {
    std::cerr << "transforms_check: could not run the implementation: "
              << transforms::check::printable(e.message) << "\n";
    return 2;
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  run.diagnosis =
      transforms::check::diagnose(entries, run.checks, run.scene, run.probe, run.conventions);
  run.exit_status = run.diagnosis.kind == transforms::check::Diagnosis::Kind::kCorrect ? 0 : 1;
  return transforms::check::write_outputs(run, verbose, json_path);
}
