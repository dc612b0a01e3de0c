#include "report.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace mutation {

namespace {

const std::vector<std::string>& label_order() {
  static const std::vector<std::string> order = {"unit", "property", "differential", "mutation"};
  return order;
}

std::vector<std::string> labels_of(const RunReport& report) {
  std::vector<std::string> labels;
  for (const std::string& label : label_order()) {
    for (const SuiteInfo& suite : report.suites) {
      if (suite.label == label) {
        labels.push_back(label);
        break;
      }
    }
  }
  for (const SuiteInfo& suite : report.suites) {
    bool known = false;
    for (const std::string& label : labels) known = known || label == suite.label;
    if (!known) labels.push_back(suite.label);
  }
  return labels;
}

int failing_checks(const SuiteRun& run) {
  int count = 0;
  for (const TestResult& test : run.tests) {
    count += test.state == TestState::kFailed || test.state == TestState::kCrashed ||
             test.state == TestState::kHung;
  }
  return count;
}

// One cell of the per-suite matrix.
const char* cell(const SuiteRun& run) {
  switch (run.status) {
    case SuiteStatus::kPassed: return "survived";
    case SuiteStatus::kFailed: return "killed";
    case SuiteStatus::kCrashed: return "crashed";
    case SuiteStatus::kHung: return "hung";
    case SuiteStatus::kError: return "error";
  }
  return "?";
}

const char* short_cell(const SuiteRun& run) {
  switch (run.status) {
    case SuiteStatus::kPassed: return ".";
    case SuiteStatus::kFailed: return "K";
    case SuiteStatus::kCrashed: return "C";
    case SuiteStatus::kHung: return "H";
    case SuiteStatus::kError: return "E";
  }
  return "?";
}

std::string fixed(double value, int digits) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(digits) << value;
  return out.str();
}

nlohmann::ordered_json suite_json(const SuiteRun& run) {
  nlohmann::ordered_json out;
  out["status"] = to_string(run.status);
  out["detail"] = run.detail;
  out["seconds"] = run.seconds;
  out["time_limit"] = run.time_limit;
  out["tests"] = run.tests.size();
  nlohmann::ordered_json failing = nlohmann::ordered_json::array();
  for (const TestResult& test : run.tests) {
    if (test.state == TestState::kFailed || test.state == TestState::kCrashed ||
        test.state == TestState::kHung) {
      failing.push_back(
          {{"test", test.name}, {"state", to_string(test.state)}, {"message", test.message}});
    }
  }
  out["failing"] = failing;
  return out;
}

bool kills(const SuiteRun& run) {
  return run.status == SuiteStatus::kFailed || run.status == SuiteStatus::kCrashed ||
         run.status == SuiteStatus::kHung;
}

// label -> how many mutants it kills, and how many only it kills.
struct LabelKills {
  std::map<std::string, int> any, alone;
};

LabelKills label_kills(const RunReport& report) {
  LabelKills k;
  for (const MutantReport& m : report.mutants) {
    const std::vector<std::string> labels = killing_labels(report, m);
    for (const std::string& label : labels) ++k.any[label];
    if (labels.size() == 1) ++k.alone[labels.front()];
  }
  return k;
}

// "a, b, c".
std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) text += (i ? ", " : "") + items[i];
  return text;
}

// "\n<n> <what>: a, b, c.\n", nothing for an empty list.
void write_list(std::ostream& md, const std::vector<std::string>& ids, const std::string& what) {
  if (ids.empty()) return;
  md << "\n" << ids.size() << " " << what << ": " << joined(ids) << ".\n";
}

}  // namespace

std::vector<std::string> killing_labels(const RunReport& report, const MutantReport& m) {
  std::vector<std::string> result;
  for (const std::string& label : labels_of(report)) {
    for (const SuiteInfo& suite : report.suites) {
      const auto found = m.suites.find(suite.name);
      if (suite.label == label && found != m.suites.end() && kills(found->second)) {
        result.push_back(label);
        break;
      }
    }
  }
  return result;
}

Score score_of(const RunReport& report) {
  Score s;
  for (const MutantReport& m : report.mutants) {
    ++s.total;
    const std::string& outcome = m.evaluation.outcome;
    if (outcome == "killed") ++s.killed;
    if (outcome == "crashed") ++s.crashed;
    if (outcome == "hung") ++s.hung;
    if (outcome == "survived") ++s.survived;
    if (outcome == "equivalent") ++s.equivalent;
  }
  const int countable = s.total - s.equivalent;
  s.score = countable > 0 ? static_cast<double>(s.killed + s.crashed + s.hung) / countable : 0.0;
  return s;
}

bool passed(const RunReport& report) {
  if (!report.baseline_passed) return false;
  for (const MutantReport& m : report.mutants) {
    if (!m.evaluation.problems.empty()) return false;
  }
  return true;
}

