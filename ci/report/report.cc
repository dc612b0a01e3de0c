// transforms_harness_report: the main job's summary as one HTML page.
//
// The same inputs as the text summary (transforms_harness_summary), read by
// the same code (ci/summary/results.h), so every number on the page is one
// the summary prints from the same JSON:
//   - each suite (ctest label) and its result;
//   - the differential table: each function's error at its closest case,
//     drawn against its bound;
//   - the kill matrix: mutant x check-suite grid, outcome, signature matched,
//     the chapter mutants' error on the chapter's scene, the score;
//   - the benchmark's plot, the demo's picture and numbers;
//   - a link to the live figure.
// Each number's cell carries data-value (the JSON's value, full precision) and
// an id, for the browser test. Pictures are embedded as data: URLs, so the
// page is one file. Exit 0, or 2 if an input it was given is missing or
// unreadable (its section then says so; the page is still written).
//
//   transforms_harness_report --out FILE.html --suites FILE.tsv
//       [--differential DIR] [--kill-matrix FILE] [--demo METRICS.json]
//       [--bench-plot FILE.svg] [--live-figure HREF]
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "results.h"
#include "transforms_svg/svg.h"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;
namespace harness = transforms::harness;
using transforms::svg::escape;
using transforms::svg::read_file;

// An id from free text: letters, digits and '-' only.
std::string id_of(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    out += keep ? c : '-';
  }
  return out;
}

std::string fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

std::string sci(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2e", value);
  return buffer;
}

std::string full(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", value);
  return buffer;
}

// A number cell: the text a person reads, the JSON's value for a test.
std::string number(const std::string& id, double value, const std::string& text) {
  return "<td id=\"" + id + "\" data-value=\"" + full(value) + "\">" + escape(text) + "</td>";
}

std::string text_cell(const std::string& id, const std::string& text,
                      const std::string& css_class = "") {
  return "<td id=\"" + id + "\"" + (css_class.empty() ? "" : " class=\"" + css_class + "\"") + ">" +
         escape(text) + "</td>";
}

std::string base64(const std::string& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += kAlphabet[(n >> 6) & 63];
    out += kAlphabet[n & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += kAlphabet[(n >> 6) & 63];
    out += '=';
  }
  return out;
}

std::string missing(const std::string& what, const fs::path& path) {
  return "<p class=\"missing\">not available: " + escape(what) + " (" + escape(path.string()) +
         ")</p>\n";
}

std::string picture(const std::string& id, const fs::path& path, const std::string& alt, bool& ok) {
  std::string svg;
  if (!read_file(path, svg)) {
    ok = false;
    return missing(alt, path);
  }
  return "<img id=\"" + id + "\" alt=\"" + escape(alt) + "\" src=\"data:image/svg+xml;base64," +
         base64(svg) + "\">\n";
}

std::string suites_section(const fs::path& path, bool& ok) {
  std::string html = "<section id=\"suites\">\n<h2>Suites (ctest labels)</h2>\n";
  const auto suites = harness::read_suites(path);
  if (!suites) {
    ok = false;
    return html + missing("suites.tsv", path) + "</section>\n";
  }
  html +=
      "<table>\n<tr><th>label</th><th>result</th><th>passed</th><th>tests</th>"
      "<th>seconds</th></tr>\n";
  bool all_pass = true;
  for (const harness::SuiteLine& s : *suites) {
    all_pass = all_pass && s.status == "PASS";
    const std::string id = "suite-" + id_of(s.label);
    html += "<tr><th scope=\"row\">" + escape(s.label) + "</th>" +
            text_cell(id + "-status", s.status, s.status == "PASS" ? "pass" : "fail") +
            number(id + "-passed", s.passed, std::to_string(s.passed)) +
            number(id + "-total", s.total, std::to_string(s.total)) +
            number(id + "-seconds", s.seconds, fixed(s.seconds, 1)) + "</tr>\n";
  }
  html += "</table>\n<p id=\"suites-verdict\">" +
          std::string(all_pass ? "every suite passed" : "SOME SUITE FAILED") + "</p>\n";
  return html + "</section>\n";
}

