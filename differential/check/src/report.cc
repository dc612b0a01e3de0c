#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

namespace transforms::check {
namespace {

std::string sci(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", x);
  return buffer;
}

// The outcome and its message, the outcome named once: "crashed on a batch of
// 9: ..." and "malformed answer: ..." already open with it.
std::string outcome_text(const CheckResult& r) {
  const std::string outcome(to_string(r.outcome));
  if (r.message.empty()) return outcome;
  if (r.message.rfind(outcome, 0) == 0) return r.message;
  return outcome + ": " + r.message;
}

void print_counterexample(std::ostream& out, const char* label, const Counterexample& c) {
  out << "      " << label << ": sample " << c.sample << " (" << c.family << "): " << c.inputs
      << "\n"
      << "        got      " << c.got << "\n        expected " << c.expected << "\n        error "
      << sci(c.error) << " (allowed " << sci(c.allowed) << ")"
      << (c.note.empty() ? "" : ": " + c.note) << "\n";
}

nlohmann::json counterexample_json(const Counterexample& c) {
  const auto number = [](double x) -> nlohmann::json {
    if (std::isnan(x)) return "nan";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    return x;
  };
  return {{"sample", c.sample},  {"family", c.family},     {"inputs", c.inputs},
          {"got", c.got},        {"expected", c.expected}, {"error", number(c.error)},
          {"allowed", c.allowed}, {"note", c.note}};
}

}  // namespace

void print_summary(std::ostream& out, const Run& run, bool verbose) {
  out << "transforms_check: " << run.implementation << " (" << run.via << ")\n"
      << "seed " << run.options.seed << ", " << run.options.samples
      << " samples per check; replay: " << run.replay << "\n";
  out << "provided: " << run.provided.size() << " of "
      << run.provided.size() + run.not_provided.size() << " functions";
  if (!run.not_provided.empty()) {
    out << "; not provided:";
    for (const std::string& n : run.not_provided) out << ' ' << n;
  }
  out << "\n";
  int failures = 0, passes = 0;
  for (const CheckResult& r : run.checks) {
    if (r.outcome == Outcome::kNotProvided) continue;
    const bool bad = failed(r.outcome);
    bad ? ++failures : ++passes;
    if (!bad && !verbose) continue;
    out << (bad ? "  FAIL " : "  pass ") << r.name << " [" << r.against << "]";
    if (r.outcome == Outcome::kPass || r.outcome == Outcome::kFail ||
        r.outcome == Outcome::kNonFinite) {
      // The headline: the largest error and its own bound (with the ratio).
      out << ": largest error " << sci(r.worst_error) << " (allowed " << sci(r.worst_allowed)
          << "; " << sci(r.worst_ratio) << " of the bound at its closest)";
      if (bad) out << ", " << r.failures << " of " << r.samples << " samples";
    }
    if (bad && r.outcome != Outcome::kFail) {
      out << " -- " << outcome_text(r);
    } else if (!r.message.empty()) {
      out << ": " << r.message;
    }
    out << "\n";
    if (bad && r.first) print_counterexample(out, "first (simplest)", *r.first);
    if (bad && r.worst && r.first && r.worst->sample != r.first->sample)
      print_counterexample(out, "worst", *r.worst);
  }
  out << "checks: " << passes << " passed, " << failures << " failed";
  const auto skipped =
      std::count_if(run.checks.begin(), run.checks.end(),
                    [](const CheckResult& r) { return r.outcome == Outcome::kNotProvided; });
  if (skipped) out << ", " << skipped << " not provided";
  out << "\nscene (the chapter's, error in m):";
  for (const auto& [name, value] : run.scene) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, " %s %.4f", name.c_str(), value);
    out << buffer;
  }
  out << "\n";
  // The accuracy column: the function furthest above the toolkit's own bound
  // for the same operation (every one is in the JSON, and here with --verbose).
  const AccuracyResult* worst_accuracy = nullptr;
  for (const AccuracyResult& a : run.accuracy) {
    if (!a.measured) continue;
    if (verbose)
      out << "accuracy: " << a.function << " " << sci(a.rel_eps) << " eps (" << sci(a.ulps)
          << " ulps; the toolkit's bound " << a.ours_bound << ") at " << a.witness << "\n";
    const double ratio = a.rel_eps / std::max(a.ours_bound, 1.0);
    if (worst_accuracy == nullptr || ratio > worst_accuracy->rel_eps / std::max(worst_accuracy->ours_bound, 1.0))
      worst_accuracy = &a;
  }
  if (worst_accuracy != nullptr && !verbose)
    out << "accuracy: worst " << worst_accuracy->function << " " << sci(worst_accuracy->rel_eps)
        << " eps (the toolkit's bound " << worst_accuracy->ours_bound << ") at "
        << worst_accuracy->witness << "\n";
  for (const auto& [function, order] : run.probe) {
    out << "component order: " << function << " agrees with MuJoCo when its quaternions are fed as "
        << order << "\n";
  }
  for (const Finding& f : run.conventions.findings) {
    if (f.informational) out << "found: " << f.text << "\n";
  }
  if (run.conventions.any()) out << "conventions: " << run.conventions.line() << "\n";
  for (const std::string& f : run.conventions.unexplained)
    out << "conventions: " << f << " fits no convention of the probes (a bug, not a convention)\n";
  out << run.diagnosis.line << "\n";
  if (!run.diagnosis.bug.empty()) out << "  " << run.diagnosis.bug << "\n";
  if (run.diagnosis.kind == Diagnosis::Kind::kUnknown) {
    // The smallest counterexample: the first failing sample of the first failed
    // check (fixed, simplest cases come first).
    for (const CheckResult& r : run.checks) {
      if (!failed(r.outcome)) continue;
      out << "  smallest counterexample, " << r.name << ":";
      if (r.first) {
        out << "\n";
        print_counterexample(out, "first", *r.first);
      } else {
        out << " " << outcome_text(r) << "\n";
      }
      break;
    }
  }
  char timing[96];
  std::snprintf(timing, sizeof timing, "%d protocol calls, %ld samples, %.2f s", run.calls,
                run.samples_sent, run.seconds);
  out << "result: " << (run.exit_status == 0 ? "CORRECT" : "WRONG") << " (" << timing << ")\n";
}

