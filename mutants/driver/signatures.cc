#include "signatures.h"

#include <fnmatch.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mutation {

bool matches(const std::string& pattern, const std::string& name) {
  return fnmatch(pattern.c_str(), name.c_str(), 0) == 0;
}

namespace {

std::vector<std::string> string_list(const nlohmann::json& object, const char* key,
                                     const std::string& where) {
  std::vector<std::string> result;
  if (!object.contains(key)) return result;
  if (!object.at(key).is_array())
    throw std::runtime_error(where + ": \"" + key + "\" must be an array of strings");
  for (const auto& item : object.at(key)) {
    if (!item.is_string())
      throw std::runtime_error(where + ": \"" + key + "\" must be an array of strings");
    result.push_back(item.get<std::string>());
  }
  return result;
}

std::string required_string(const nlohmann::json& object, const char* key,
                            const std::string& where) {
  if (!object.contains(key) || !object.at(key).is_string() ||
      object.at(key).get<std::string>().empty()) {
    throw std::runtime_error(where + ": \"" + key + "\" (a non-empty string) is required");
  }
  return object.at(key).get<std::string>();
}

std::string join(const std::vector<std::string>& items, std::size_t limit = 6) {
  std::ostringstream out;
  for (std::size_t i = 0; i < items.size() && i < limit; ++i) out << (i ? ", " : "") << items[i];
  if (items.size() > limit) out << ", ... (" << items.size() << " in all)";
  return out.str();
}

}  // namespace

SignatureFile load_signatures(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  const nlohmann::json file = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (file.is_discarded()) throw std::runtime_error(path.string() + " is not valid JSON");
  if (file.value("schema", "") != "transforms.mutant_catalog/1") {
    throw std::runtime_error(path.string() +
                             ": \"schema\" must be \"transforms.mutant_catalog/1\"");
  }
  SignatureFile result;
  result.set = file.value("set", "");
  const bool generated = result.set == "generated";
  if (!generated)
    result.scene_baseline_tolerance = file.at("scene").at("baseline_tolerance").get<double>();
  std::set<std::string> ids;
  for (const auto& entry : file.at("mutants")) {
    Signature s;
    s.id = required_string(entry, "id", "a mutant");
    const std::string where = "mutant " + s.id;
    if (!ids.insert(s.id).second) throw std::runtime_error(where + " is listed twice");
    if (generated) {
      s.generated = true;
      s.allow_crash = true;
      s.file = required_string(entry, "file", where);
      required_string(entry, "find", where);
      s.bug = required_string(entry, "bug", where);
      s.kind = entry.value("operator", "generated");
      s.debug_only = entry.value("debug_only", false);
      s.needs_sanitizer = entry.value("needs_sanitizer", false);
      s.reason = entry.value("reason", "");
      if (s.needs_sanitizer)
        s.reason = required_string(entry, "reason", where + " (needs_sanitizer)");
      s.must_fail = string_list(entry, "must_fail", where);
      s.expect = entry.value("expect", "killed");
      if (s.expect != "killed" && s.expect != "equivalent" && s.expect != "survives")
        throw std::runtime_error(where + ": expect is killed, equivalent or survives");
      if (s.expect != "killed")
        s.reason = required_string(entry, "reason", where + " (expect " + s.expect + ")");
      result.mutants.push_back(std::move(s));
      continue;
    }
    s.file = required_string(entry, "file", where);
    required_string(entry, "find", where);  // applied by mutants/catalog.cmake
    if (!entry.contains("replace") || !entry.at("replace").is_string())
      throw std::runtime_error(where + ": \"replace\" (a string) is required");
    s.why = required_string(entry, "why", where);
    s.kind = required_string(entry, "kind", where);
    s.bug = required_string(entry, "bug", where);
    s.expect = required_string(entry, "expect", where);
    if (s.kind != "chapter" && s.kind != "extra")
      throw std::runtime_error(where + ": kind is chapter or extra");
    if (s.expect != "killed" && s.expect != "equivalent" && s.expect != "survives") {
      throw std::runtime_error(where + ": expect is killed, equivalent or survives");
    }
    if (s.expect != "killed") {
      s.reason = required_string(entry, "reason", where + " (expect " + s.expect + ")");
    } else {
      s.reason = entry.value("reason", "");
    }
    s.must_fail = string_list(entry, "must_fail", where);
    s.must_pass = string_list(entry, "must_pass", where);
    s.may_fail = string_list(entry, "may_fail", where);
    if (s.expect == "killed" && s.must_fail.empty()) {
      throw std::runtime_error(where +
                               ": a killed mutant's signature names at least one must_fail check");
    }
    if (entry.contains("magnitude")) {
      const auto& m = entry.at("magnitude");
      Magnitude magnitude;
      magnitude.measurement = required_string(m, "measurement", where + " magnitude");
      magnitude.value = m.at("value").get<double>();
      magnitude.tolerance = m.at("tolerance").get<double>();
      if (m.contains("chapter")) {
        magnitude.chapter = m.at("chapter").get<double>();
        magnitude.chapter_tolerance = m.at("chapter_tolerance").get<double>();
      }
      if (!(magnitude.tolerance > 0.0))
        throw std::runtime_error(where + ": magnitude tolerance must be > 0");
      s.magnitude = magnitude;
    }
    if (entry.contains("scene")) s.scene = entry.at("scene");
    s.allow_crash = entry.contains("allow_crash") && entry.at("allow_crash").get<bool>();
    result.mutants.push_back(std::move(s));
  }
  return result;
}