std::string differential_section(const fs::path& dir, bool& ok) {
  std::string html =
      "<section id=\"differential\">\n<h2>Differential: each function against an independent "
      "implementation</h2>\n<p>At each function's closest case: its error and what the bound "
      "allows at that input's scale; the bar is the error as a share of the bound (the full "
      "width).</p>\n";
  const auto rows = harness::read_comparisons(dir);
  if (!rows) {
    ok = false;
    return html + missing("differential reports", dir) + "</section>\n";
  }
  html +=
      "<table>\n<tr><th>function</th><th>library</th><th>oracle</th><th>samples</th>"
      "<th>error</th><th>allowed</th><th>share of bound</th><th></th><th>result</th></tr>\n";
  constexpr double kBarWidth = 160.0;
  for (const harness::Comparison& row : *rows) {
    const std::string id = "diff-" + id_of(row.library) + "-" + id_of(row.name);
    const double share = std::clamp(row.fraction_of_bound, 0.0, 1.0);
    html += "<tr id=\"" + id + "\"><th scope=\"row\">" + escape(row.name) + "</th><td>" +
            escape(row.library) + "</td><td>" + escape(row.oracle) + "</td>" +
            number(id + "-samples", static_cast<double>(row.samples), std::to_string(row.samples)) +
            number(id + "-error", row.error(), sci(row.error())) +
            number(id + "-allowed", row.allowed(), sci(row.allowed())) +
            number(id + "-fraction", row.fraction_of_bound,
                   fixed(100.0 * row.fraction_of_bound, 0) + "%") +
            "<td><svg class=\"bar\" width=\"" + fixed(kBarWidth, 0) +
            "\" height=\"12\" role=\"img\" aria-label=\"error against its bound\"><rect width=\"" +
            fixed(kBarWidth, 0) + "\" height=\"12\" fill=\"#eee\" stroke=\"#999\"/><rect " +
            "width=\"" + fixed(share * kBarWidth, 2) + "\" height=\"12\" fill=\"" +
            (row.passed ? "#4a90d9" : "#c62828") + "\"/></svg></td>" +
            text_cell(id + "-passed", row.passed ? "within bound" : "FAILED",
                      row.passed ? "pass" : "fail") +
            "</tr>\n";
  }
  return html + "</table>\n</section>\n";
}

std::string mutation_section(const fs::path& path, bool& ok) {
  std::string html =
      "<section id=\"kill-matrix\">\n<h2>Kill matrix: bugs compiled in on purpose, each must be "
      "caught</h2>\n";
  const auto matrix = harness::read_json(path);
  if (!matrix) {
    ok = false;
    return html + missing("kill_matrix.json", path) + "</section>\n";
  }
  std::vector<std::string> suites;
  for (const json& suite : matrix->value("suites", json::array()))
    suites.push_back(suite.value("name", "?"));
  html +=
      "<table class=\"grid\">\n<tr><th>mutant</th><th>kind</th><th>outcome</th>"
      "<th>signature</th><th>error on the chapter's scene (m)</th>";
  for (const std::string& suite : suites)
    html += "<th class=\"suite\"><span>" + escape(suite) + "</span></th>";
  html += "</tr>\n";
  const json& cells = (*matrix)["matrix"];
  for (const json& m : matrix->value("mutants", json::array())) {
    const std::string mutant = m.value("id", "?");
    const std::string id = "mutant-" + id_of(mutant);
    const bool signature_ok = m.value("signature_ok", false);
    html += "<tr><th scope=\"row\">" + escape(mutant) + "</th><td>" + escape(m.value("kind", "?")) +
            "</td>" + text_cell(id + "-outcome", m.value("outcome", "?")) +
            text_cell(id + "-signature", signature_ok ? "matches" : "MISMATCH",
                      signature_ok ? "pass" : "fail");
    if (const auto error = harness::chapter_scene_error(m)) {
      html += number(id + "-scene-error", *error, fixed(*error, 4));
    } else {
      html += "<td></td>";
    }
    for (const std::string& suite : suites) {
      const std::string cell = cells.contains(mutant) && cells[mutant].contains(suite)
                                   ? cells[mutant][suite].get<std::string>()
                                   : "";
      html += "<td id=\"cell-" + id_of(mutant) + "--" + id_of(suite) + "\" class=\"cell " +
              escape(cell) + "\" title=\"" + escape(mutant + " x " + suite + ": " + cell) + "\">" +
              (cell == "killed"     ? "K"
               : cell == "survived" ? "."
                                    : escape(cell)) +
              "</td>";
    }
    html += "</tr>\n";
  }
  const json& score = (*matrix)["score"];
  const int caught = score.value("killed", 0) + score.value("crashed", 0) + score.value("hung", 0);
  const int countable = score.value("mutants", 0) - score.value("equivalent", 0);
  html +=
      "</table>\n<p>K: the suite failed against the mutant (killed it); .: it passed "
      "(the mutant survived it).</p>\n<table id=\"score\"><tr><th>mutation score</th>" +
      number("score-caught", caught, std::to_string(caught)) + "<td>of</td>" +
      number("score-countable", countable, std::to_string(countable)) +
      number("score-value", score.value("score", 0.0),
             fixed(100.0 * score.value("score", 0.0), 1) + "%") +
      "</tr><tr><th>survived</th>" +
      number("score-survived", score.value("survived", 0),
             std::to_string(score.value("survived", 0))) +
      "<td>equivalent</td>" +
      number("score-equivalent", score.value("equivalent", 0),
             std::to_string(score.value("equivalent", 0))) +
      text_cell("score-suite", matrix->value("passed", false) ? "suite passed" : "FAILED") +
      "</tr></table>\n";
  return html + "</section>\n";
}

