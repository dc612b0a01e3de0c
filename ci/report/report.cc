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

// A section: its heading, then `body` (the page's sections all have this shape).
std::string section(const std::string& id, const std::string& title, const std::string& body) {
  return "<section id=\"" + id + "\">\n<h2>" + title + "</h2>\n" + body + "</section>\n";
}

// A section's body from what was read of its input: write(*input), or, if
// the input could not be read, the "not available" line (and ok = false).
template <class Input, class Write>
std::string body_of(const std::optional<Input>& input, const std::string& what,
                    const fs::path& path, bool& ok, Write write) {
  if (!input) {
    ok = false;
    return missing(what, path);
  }
  return write(*input);
}

// A table's header cells, one <th> per name.
std::string head(const std::vector<std::string>& names) {
  std::string html;
  for (const std::string& name : names) html += "<th>" + escape(name) + "</th>";
  return html;
}

// One row: its name (the row's header cell) and its cells, already HTML; an
// id for the row when the browser test looks it up.
struct Row {
  std::string name, cells, id;
};

// The one table writer: <table attributes>, the header row `header` (HTML
// cells; none if empty), then a <tr> per row.
// Inside a box that scrolls sideways, so that a wide table (the kill matrix)
// never makes the page wider than the window.
std::string table(const std::string& attributes, const std::string& header,
                  const std::vector<Row>& rows) {
  std::string html =
      "<div class=\"wide\"><table" + (attributes.empty() ? "" : " " + attributes) + ">\n";
  if (!header.empty()) html += "<tr>" + header + "</tr>\n";
  for (const Row& row : rows) {
    html += (row.id.empty() ? "<tr>" : "<tr id=\"" + row.id + "\">") + "<th scope=\"row\">" +
            escape(row.name) + "</th>" + row.cells + "</tr>\n";
  }
  return html + "</table></div>\n";
}

// A whole-number cell.
std::string count_cell(const std::string& id, int value) {
  return number(id, value, std::to_string(value));
}

std::string pass_cell(const std::string& id, bool pass, const std::string& yes,
                      const std::string& no) {
  return text_cell(id, pass ? yes : no, pass ? "pass" : "fail");
}

std::string suites_section(const fs::path& path, bool& ok) {
  const auto suites = harness::read_suites(path);
  return section(
      "suites", "Suites (ctest labels)",
      body_of(suites, "suites.tsv", path, ok, [](const std::vector<harness::SuiteLine>& lines) {
        std::vector<Row> rows;
        bool all_pass = true;
        for (const harness::SuiteLine& s : lines) {
          all_pass = all_pass && s.status == "PASS";
          const std::string id = "suite-" + id_of(s.label);
          rows.push_back(
              {s.label,
               text_cell(id + "-status", s.status, s.status == "PASS" ? "pass" : "fail") +
                   count_cell(id + "-passed", s.passed) + count_cell(id + "-total", s.total) +
                   number(id + "-seconds", s.seconds, fixed(s.seconds, 1)),
               ""});
        }
        return table("", head({"label", "result", "passed", "tests", "seconds"}), rows) +
               "<p id=\"suites-verdict\">" +
               std::string(all_pass ? "every suite passed" : "SOME SUITE FAILED") + "</p>\n";
      }));
}

// The error as a share of its bound, as a bar (the full width is the bound).
std::string bar(double fraction_of_bound, bool passed) {
  constexpr double kBarWidth = 160.0;
  const double share = std::clamp(fraction_of_bound, 0.0, 1.0);
  return "<td><svg class=\"bar\" width=\"" + fixed(kBarWidth, 0) +
         "\" height=\"12\" role=\"img\" aria-label=\"error against its bound\"><rect width=\"" +
         fixed(kBarWidth, 0) + "\" height=\"12\" fill=\"#eee\" stroke=\"#999\"/><rect " +
         "width=\"" + fixed(share * kBarWidth, 2) + "\" height=\"12\" fill=\"" +
         (passed ? "#4a90d9" : "#c62828") + "\"/></svg></td>";
}

