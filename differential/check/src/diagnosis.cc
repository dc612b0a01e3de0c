#include "diagnosis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace transforms::check {

bool glob_match(std::string_view pattern, std::string_view text) {
  if (pattern.empty()) return text.empty();
  if (pattern[0] == '*') {
    for (std::size_t i = 0; i <= text.size(); ++i) {
      if (glob_match(pattern.substr(1), text.substr(i))) return true;
    }
    return false;
  }
  if (text.empty()) return false;
  if (pattern[0] != '?' && pattern[0] != text[0]) return false;
  return glob_match(pattern.substr(1), text.substr(1));
}

namespace {

std::vector<std::string> strings(const nlohmann::json& j, const char* key) {
  std::vector<std::string> out;
  if (j.contains(key)) {
    for (const auto& s : j.at(key)) out.push_back(s.get<std::string>());
  }
  return out;
}

CatalogEntry::Alternative alternative(const nlohmann::json& j,
                                      const std::vector<std::string>& names,
                                      const std::string& where) {
  CatalogEntry::Alternative a;
  a.must_fail = strings(j, "must_fail");
  a.may_fail = strings(j, "may_fail");
  for (const auto* list : {&a.must_fail, &a.may_fail}) {
    for (const std::string& pattern : *list) {
      const bool any = std::any_of(names.begin(), names.end(),
                                   [&](const std::string& n) { return glob_match(pattern, n); });
      if (!any)
        throw std::runtime_error(where + ": pattern \"" + pattern +
                                 "\" matches no transforms_check check");
    }
  }
  if (j.contains("scene")) {
    a.measurement = j.at("scene").at("measurement").get<std::string>();
    a.value = j.at("scene").at("value").get<double>();
    a.tolerance = j.at("scene").at("tolerance").get<double>();
  }
  if (j.contains("probe")) a.probe = j.at("probe").get<std::string>();
  if (!a.probe.empty() && a.probe != "component_order") {
    throw std::runtime_error(where + ": unknown probe \"" + a.probe + "\"");
  }
  return a;
}

bool matches_any(const std::vector<std::string>& patterns, const std::string& name) {
  return std::any_of(patterns.begin(), patterns.end(),
                     [&](const std::string& p) { return glob_match(p, name); });
}

// Whether the results show this alternative's pattern: every must_fail
// pattern matches a provided check and every provided check it matches
// failed; every failure is in must_fail or may_fail.
// A rotation answered up to sign (frames, axis_angle_to_quat, ...): which of
// its parts, w or xyz, a wrong answer fails rests on the sign the comparison
// chose for it; a failed part is allowed where its sibling is.
bool either_sign(const CheckResult& r) {
  return r.function == "frame_compose" || r.function == "frame_inverse" ||
         r.function == "axis_angle_to_quat" || r.function == "matrix_to_quat" ||
         r.function == "quat_z_to_vec";
}
bool sibling_allowed(const CheckResult& r, const CatalogEntry::Alternative& a) {
  const std::string_view name = r.name;
  std::string sibling;
  if (name.ends_with(".w")) sibling = std::string(name.substr(0, name.size() - 1)) + "xyz";
  if (name.ends_with(".xyz")) sibling = std::string(name.substr(0, name.size() - 3)) + "w";
  if (!either_sign(r) || sibling.empty()) return false;
  return std::any_of(a.must_fail.begin(), a.must_fail.end(),
                     [&](const std::string& p) { return glob_match(p, sibling); }) ||
         std::any_of(a.may_fail.begin(), a.may_fail.end(),
                     [&](const std::string& p) { return glob_match(p, sibling); });
}

// Whether the results show this alternative's pattern: every must_fail
// pattern matches a provided check and every provided check it matches
// failed; every failure is in must_fail or may_fail. Lenient: a rotation
// part's failure may stand for its sibling's (sibling_allowed), both ways.
bool checks_match(const CatalogEntry::Alternative& a, const std::vector<CheckResult>& results,
                  bool lenient) {
  const auto sibling_failed = [&](const CheckResult& r) {
    const std::string_view name = r.name;
    std::string sibling;
    if (name.ends_with(".w")) sibling = std::string(name.substr(0, name.size() - 1)) + "xyz";
    if (name.ends_with(".xyz")) sibling = std::string(name.substr(0, name.size() - 3)) + "w";
    return !sibling.empty() && std::any_of(results.begin(), results.end(), [&](const CheckResult& x) {
      return x.name == sibling && failed(x.outcome);
    });
  };
  for (const std::string& pattern : a.must_fail) {
    bool seen = false;
    for (const CheckResult& r : results) {
      if (!glob_match(pattern, r.name) || r.outcome == Outcome::kNotProvided) continue;
      if (!failed(r.outcome) && !(lenient && either_sign(r) && sibling_failed(r))) return false;
      seen = true;
    }
    if (!seen) return false;
  }
  for (const CheckResult& r : results) {
    if (failed(r.outcome) && !matches_any(a.must_fail, r.name) &&
        !matches_any(a.may_fail, r.name) && !(lenient && sibling_allowed(r, a)))
      return false;
  }
  return true;
}

std::string fixed4(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4f", x);
  return buffer;
}

}  // namespace

