// bench_report: Google Benchmark JSON in, ratio table (Markdown) and SVG plot out.
//
//   bench_report <run.json> --label <build> [--table <out.md>] [--svg <out.svg>]
//                [--roofline-svg <out.svg>]
//
// Each output is written to a temporary file and renamed into place, so a
// failed run leaves no half-written file. Exit status 1 with a message on
// unreadable or malformed input.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "report.h"

namespace {

int usage() {
  std::cerr
      << "usage: bench_report <run.json> --label <build> [--table <out.md>] [--svg <out.svg>] "
         "[--roofline-svg <out.svg>]\n";
  return 2;
}

void write_atomically(const std::string& path, const std::string& content) {
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << content;
    out.close();
    if (!out) throw std::runtime_error("cannot write " + temporary);
  }
  std::filesystem::rename(temporary, path);
}

}  // namespace

int main(int argc, char** argv) {
  std::string input, label, table, svg, roofline_svg;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--label" && has_value) {
      label = argv[++i];
    } else if (arg == "--table" && has_value) {
      table = argv[++i];
    } else if (arg == "--svg" && has_value) {
      svg = argv[++i];
    } else if (arg == "--roofline-svg" && has_value) {
      roofline_svg = argv[++i];
    } else if (!arg.empty() && arg[0] != '-' && input.empty()) {
      input = arg;
    } else {
      return usage();
    }
  }
  if (input.empty() || label.empty()) return usage();
  try {
    std::ifstream in(input);
    if (!in) throw std::runtime_error("cannot open " + input);
    const nlohmann::json document = nlohmann::json::parse(in);
    const transforms::bench::BenchmarkRun run = transforms::bench::parse_run(document);
    const std::string markdown = transforms::bench::ratio_table(run, label);
    if (!table.empty()) write_atomically(table, markdown);
    if (!svg.empty()) write_atomically(svg, transforms::bench::svg_plot(run, label));
    if (!roofline_svg.empty()) {
      write_atomically(roofline_svg, transforms::bench::svg_roofline(run, label));
    }
    std::cout << markdown;
    for (const auto& goal : transforms::bench::goals(run)) {
      if (!goal.ratio)
        std::cerr << "bench_report: goal not evaluated (missing benchmark): " << goal.description
                  << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "bench_report: " << input << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