std::string differential_section(const fs::path& dir, bool& ok) {
  const auto comparisons = harness::read_comparisons(dir);
  return section(
      "differential", "Differential: each function against an independent implementation",
      "<p>At each function's closest case: its error and what the bound allows at that input's "
      "scale; the bar is the error as a share of the bound (the full width).</p>\n" +
          body_of(comparisons, "differential reports", dir, ok,
                  [](const std::vector<harness::Comparison>& all) {
                    std::vector<Row> rows;
                    for (const harness::Comparison& row : all) {
                      const std::string id = "diff-" + id_of(row.library) + "-" + id_of(row.name);
                      rows.push_back(
                          {row.name,
                           "<td>" + escape(row.library) + "</td><td>" + escape(row.oracle) +
                               "</td>" +
                               number(id + "-samples", static_cast<double>(row.samples),
                                      std::to_string(row.samples)) +
                               number(id + "-error", row.error(), sci(row.error())) +
                               number(id + "-allowed", row.allowed(), sci(row.allowed())) +
                               number(id + "-fraction", row.fraction_of_bound,
                                      fixed(100.0 * row.fraction_of_bound, 0) + "%") +
                               bar(row.fraction_of_bound, row.passed) +
                               pass_cell(id + "-passed", row.passed, "within bound", "FAILED"),
                           id});
                    }
                    return table("",
                                 head({"function", "library", "oracle", "samples", "error",
                                       "allowed", "share of bound", "", "result"}),
                                 rows);
                  }));
}

// A score's cells: caught "of" countable, the score, ids under `prefix`.
std::string score_cells(const std::string& prefix, const harness::MutationScore& s) {
  return count_cell(prefix + "-caught", s.caught) + "<td>of</td>" +
         count_cell(prefix + "-countable", s.countable) +
         number(prefix + "-value", s.score, fixed(100.0 * s.score, 1) + "%");
}

std::string suite_cell(const std::string& id, const harness::MutationScore& s) {
  return text_cell(id, s.passed ? "suite passed" : "FAILED");
}

// The grid's cell of one mutant against one suite: K killed, . survived.
std::string grid_cell(const json& cells, const std::string& mutant, const std::string& suite) {
  const std::string cell = cells.contains(mutant) && cells[mutant].contains(suite)
                               ? cells[mutant][suite].get<std::string>()
                               : "";
  return "<td id=\"cell-" + id_of(mutant) + "--" + id_of(suite) + "\" class=\"cell " +
         escape(cell) + "\" title=\"" + escape(mutant + " x " + suite + ": " + cell) + "\">" +
         (cell == "killed"     ? "K"
          : cell == "survived" ? "."
                               : escape(cell)) +
         "</td>";
}

std::string kill_matrix(const json& matrix) {
  std::vector<std::string> suites;
  std::string header =
      head({"mutant", "kind", "outcome", "signature", "error on the chapter's scene (m)"});
  for (const json& suite : matrix.value("suites", json::array())) {
    suites.push_back(suite.value("name", "?"));
    header += "<th class=\"suite\"><span>" + escape(suites.back()) + "</span></th>";
  }
  const json& cells = matrix.value("matrix", json::object());
  std::vector<Row> rows;
  for (const json& m : matrix.value("mutants", json::array())) {
    const std::string mutant = m.value("id", "?");
    const std::string id = "mutant-" + id_of(mutant);
    std::string html =
        "<td>" + escape(m.value("kind", "?")) + "</td>" +
        text_cell(id + "-outcome", m.value("outcome", "?")) +
        pass_cell(id + "-signature", m.value("signature_ok", false), "matches", "MISMATCH");
    const auto error = harness::chapter_scene_error(m);
    html += error ? number(id + "-scene-error", *error, fixed(*error, 4)) : "<td></td>";
    for (const std::string& suite : suites) html += grid_cell(cells, mutant, suite);
    rows.push_back({mutant, html, ""});
  }
  const harness::MutationScore s = harness::mutation_score(matrix);
  return table("class=\"grid\"", header, rows) +
         "<p>K: the suite failed against the mutant (killed it); .: it passed "
         "(the mutant survived it).</p>\n" +
         table("id=\"score\"", "",
               {{"mutation score", score_cells("score", s), ""},
                {"survived",
                 count_cell("score-survived", s.survived) + "<td>equivalent</td>" +
                     count_cell("score-equivalent", s.equivalent) + suite_cell("score-suite", s),
                 ""}});
}