std::string report_json(const Run& run) {
  nlohmann::json checks = nlohmann::json::array();
  for (const CheckResult& r : run.checks) {
    nlohmann::json c = {{"name", r.name},
                        {"function", r.function},
                        {"against", r.against},
                        {"outcome", to_string(r.outcome)},
                        {"samples", r.samples},
                        {"failures", r.failures},
                        {"worst_error", std::isfinite(r.worst_error) ? nlohmann::json(r.worst_error)
                                                                     : nlohmann::json("nan")},
                        {"worst_allowed", r.worst_allowed},
                        {"message", r.message}};
    c["worst_ratio"] = std::isfinite(r.worst_ratio) ? nlohmann::json(r.worst_ratio) : nlohmann::json("inf");
    c["worst_ratio_in_float_range"] = std::isfinite(r.worst_ratio_in_float_range) ? nlohmann::json(r.worst_ratio_in_float_range) : nlohmann::json("inf");
    if (r.worst) c["worst"] = counterexample_json(*r.worst);
    if (r.closest) c["closest"] = counterexample_json(*r.closest);
    if (r.first) c["first_failure"] = counterexample_json(*r.first);
    checks.push_back(c);
  }
  const char* kinds[] = {"correct", "conventions", "known", "ambiguous", "unknown"};
  nlohmann::json findings = nlohmann::json::array();
  for (const Finding& f : run.conventions.findings) {
    findings.push_back({{"axis", f.axis},
                        {"value", f.value},
                        {"functions", f.functions},
                        {"text", f.text},
                        {"informational", f.informational}});
  }
  const nlohmann::json conventions = {{"findings", findings},
                                      {"tokens", run.conventions.tokens()},
                                      {"line", run.conventions.line()},
                                      {"precision", run.conventions.precision},
                                      {"agreement", run.conventions.agreement},
                                      {"explained", run.conventions.explained},
                                      {"imprecise", run.conventions.imprecise},
                                      {"unexplained", run.conventions.unexplained},
                                      {"fitted", run.conventions.fitted}};
  nlohmann::json accuracy = nlohmann::json::array();
  for (const AccuracyResult& a : run.accuracy) {
    nlohmann::json j = {{"function", a.function},   {"op", a.op},
                        {"evaluations", a.evaluations}, {"measured", a.measured},
                        {"ours_bound_eps", a.ours_bound}, {"note", a.note}};
    if (a.measured) {
      j["worst_rel_eps"] = std::isfinite(a.rel_eps) ? nlohmann::json(a.rel_eps) : nlohmann::json("inf");
      j["ulps"] = std::isfinite(a.ulps) ? nlohmann::json(a.ulps) : nlohmann::json("inf");
      j["witness"] = a.witness;
    }
    accuracy.push_back(j);
  }
  nlohmann::json report = {
      {"schema", "transforms.check/2"},
      {"implementation", run.implementation},
      {"via", run.via},
      {"seed", run.options.seed},
      {"samples", run.options.samples},
      {"replay", run.replay},
      {"provided", run.provided},
      {"not_provided", run.not_provided},
      {"checks", checks},
      {"scene", run.scene},
      {"accuracy", accuracy},
      {"component_order", run.probe},
      {"conventions", conventions},
      {"diagnosis",
       {{"kind", kinds[static_cast<int>(run.diagnosis.kind)]},
        {"ids", run.diagnosis.ids},
        {"named", run.diagnosis.named},
        {"aliases", run.diagnosis.aliases},
        {"scoped", run.diagnosis.scoped},
        {"line", run.diagnosis.line},
        {"bug", run.diagnosis.bug},
        {"measurement", run.diagnosis.measurement},
        {"magnitude", run.diagnosis.magnitude}}},
      {"passed", run.exit_status == 0},
      {"exit_status", run.exit_status},
      {"protocol_calls", run.calls},
      {"seconds", run.seconds},
  };
  return report.dump(2) + "\n";
}

}  // namespace transforms::check