// The generated mutants: score, kills per label (and alone), the survivors.
std::string generated_section(const fs::path& path, bool& ok) {
  std::string html =
      "<section id=\"generated\">\n<h2>Generated mutants (mutants/generate.py over lib/)</h2>\n";
  const auto matrix = harness::read_json(path);
  if (!matrix) {
    ok = false;
    return html + missing("kill_matrix.json", path) + "</section>\n";
  }
  const json& score = (*matrix)["score"];
  const int caught = score.value("killed", 0) + score.value("crashed", 0) + score.value("hung", 0);
  const int countable = score.value("mutants", 0) - score.value("equivalent", 0);
  html += "<table id=\"generated-score\"><tr><th>mutation score</th>" +
          number("generated-caught", caught, std::to_string(caught)) + "<td>of</td>" +
          number("generated-countable", countable, std::to_string(countable)) +
          number("generated-value", score.value("score", 0.0),
                 fixed(100.0 * score.value("score", 0.0), 1) + "%") +
          text_cell("generated-suite", matrix->value("passed", false) ? "suite passed" : "FAILED") +
          "</tr></table>\n<table id=\"generated-labels\"><tr><th>label</th><th>kills</th>"
          "<th>kills alone</th></tr>\n";
  for (const auto& [label, kills] : (*matrix)["labels"].items()) {
    html += "<tr><th>" + escape(label) + "</th>" +
            number("generated-" + id_of(label) + "-kills", kills.value("kills", 0),
                   std::to_string(kills.value("kills", 0))) +
            number("generated-" + id_of(label) + "-alone", kills.value("kills_alone", 0),
                   std::to_string(kills.value("kills_alone", 0))) +
            "</tr>\n";
  }
  html += "</table>\n";
  for (const json& m : matrix->value("mutants", json::array())) {
    if (m.value("outcome", "") == "survived")
      html += "<p class=\"fail\">survived: " + escape(m.value("id", "?")) + " (" +
              escape(m.value("bug", "?")) + ")</p>\n";
  }
  return html + "</section>\n";
}

// lib/'s line and branch coverage (gcovr's JSON summary, ci/coverage.sh).
std::string coverage_section(const fs::path& path, bool& ok) {
  std::string html = "<section id=\"coverage\">\n<h2>Coverage of lib/ (gcovr)</h2>\n";
  const auto summary = harness::read_json(path);
  if (!summary) {
    ok = false;
    return html + missing("summary.json", path) + "</section>\n";
  }
  const double lines = summary->value("line_percent", 0.0);
  const double branches = summary->value("branch_percent", 0.0);
  html +=
      "<table id=\"coverage-table\"><tr><th>lines</th>" +
      number("coverage-lines", lines, fixed(lines, 1) + "%") + "<td>goal 98%</td></tr>" +
      "<tr><th>branches</th>" + number("coverage-branches", branches, fixed(branches, 1) + "%") +
      "<td>goal 95%</td></tr></table>\n<p>From the unit, property and differential labels "
      "(Debug, --coverage); every uncovered line with its reason: lib/results/coverage.md.</p>\n";
  return html + "</section>\n";
}