std::string mutation_section(const fs::path& path, bool& ok) {
  return section("kill-matrix", "Kill matrix: bugs compiled in on purpose, each must be caught",
                 body_of(harness::read_json(path), "kill_matrix.json", path, ok, kill_matrix));
}

// The generated mutants: score, kills per label (and alone), the survivors.
std::string generated_mutants(const json& matrix) {
  const harness::MutationScore s = harness::mutation_score(matrix);
  std::vector<Row> labels;
  const json& by_label = matrix.value("labels", json::object());
  for (const auto& [label, kills] : by_label.items()) {
    const std::string id = "generated-" + id_of(label);
    labels.push_back({label,
                      count_cell(id + "-kills", kills.value("kills", 0)) +
                          count_cell(id + "-alone", kills.value("kills_alone", 0)),
                      ""});
  }
  std::string html =
      table("id=\"generated-score\"", "",
            {{"mutation score", score_cells("generated", s) + suite_cell("generated-suite", s),
              ""}}) +
      table("id=\"generated-labels\"", head({"label", "kills", "kills alone"}), labels);
  for (const json& m : matrix.value("mutants", json::array())) {
    if (m.value("outcome", "") == "survived")
      html += "<p class=\"fail\">survived: " + escape(m.value("id", "?")) + " (" +
              escape(m.value("bug", "?")) + ")</p>\n";
  }
  return html;
}

std::string generated_section(const fs::path& path, bool& ok) {
  return section(
      "generated", "Generated mutants (mutants/generate.py over lib/)",
      body_of(harness::read_json(path), "kill_matrix.json", path, ok, generated_mutants));
}

// lib/'s line and branch coverage (gcovr's JSON summary, ci/coverage.sh).
std::string coverage_section(const fs::path& path, bool& ok) {
  return section(
      "coverage", "Coverage of lib/ (gcovr)",
      body_of(harness::read_json(path), "summary.json", path, ok, [](const json& summary) {
        const double lines = summary.value("line_percent", 0.0);
        const double branches = summary.value("branch_percent", 0.0);
        std::vector<Row> rows = {
            {"lines", number("coverage-lines", lines, fixed(lines, 1) + "%") + "<td>goal 98%</td>",
             ""},
            {"branches",
             number("coverage-branches", branches, fixed(branches, 1) + "%") + "<td>goal 95%</td>",
             ""}};
        // ci/coverage_report.py's addition: the branches without gcovr's filters.
        if (const auto extra = summary.find("transforms"); extra != summary.end()) {
          const double raw = extra->value("unfiltered_branch_percent", 0.0);
          rows.push_back(
              {"branches without the throw/unreachable filters",
               number("coverage-branches-unfiltered", raw, fixed(raw, 1) + "%") + "<td></td>", ""});
        }
        return table("id=\"coverage-table\"", "", rows) +
               "<p>From the unit, property and differential labels (Debug, --coverage); every "
               "uncovered line with its reason: lib/results/coverage.md.</p>\n";
      }));
}