Evaluation evaluate(const Signature& signature, const CheckStates& states,
                    const std::vector<std::string>& universe, const nlohmann::json& scene,
                    const std::vector<std::string>& suite_errors,
                    const std::vector<std::string>& unexplained_crashes,
                    const std::set<std::string>& sanitizer_reports) {
  Evaluation e;
  for (const auto& [name, state] : states) {
    if (state == TestState::kFailed) e.failed.push_back(name);
    if (state == TestState::kCrashed) e.crashed.push_back(name);
    if (state == TestState::kHung) e.hung.push_back(name);
  }
  e.detected = !e.failed.empty() || !e.crashed.empty() || !e.hung.empty();
  for (const std::string& suite : suite_errors)
    e.problems.push_back("suite " + suite + " could not be run or read");
  for (const std::string& suite : unexplained_crashes) {
    e.problems.push_back("suite " + suite + " crashed, but no test crashes alone");
  }
  if (!e.crashed.empty() || !unexplained_crashes.empty()) {
    e.outcome = "crashed";
    e.detected = true;
    if (!signature.allow_crash && !e.crashed.empty())
      e.problems.push_back("crashed: " + join(e.crashed));
  } else if (!e.hung.empty()) {
    e.outcome = "hung";
    if (!signature.allow_crash) e.problems.push_back("hung: " + join(e.hung));
  } else if (e.detected) {
    e.outcome = "killed";
  } else {
    e.outcome = signature.expect == "equivalent" ? "equivalent" : "survived";
  }

  if (signature.generated) {
    // A crash or a hang is a kill here (a memory-safety mutant under ASan);
    // only a suite that could not be run at all stays a problem.
    e.problems.clear();
    for (const std::string& suite : suite_errors)
      e.problems.push_back("suite " + suite + " could not be run or read");
    if (signature.expect == "killed" && !e.detected) {
      e.problems.push_back(
          "survived: every check passed (kill it with a new check, or mark it "
          "\"equivalent\" in the catalog with its reason)");
    } else if (signature.expect != "killed" && e.detected) {
      e.problems.push_back("documented as " + signature.expect + " (" + signature.reason +
                           "), but detected -- update the catalog");
    }
    if (signature.expect != "killed" || !e.detected) return e;
    // Killed, but for the reason its entry documents? (A Debug-only mutant by
    // the death test that expects its abort; an out-of-bounds one by ASan.)
    for (const std::string& pattern : signature.must_fail) {
      bool in_universe = false, died = false;
      for (const std::string& name : universe) in_universe = in_universe || matches(pattern, name);
      for (const auto* list : {&e.failed, &e.crashed, &e.hung})
        for (const std::string& name : *list) died = died || matches(pattern, name);
      if (!in_universe)
        e.problems.push_back("must_fail pattern '" + pattern + "' matches no check");
      else if (!died)
        e.problems.push_back("killed, but no check matching its must_fail '" + pattern +
                             "' failed (" + signature.reason + ")");
    }
    if (signature.needs_sanitizer && sanitizer_reports.empty())
      e.problems.push_back("killed, but by no sanitizer report (" + signature.reason + ")");
    return e;
  }
  const auto state_of = [&states](const std::string& name) {
    const auto found = states.find(name);
    return found == states.end() ? std::optional<TestState>()
                                 : std::optional<TestState>(found->second);
  };
  const auto expand = [&](const std::string& pattern, const char* list) {
    std::vector<std::string> hits;
    for (const std::string& name : universe) {
      if (matches(pattern, name)) hits.push_back(name);
    }
    if (hits.empty())
      e.problems.push_back(std::string(list) + " pattern '" + pattern + "' matches no check");
    return hits;
  };

  if (signature.expect == "killed") {
    if (!e.detected) e.problems.push_back("not detected: every check passed");
    for (const std::string& pattern : signature.must_fail) {
      std::vector<std::string> passed;
      for (const std::string& name : expand(pattern, "must_fail")) {
        const auto state = state_of(name);
        const bool failed =
            state == TestState::kFailed ||
            (signature.allow_crash && (state == TestState::kCrashed || state == TestState::kHung));
        if (!failed) passed.push_back(name + (state ? "" : " (no result)"));
      }
      if (!passed.empty()) e.problems.push_back("must fail but did not: " + join(passed));
    }
  } else if (e.detected) {
    std::vector<std::string> seen = e.failed;
    seen.insert(seen.end(), e.crashed.begin(), e.crashed.end());
    seen.insert(seen.end(), e.hung.begin(), e.hung.end());
    if (signature.expect == "equivalent") {
      e.problems.push_back("documented as equivalent, but detected by: " + join(seen));
    } else {
      e.problems.push_back("documented as surviving (" + signature.reason +
                           "), but now killed by: " + join(seen) + " -- update its signature");
    }
  }
  for (const std::string& pattern : signature.must_pass) {
    std::vector<std::string> failed;
    for (const std::string& name : expand(pattern, "must_pass")) {
      const auto state = state_of(name);
      if (state != TestState::kPassed && state != TestState::kSkipped) failed.push_back(name);
    }
    if (!failed.empty()) e.problems.push_back("must pass but did not: " + join(failed));
  }
  if (signature.expect == "killed") {
    std::vector<std::string> unexpected;
    for (const std::string& name : e.failed) {
      bool allowed = false;
      for (const std::string& p : signature.must_fail) allowed = allowed || matches(p, name);
      for (const std::string& p : signature.may_fail) allowed = allowed || matches(p, name);
      if (!allowed) unexpected.push_back(name);
    }
    if (!unexpected.empty())
      e.problems.push_back("failed outside its signature: " + join(unexpected));
  }

  if (signature.magnitude || !signature.scene.empty()) {
    if (!scene.is_object()) {
      e.problems.push_back("the scene program did not run for this mutant");
      return e;
    }
  }
  if (signature.magnitude) {
    const Magnitude& m = *signature.magnitude;
    if (!scene.contains(m.measurement) || !scene.at(m.measurement).is_number()) {
      e.problems.push_back("the scene reports no '" + m.measurement + "'");
    } else {
      const double measured = scene.at(m.measurement).get<double>();
      e.measured = measured;
      std::ostringstream text;
      text.precision(6);
      if (!(std::fabs(measured - m.value) <= m.tolerance)) {
        text << "magnitude " << m.measurement << " = " << std::fixed << measured
             << ", signature says " << m.value << " +- " << std::scientific << m.tolerance;
        e.problems.push_back(text.str());
      } else if (m.chapter && !(std::fabs(measured - *m.chapter) <= m.chapter_tolerance)) {
        text << "magnitude " << m.measurement << " = " << std::fixed << measured
             << ", the chapter says ~" << *m.chapter;
        e.problems.push_back(text.str());
      }
    }
  }
  for (const auto& [key, expected] : signature.scene.items()) {
    if (!scene.contains(key) || scene.at(key) != expected) {
      e.problems.push_back("scene fact '" + key + "' should be " + expected.dump() + ", is " +
                           (scene.contains(key) ? scene.at(key).dump() : std::string("missing")));
    }
  }
  return e;
}

}  // namespace mutation