std::vector<CatalogEntry> load_catalog(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read the mutant catalog " + path);
  nlohmann::json catalog;
  try {
    catalog = nlohmann::json::parse(in);
  } catch (const std::exception& e) { throw std::runtime_error(path + ": " + e.what()); }
  const std::vector<std::string> names = all_check_names();
  std::vector<CatalogEntry> entries;
  for (const auto& m : catalog.at("mutants")) {
    if (!m.contains("check_signature")) continue;
    CatalogEntry entry;
    entry.id = m.at("id").get<std::string>();
    // A chapter entry's words for the bug (chapter_bug) fit any implementation;
    // its `bug` describes where the mutant put it in our toolkit.
    if (m.contains("chapter_bug")) {
      entry.bug = m.at("chapter_bug").get<std::string>();
    } else if (m.contains("bug")) {
      entry.bug = m.at("bug").get<std::string>();
    }
    const std::string where = path + ": entry " + entry.id + ", check_signature";
    const auto& signature = m.at("check_signature");
    if (signature.is_array()) {
      for (const auto& alt : signature)
        entry.alternatives.push_back(alternative(alt, names, where));
    } else {
      entry.alternatives.push_back(alternative(signature, names, where));
    }
    entries.push_back(std::move(entry));
  }
  return entries;
}

namespace {

struct Candidate {
  const CatalogEntry* entry;
  bool specific;  ///< its scene figure matched, or its probe held
  std::string measurement;
};

// The catalog entries whose signature the results show; a specific one (a
// matching scene figure, or the probe) beats those that state neither.
std::vector<Candidate> candidates_for(const std::vector<CatalogEntry>& catalog,
                                      const std::vector<CheckResult>& results,
                                      const std::map<std::string, double>& scene,
                                      const std::map<std::string, std::string>& probe,
                                      bool lenient);

// Strict first: the entries whose signatures the failures show as they
// are; only if none, the lenient reading of the rotations' parts.
std::vector<Candidate> candidates_for(const std::vector<CatalogEntry>& catalog,
                                      const std::vector<CheckResult>& results,
                                      const std::map<std::string, double>& scene,
                                      const std::map<std::string, std::string>& probe) {
  std::vector<Candidate> strict = candidates_for(catalog, results, scene, probe, false);
  return strict.empty() ? candidates_for(catalog, results, scene, probe, true) : strict;
}

std::vector<Candidate> candidates_for(const std::vector<CatalogEntry>& catalog,
                                      const std::vector<CheckResult>& results,
                                      const std::map<std::string, double>& scene,
                                      const std::map<std::string, std::string>& probe,
                                      bool lenient) {
  std::vector<Candidate> candidates;
  for (const CatalogEntry& entry : catalog) {
    for (const auto& a : entry.alternatives) {
      if (!checks_match(a, results, lenient)) continue;
      if (!a.probe.empty() && probe.empty()) continue;
      bool specific = !a.probe.empty();
      if (!a.measurement.empty()) {
        const auto it = scene.find(a.measurement);
        if (it == scene.end() || !(std::fabs(it->second - a.value) <= a.tolerance)) continue;
        specific = true;
      }
      candidates.push_back({&entry, specific, a.measurement});
      break;
    }
  }
  if (std::any_of(candidates.begin(), candidates.end(),
                  [](const Candidate& c) { return c.specific; })) {
    std::erase_if(candidates, [](const Candidate& c) { return !c.specific; });
  }
  return candidates;
}

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : ", ") + w;
  return text;
}

// " (0.0912 m on the chapter's scene)" or the probe's words, for entry c.
std::string figure_words(const Candidate& c, const std::map<std::string, double>& scene,
                         const std::map<std::string, std::string>& probe, Diagnosis& d) {
  if (!c.measurement.empty()) {
    d.magnitude = scene.at(c.measurement);
    return fixed4(d.magnitude) + " m on the chapter's scene";
  }
  if (probe.empty()) return "";
  std::string names;
  for (const auto& [function, order] : probe) names += (names.empty() ? "" : ", ") + function;
  std::string words = names + (probe.size() == 1 ? " agrees" : " agree") +
                      " with MuJoCo once fed its quaternions as " + probe.begin()->second;
  const auto figure = scene.find("quat_convention");
  if (figure != scene.end()) words += "; " + fixed4(figure->second) + " m on the chapter's scene";
  return words;
}

}  // namespace

