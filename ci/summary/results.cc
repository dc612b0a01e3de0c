#include "results.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <sstream>

#include <CLI/CLI.hpp>

namespace transforms::harness {

namespace fs = std::filesystem;
using nlohmann::json;

void add_result_options(CLI::App& app, ResultFiles& files) {
  app.add_option("--suites", files.suites, "suites.tsv written by ci/main.sh")->required();
  app.add_option("--differential", files.differential, "folder of differential report JSON files");
  app.add_option("--kill-matrix", files.kill_matrix, "the mutation suite's kill_matrix.json");
  app.add_option("--generated-kill-matrix", files.generated_kill_matrix,
                 "the generated mutants' kill_matrix.json (label mutation-generated)");
  app.add_option("--coverage", files.coverage, "gcovr's JSON summary of lib/ (ci/coverage.sh)");
  app.add_option("--demo", files.demo, "the demo's metrics.json (its transforms.svg beside it)");
}

std::optional<json> read_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    std::cerr << "summary: " << path << " is not JSON: " << e.what() << "\n";
    return std::nullopt;
  }
}

std::optional<std::vector<SuiteLine>> read_suites(const fs::path& path) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << "summary: cannot read " << path << "\n";
    return std::nullopt;
  }
  std::vector<SuiteLine> lines;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    SuiteLine s;
    if (!(fields >> s.label >> s.status >> s.passed >> s.total >> s.seconds)) continue;
    lines.push_back(s);
  }
  return lines;
}

double Comparison::error() const {
  return closest_case.is_null() ? worst_absolute : closest_case.value("absolute", 0.0);
}

double Comparison::allowed() const {
  return closest_case.is_null() ? 0.0 : closest_case.value("allowed", 0.0);
}

std::optional<std::vector<Comparison>> read_comparisons(const fs::path& dir) {
  if (!fs::is_directory(dir)) {
    std::cerr << "summary: no differential reports in " << dir << "\n";
    return std::nullopt;
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<Comparison> rows;
  for (const fs::path& file : files) {
    const auto report = read_json(file);
    if (!report || !report->contains("comparisons")) continue;
    for (const json& c : (*report)["comparisons"]) {
      const std::string name = c.value("name", "?"), library = c.value("library", "?");
      auto row = std::find_if(rows.begin(), rows.end(), [&](const Comparison& r) {
        return r.name == name && r.library == library;
      });
      if (row == rows.end()) {
        rows.push_back(
            Comparison{name, library, c.value("oracle", "?"), true, 0, 0.0, 0.0, json()});
        row = rows.end() - 1;
      }
      row->passed = row->passed && c.value("passed", false);
      row->samples += c.value("samples", 0L);
      row->worst_absolute = std::max(row->worst_absolute, c.value("worst_absolute", 0.0));
      const double fraction = c.value("worst_fraction_of_bound", 0.0);
      if (fraction >= row->fraction_of_bound) {
        row->fraction_of_bound = fraction;
        if (c.contains("worst_fraction_of_bound_case"))
          row->closest_case = c["worst_fraction_of_bound_case"];
      }
    }
  }
  if (rows.empty()) {
    std::cerr << "summary: no comparisons found in " << dir << "\n";
    return std::nullopt;
  }
  return rows;
}

MutationScore mutation_score(const json& matrix) {
  const json& score = matrix.value("score", json::object());
  MutationScore s;
  s.caught = score.value("killed", 0) + score.value("crashed", 0) + score.value("hung", 0);
  s.equivalent = score.value("equivalent", 0);
  s.countable = score.value("mutants", 0) - s.equivalent;
  s.survived = score.value("survived", 0);
  s.score = score.value("score", 0.0);
  s.passed = matrix.value("passed", false);
  return s;
}

std::optional<double> chapter_scene_error(const json& mutant) {
  if (mutant.value("kind", "") != "chapter" || !mutant.contains("scene")) return std::nullopt;
  const json& scene = mutant["scene"];
  const std::string id = mutant.value("id", "");
  const char* key = id == "quat-convention"  ? "quat_convention"
                    : id == "compose-order"  ? "compose_order"
                    : id == "point-vs-frame" ? "point_vs_frame"
                                             : nullptr;
  if (!key || !scene.contains(key) || !scene[key].is_number()) return std::nullopt;
  return scene[key].get<double>();
}

}  // namespace transforms::harness