nlohmann::ordered_json to_json(const RunReport& report) {
  nlohmann::ordered_json out;
  out["schema"] = "transforms.kill_matrix/1";
  out["set"] = report.set;
  out["passed"] = passed(report);
  out["command"] = report.command;
  out["rc_params"] = report.rc_params;
  out["jobs"] = report.jobs;
  out["time_limit_rule"] = {{"factor", report.time_factor},
                            {"minimum_seconds", report.min_time_limit}};
  out["seconds"] = report.seconds;

  nlohmann::ordered_json suites = nlohmann::ordered_json::array();
  for (const SuiteInfo& suite : report.suites) {
    nlohmann::ordered_json entry = {{"name", suite.name}, {"label", suite.label}};
    const auto found = report.baseline.find(suite.name);
    if (found != report.baseline.end()) {
      entry["tests"] = found->second.tests.size();
      entry["baseline_seconds"] = found->second.seconds;
      entry["baseline_status"] = to_string(found->second.status);
    }
    suites.push_back(entry);
  }
  out["suites"] = suites;
  out["baseline"] = {{"passed", report.baseline_passed},
                     {"problems", report.baseline_problems},
                     {"scene", report.baseline_scene}};

  const Score s = score_of(report);
  out["score"] = {{"mutants", s.total}, {"killed", s.killed},     {"crashed", s.crashed},
                  {"hung", s.hung},     {"survived", s.survived}, {"equivalent", s.equivalent},
                  {"score", s.score}};
  const LabelKills by_label = label_kills(report);
  nlohmann::ordered_json labels = nlohmann::ordered_json::object();
  for (const std::string& label : labels_of(report)) {
    labels[label] = {{"kills", by_label.any.count(label) ? by_label.any.at(label) : 0},
                     {"kills_alone", by_label.alone.count(label) ? by_label.alone.at(label) : 0}};
  }
  out["labels"] = labels;
  nlohmann::ordered_json stale = nlohmann::ordered_json::array();
  for (const StaleEntry& entry : report.stale)
    stale.push_back({{"id", entry.id}, {"problem", entry.problem}});
  out["stale"] = stale;
  out["debug_only_skipped"] = report.debug_only_skipped;

  nlohmann::ordered_json mutants = nlohmann::ordered_json::array();
  nlohmann::ordered_json matrix = nlohmann::ordered_json::object();
  for (const MutantReport& m : report.mutants) {
    nlohmann::ordered_json entry;
    entry["id"] = m.signature.id;
    entry["file"] = m.signature.file;
    entry["kind"] = m.signature.kind;
    entry["bug"] = m.signature.bug;
    entry["sources"] = m.sources;
    if (!m.recompiled.empty()) entry["recompiled"] = m.recompiled;
    entry["expect"] = m.signature.expect;
    entry["outcome"] = m.evaluation.outcome;
    entry["signature_ok"] = m.evaluation.problems.empty();
    entry["problems"] = m.evaluation.problems;
    if (!m.signature.reason.empty()) entry["reason"] = m.signature.reason;
    entry["failed_checks"] = m.evaluation.failed;
    entry["crashed_checks"] = m.evaluation.crashed;
    entry["hung_checks"] = m.evaluation.hung;
    if (m.signature.magnitude) {
      const Magnitude& g = *m.signature.magnitude;
      nlohmann::ordered_json magnitude = {
          {"measurement", g.measurement}, {"expected", g.value}, {"tolerance", g.tolerance}};
      magnitude["measured"] =
          m.evaluation.measured ? nlohmann::ordered_json(*m.evaluation.measured) : nullptr;
      if (g.chapter) magnitude["chapter"] = *g.chapter;
      entry["magnitude"] = magnitude;
    }
    entry["scene"] = m.scene;
    entry["killed_by_labels"] = killing_labels(report, m);
    nlohmann::ordered_json killed_by_suites = nlohmann::ordered_json::array();
    for (const SuiteInfo& suite : report.suites) {
      const auto found = m.suites.find(suite.name);
      if (found != m.suites.end() && kills(found->second)) killed_by_suites.push_back(suite.name);
    }
    entry["killed_by_suites"] = killed_by_suites;
    nlohmann::ordered_json per_suite = nlohmann::ordered_json::object();
    nlohmann::ordered_json row = nlohmann::ordered_json::object();
    for (const SuiteInfo& suite : report.suites) {
      const auto found = m.suites.find(suite.name);
      if (found == m.suites.end()) continue;
      per_suite[suite.name] = suite_json(found->second);
      row[suite.name] = cell(found->second);
    }
    entry["suites"] = per_suite;
    matrix[m.signature.id] = row;
    mutants.push_back(entry);
  }
  out["mutants"] = mutants;
  out["matrix"] = matrix;
  return out;
}