// The demo's answers: the pusher's coordinates and the residuals.
std::string demo_numbers(const json& metrics) {
  std::vector<Row> rows;
  for (const char* key : {"pusher_in_tee", "pusher_recovered"}) {
    const json& v = metrics.value(key, json::array());
    std::string cells;
    for (std::size_t i = 0; i < v.size(); ++i) {
      const double x = v[i].get<double>();
      cells += number("demo-" + id_of(key) + "-" + std::to_string(i), x, fixed(x, 4));
    }
    rows.push_back({std::string(key) + " (m)", cells, ""});
  }
  for (const char* key : {"quat_multiply_max_err", "quat_to_matrix_max_err",
                          "rotate_vector_max_err", "frame_roundtrip_max_err"}) {
    const double x = metrics.value(key, -1.0);
    rows.push_back({key, number("demo-" + id_of(key), x, full(x)), ""});
  }
  return table("", "", rows) +
         "<p>Residuals against mju_* are rounded to 6 decimals in metrics.json (seed " +
         std::to_string(metrics.value("seed", 0)) + ", " +
         std::to_string(metrics.value("samples", 0)) + " samples).</p>\n";
}

std::string demo_section(const fs::path& path, bool& ok) {
  const auto metrics = harness::read_json(path);
  std::string body = body_of(metrics, "the demo's metrics.json", path, ok, demo_numbers);
  if (metrics) {
    body += picture("demo-picture", path.parent_path() / "transforms.svg",
                    "the demo's picture, transforms.svg", ok);
  }
  return section("demo", "Demo (transforms_demo, the chapter's scene)", body);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Writes the harness's results as one HTML page (the text summary's numbers)."};
  std::string out, bench_plot, live_figure;
  harness::ResultFiles files;
  app.add_option("--out", out, "the HTML file to write")->required();
  harness::add_result_options(app, files);
  app.add_option("--bench-plot", bench_plot, "the benchmark's throughput plot (SVG)");
  app.add_option("--live-figure", live_figure, "link to the live figure, relative to the page");
  CLI11_PARSE(app, argc, argv);

  bool ok = true;
  std::string body = suites_section(files.suites, ok);
  if (!files.differential.empty()) body += differential_section(files.differential, ok);
  if (!files.kill_matrix.empty()) body += mutation_section(files.kill_matrix, ok);
  if (!files.generated_kill_matrix.empty())
    body += generated_section(files.generated_kill_matrix, ok);
  if (!files.coverage.empty()) body += coverage_section(files.coverage, ok);
  if (!bench_plot.empty()) {
    // The plot's path as seen from the page (not the path of the machine that
    // wrote it): the page may be copied, with its tree, elsewhere.
    const fs::path page_dir = fs::absolute(fs::path(out)).parent_path();
    const std::string shown =
        fs::absolute(fs::path(bench_plot)).lexically_normal().lexically_relative(page_dir).string();
    body += section("bench", "Benchmark: throughput against N",
                    "<p>From <span id=\"bench-plot-path\">" + escape(shown) + "</span> (relative to this page).</p>\n" +
                        picture("bench-plot", bench_plot, "the benchmark's plot", ok));
  }
  if (!files.demo.empty()) body += demo_section(files.demo, ok);
  if (!live_figure.empty()) {
    body += section("live", "The live figure",
                    "<p><a id=\"live-link\" href=\"" + escape(live_figure) +
                        "\">The chapter's \"See it work\": drag the tee frame, watch the pusher's "
                        "coordinates</a> (the toolkit compiled to WebAssembly).</p>\n");
  }

  const std::string page =
      "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<link rel=\"icon\" href=\"data:,\">\n<title>transforms: harness report</title>\n<style>\n"
      "body { font: 14px/1.4 system-ui, sans-serif; margin: 1.2em; color: #222; }\n"
      "table { border-collapse: collapse; margin: 0.5em 0; }\n"
      "td, th { padding: 2px 8px; border-bottom: 1px solid #eee; text-align: right; "
      "font-variant-numeric: tabular-nums; }\n"
      // A number never breaks ("1.00e-" / "14"); a table wider than the
      // window scrolls inside its own box.
      "td { white-space: nowrap; }\n.wide { max-width: 100%; overflow-x: auto; }\n"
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