std::string demo_section(const fs::path& path, bool& ok) {
  std::string html =
      "<section id=\"demo\">\n<h2>Demo (transforms_demo, the chapter's scene)</h2>\n";
  const auto metrics = harness::read_json(path);
  if (!metrics) {
    ok = false;
    return html + missing("the demo's metrics.json", path) + "</section>\n";
  }
  html += "<table>\n";
  for (const char* key : {"pusher_in_tee", "pusher_recovered"}) {
    const json& v = (*metrics)[key];
    html += std::string("<tr><th scope=\"row\">") + key + " (m)</th>";
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double x = v[i].get<double>();
      html += number("demo-" + id_of(key) + "-" + std::to_string(i), x, fixed(x, 4));
    }
    html += "</tr>\n";
  }
  for (const char* key : {"quat_multiply_max_err", "quat_to_matrix_max_err",
                          "rotate_vector_max_err", "frame_roundtrip_max_err"}) {
    const double x = metrics->value(key, -1.0);
    html += std::string("<tr><th scope=\"row\">") + key + "</th>" +
            number("demo-" + id_of(key), x, full(x)) + "</tr>\n";
  }
  html += "</table>\n<p>Residuals against mju_* are rounded to 6 decimals in metrics.json (seed " +
          std::to_string(metrics->value("seed", 0)) + ", " +
          std::to_string(metrics->value("samples", 0)) + " samples).</p>\n";
  html += picture("demo-picture", path.parent_path() / "transforms.svg",
                  "the demo's picture, transforms.svg", ok);
  return html + "</section>\n";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes the harness's results as one HTML page (the text summary's numbers)."};
  std::string out, suites, differential, kill_matrix, generated_kill_matrix, coverage, demo,
      bench_plot, live_figure;
  app.add_option("--out", out, "the HTML file to write")->required();
  app.add_option("--suites", suites, "suites.tsv written by ci/main.sh")->required();
  app.add_option("--differential", differential, "folder of differential report JSON files");
  app.add_option("--kill-matrix", kill_matrix, "the mutation suite's kill_matrix.json");
  app.add_option("--generated-kill-matrix", generated_kill_matrix,
                 "the generated mutants' kill_matrix.json (label mutation-generated)");
  app.add_option("--coverage", coverage, "gcovr's JSON summary of lib/ (ci/coverage.sh)");
  app.add_option("--demo", demo, "the demo's metrics.json (its transforms.svg beside it)");
  app.add_option("--bench-plot", bench_plot, "the benchmark's throughput plot (SVG)");
  app.add_option("--live-figure", live_figure, "link to the live figure, relative to the page");
  CLI11_PARSE(app, argc, argv);

  bool ok = true;
  std::string body = suites_section(suites, ok);
  if (!differential.empty()) body += differential_section(differential, ok);
  if (!kill_matrix.empty()) body += mutation_section(kill_matrix, ok);
  if (!generated_kill_matrix.empty()) body += generated_section(generated_kill_matrix, ok);
  if (!coverage.empty()) body += coverage_section(coverage, ok);
  if (!bench_plot.empty()) {
    body += "<section id=\"bench\">\n<h2>Benchmark: throughput against N</h2>\n<p>From " +
            escape(bench_plot) + ".</p>\n" +
            picture("bench-plot", bench_plot, "the benchmark's plot", ok) + "</section>\n";
  }
  if (!demo.empty()) body += demo_section(demo, ok);
  if (!live_figure.empty()) {
    body += "<section id=\"live\">\n<h2>The live figure</h2>\n<p><a id=\"live-link\" href=\"" +
            escape(live_figure) +
            "\">The chapter's \"See it work\": drag the tee frame, watch the pusher's "
            "coordinates</a> (the toolkit compiled to WebAssembly).</p>\n</section>\n";
  }

  const std::string page =
      "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<link rel=\"icon\" href=\"data:,\">\n<title>transforms: harness report</title>\n<style>\n"
      "body { font: 14px/1.4 system-ui, sans-serif; margin: 1.2em; color: #222; }\n"
      "table { border-collapse: collapse; margin: 0.5em 0; }\n"
      "td, th { padding: 2px 8px; border-bottom: 1px solid #eee; text-align: right; "
      "font-variant-numeric: tabular-nums; }\n"
      "th { text-align: left; }\n.pass { color: #1b5e20; }\n.fail { color: #b71c1c; "
      "font-weight: 700; }\n.missing { color: #b71c1c; }\n"
      ".grid td.cell { text-align: center; padding: 2px 3px; }\n"
      ".grid td.killed { background: #c8e6c9; }\n.grid td.survived { color: #999; }\n"
      ".grid th.suite { vertical-align: bottom; height: 14em; padding: 0; width: 1.6em; }\n"
      ".grid th.suite span { writing-mode: vertical-rl; transform: rotate(180deg); "
      "white-space: nowrap; font-weight: 400; font-size: 12px; }\n"
      "img { max-width: 100%; border: 1px solid #ddd; }\n"
      "</style>\n</head>\n<body>\n<h1>transforms: harness report</h1>\n<p>Every number here is "
      "read from the same files as summary.txt.</p>\n" +
      body + "</body>\n</html>\n";

  const fs::path out_path = out;
  const fs::path temp = out_path.string() + ".tmp";
  {
    std::ofstream file(temp, std::ios::binary);
    file << page;
    if (!file.flush()) {
      std::cerr << "report: cannot write " << temp << "\n";
      return 2;
    }
  }
  std::error_code error;
  fs::rename(temp, out_path, error);
  if (error) {
    std::cerr << "report: cannot rename " << temp << " to " << out_path << ": " << error.message()
              << "\n";
    return 2;
  }
  std::cout << "report: " << out_path.string() << "\n";
  return ok ? 0 : 2;
}