Diagnosis diagnose(const std::vector<CatalogEntry>& catalog,
                   const std::vector<CheckResult>& results,
                   const std::map<std::string, double>& scene,
                   const std::map<std::string, std::string>& probe,
                   const Conventions& conventions) {
  Diagnosis d;
  if (std::none_of(results.begin(), results.end(),
                   [](const CheckResult& r) { return failed(r.outcome); })) {
    d.line = "diagnosis: correct (every check passed)";
    return d;
  }
  const std::string found = conventions.line();
  for (const Finding& f : conventions.findings)
    if (!f.informational && !f.abi_value && !f.functions.empty()) d.scoped.push_back(f.token());
  // The failures the conventions leave: of functions no fitted hypothesis
  // explains. The explained ones are set aside (not provided, for the catalog).
  const auto in = [](const std::vector<std::string>& list, const std::string& name) {
    return std::find(list.begin(), list.end(), name) != list.end();
  };
  const double precision_level = conventions.precision == "single" ? kPrecisionExplainsSingle
                                                                   : kPrecisionExplainsWorse;
  const auto explained = [&](const CheckResult& r) {
    if (in(conventions.explained, r.function)) return true;
    return in(conventions.imprecise, r.function) && r.outcome == Outcome::kFail &&
           r.worst_ratio_in_float_range <= precision_level;
  };
  std::vector<CheckResult> left = results;
  bool any_left = false;
  for (CheckResult& r : left) {
    if (!failed(r.outcome)) continue;
    if (explained(r)) {
      r.outcome = Outcome::kNotProvided;
    } else {
      any_left = true;
    }
  }
  if (!any_left && !found.empty()) {
    d.kind = Diagnosis::Kind::kConventions;
    d.named = conventions.tokens();
    // The classic name of what was found: the one catalog entry (the most
  // specific, as below) whose signature the failures show.
    const std::vector<Candidate> aliases = candidates_for(catalog, results, scene, probe);
    if (aliases.size() == 1) {
      d.named.push_back("catalog:" + aliases[0].entry->id);
      d.aliases = {aliases[0].entry->id};
      d.ids = d.aliases;
      d.bug = aliases[0].entry->bug;
      d.measurement = aliases[0].measurement;
      const std::string figure = figure_words(aliases[0], scene, probe, d);
      d.line = "diagnosis: " + aliases[0].entry->id + " (conventions: " + found +
               (figure.empty() ? "" : "; " + figure) + ")";
    } else if (conventions.tokens().size() == 1 && conventions.precision != "double") {
      d.line = "diagnosis: " + found;  // the precision alone
    } else {
      d.line = "diagnosis: conventions differ from the ABI: " + found;
    }
    return d;
  }
  std::vector<Candidate> candidates = candidates_for(catalog, left, scene, probe);
  if (candidates.empty()) candidates = candidates_for(catalog, results, scene, probe);
  for (const Candidate& c : candidates) d.ids.push_back(c.entry->id);
  d.named = conventions.tokens();
  for (const std::string& id : d.ids) d.named.push_back("catalog:" + id);
  const std::string also = found.empty() ? "" : "; conventions: " + found;
  if (candidates.empty()) {
    d.kind = Diagnosis::Kind::kUnknown;
    d.line = found.empty()
                 ? "diagnosis: unknown (no catalog entry has this pattern of failures)"
                 : "diagnosis: unknown beyond the conventions (" + found +
                       "); no catalog entry has the pattern of the failures they leave";
  } else if (candidates.size() > 1) {
    d.kind = Diagnosis::Kind::kAmbiguous;
    d.line = "diagnosis: one of " + joined(d.ids) +
             " (their signatures cannot be told apart on these checks" + also + ")";
  } else {
    d.kind = Diagnosis::Kind::kKnown;
    d.bug = candidates[0].entry->bug;
    d.measurement = candidates[0].measurement;
    const std::string figure = figure_words(candidates[0], scene, probe, d);
    d.line = "diagnosis: " + candidates[0].entry->id;
    if (!figure.empty() || !also.empty()) d.line += " (" + figure + (figure.empty() ? also.substr(2) : also) + ")";
  }
  return d;
}

}  // namespace transforms::check