std::string to_markdown(const RunReport& report) {
  std::ostringstream md;
  const Score s = score_of(report);
  md << "## Kill matrix\n\n";
  md << "Made by `" << report.command << "`";
  if (!report.rc_params.empty()) {
    md << " with `RC_PARAMS=\"" << report.rc_params << "\"`";
  } else {
    md << " (RC_PARAMS unset: each property suite uses its own fixed seed)";
  }
  md << "; " << fixed(report.seconds, 1) << " s.\n\n";
  if (!report.baseline_passed) {
    md << "**Baseline not green: the mutation suite stopped before any mutant.**\n\n";
    for (const std::string& problem : report.baseline_problems) md << "- " << problem << "\n";
    return md.str();
  }
  md << "**Mutation score: " << (s.killed + s.crashed + s.hung) << " / " << (s.total - s.equivalent)
     << " = " << fixed(100.0 * s.score, 1) << "%** (" << s.total << " mutants: " << s.killed
     << " killed by a failing check, " << s.crashed << " by a crash, " << s.hung << " by a hang; "
     << s.survived << " survived; " << s.equivalent << " equivalent, not counted).\n\n";

  const std::vector<std::string> labels = labels_of(report);
  const LabelKills by_label = label_kills(report);
  md << "Kills per label (a mutant killed by a label's suites; *alone*: by no other label):\n\n"
     << "| label | kills | kills alone |\n|---|---:|---:|\n";
  for (const std::string& label : labels) {
    md << "| " << label << " | " << (by_label.any.count(label) ? by_label.any.at(label) : 0)
       << " | " << (by_label.alone.count(label) ? by_label.alone.at(label) : 0) << " |\n";
  }
  std::vector<std::string> stale;
  for (const StaleEntry& entry : report.stale) stale.push_back(entry.id);
  write_list(md, stale,
             "catalog entries left out, stale (their text is no longer found; regenerate with "
             "`python3 mutants/generate.py`)");
  write_list(md, report.debug_only_skipped,
             "mutants not run: Debug-only or sanitizer-only, and this build has no Debug checks "
             "or no sanitizers (ci/sanitize.sh's Debug + ASan/UBSan pass runs them)");
  md << "\n";
  md << "Cells: number of failing checks per label (`.`: none failed, the mutant survived that "
        "label).\n\n";
  md << "| mutant | kind | file |";
  for (const std::string& label : labels) md << " " << label << " |";
  md << " outcome | signature | magnitude |\n|---|---|---|";
  for (std::size_t i = 0; i < labels.size(); ++i) md << "---:|";
  md << "---|---|---:|\n";
  for (const MutantReport& m : report.mutants) {
    md << "| " << m.signature.id << " | " << m.signature.kind << " | ";
    std::vector<std::string> files;
    for (const std::string& source : m.sources)
      files.push_back(std::filesystem::path(source).filename().string());
    md << joined(files);
    md << " |";
    for (const std::string& label : labels) {
      int failing = 0;
      for (const SuiteInfo& suite : report.suites) {
        if (suite.label != label) continue;
        const auto found = m.suites.find(suite.name);
        if (found != m.suites.end()) failing += failing_checks(found->second);
      }
      md << " " << (failing > 0 ? std::to_string(failing) : std::string(".")) << " |";
    }
    md << " " << m.evaluation.outcome << " | "
       << (m.evaluation.problems.empty() ? "matches" : "**MISMATCH**") << " | ";
    if (m.evaluation.measured) md << fixed(*m.evaluation.measured, 4);
    md << " |\n";
  }

  md << "\nPer suite (`K` killed: a check failed; `.` survived; `C` crashed; `H` hung; `E` could "
        "not run):\n\n";
  md << "| mutant |";
  for (const SuiteInfo& suite : report.suites) md << " " << suite.name << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < report.suites.size(); ++i) md << ":-:|";
  md << "\n";
  for (const MutantReport& m : report.mutants) {
    md << "| " << m.signature.id << " |";
    for (const SuiteInfo& suite : report.suites) {
      const auto found = m.suites.find(suite.name);
      md << " " << (found == m.suites.end() ? "" : short_cell(found->second)) << " |";
    }
    md << "\n";
  }

  bool any_note = false;
  for (const MutantReport& m : report.mutants) {
    if (m.evaluation.outcome == "killed" && m.evaluation.problems.empty()) continue;
    if (!any_note) md << "\nNot killed, or not as documented:\n\n";
    any_note = true;
    md << "- **" << m.signature.id << "** (" << m.evaluation.outcome << ")";
    if (m.signature.generated) md << " " << m.signature.file << ", " << m.signature.bug;
    if (!m.signature.reason.empty()) md << ": " << m.signature.reason;
    md << "\n";
    for (const std::string& problem : m.evaluation.problems)
      md << "  - MISMATCH: " << problem << "\n";
  }
  return md.str();
}

void write_atomically(const std::filesystem::path& path, const std::string& contents) {
  const std::filesystem::path temporary = path.string() + ".tmp." + std::to_string(getpid());
  const int fd = open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0)
    throw std::runtime_error("cannot write " + temporary.string() + ": " + std::strerror(errno));
  std::size_t written = 0;
  while (written < contents.size()) {
    const ssize_t n = write(fd, contents.data() + written, contents.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      close(fd);
      std::filesystem::remove(temporary);
      throw std::runtime_error("cannot write " + temporary.string() + ": " + std::strerror(errno));
    }
    written += static_cast<std::size_t>(n);
  }
  if (fsync(fd) != 0 || close(fd) != 0) {
    std::filesystem::remove(temporary);
    throw std::runtime_error("cannot flush " + temporary.string() + ": " + std::strerror(errno));
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace mutation
