#include "transforms_diff/report.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <ostream>
#include <system_error>

#include <fmt/format.h>

namespace transforms::diff {
namespace {

std::string format_quat(const Quaternion& q) {
  return fmt::format("[{:.17g}, {:.17g}, {:.17g}, {:.17g}]", q.w, q.x, q.y, q.z);
}
std::string format_vec(const Vec3& v) {
  return fmt::format("({:.17g}, {:.17g}, {:.17g})", v.x, v.y, v.z);
}
std::string format_mat(const Mat3& m) {
  return fmt::format("[{}, {}, {}]", format_vec(m.row(0)), format_vec(m.row(1)),
                     format_vec(m.row(2)));
}
std::string format_values(const std::vector<double>& values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
    s += fmt::format("{}{:.17g}", i == 0 ? "" : ", ", values[i]);
  return s + "]";
}

// JSON has no infinity or NaN; nlohmann would write null. Say what it was.
nlohmann::json number(double d) {
  if (std::isfinite(d)) return d;
  return std::isnan(d) ? "nan" : (d > 0 ? "inf" : "-inf");
}
nlohmann::json numbers(const std::vector<double>& values) {
  nlohmann::json a = nlohmann::json::array();
  for (const double d : values) a.push_back(number(d));
  return a;
}

nlohmann::json input_json(const Fields& f, const Sample& s) {
  nlohmann::json fields = nlohmann::json::object();
  if (f.qa != nullptr) fields[f.qa] = {s.qa.w, s.qa.x, s.qa.y, s.qa.z};
  if (f.qb != nullptr) fields[f.qb] = {s.qb.w, s.qb.x, s.qb.y, s.qb.z};
  if (f.va != nullptr) fields[f.va] = {s.va.x, s.va.y, s.va.z};
  if (f.vb != nullptr) fields[f.vb] = {s.vb.x, s.vb.y, s.vb.z};
  if (f.vc != nullptr) fields[f.vc] = {s.vc.x, s.vc.y, s.vc.z};
  if (f.m != nullptr) fields[f.m] = s.m.row_major();
  if (f.s != nullptr) fields[f.s] = number(s.s);
  return {{"family", std::string(to_string(s.family))}, {"index", s.index}, {"fields", fields}};
}

nlohmann::json case_json(const Summary& summary, const Case& c) {
  return {{"input", input_json(summary.fields, c.sample)},
          {"ours", numbers(c.ours)},
          {"oracle", numbers(c.oracle)},
          {"absolute", number(c.distance.absolute)},
          {"relative", number(c.distance.relative)},
          {"ulps", c.distance.ulps},
          {"oracle_negated", c.distance.negated},
          {"scale", number(c.scale)},
          {"allowed", number(c.allowed)}};
}

std::string where(const Sample& s) { return fmt::format("{} #{}", to_string(s.family), s.index); }

}  // namespace

std::string describe_input(const Fields& f, const Sample& s) {
  std::string text;
  const auto add = [&text](const char* name, const std::string& value) {
    if (name == nullptr) return;
    if (!text.empty()) text += ' ';
    text += fmt::format("{}={}", name, value);
  };
  add(f.qa, format_quat(s.qa));
  add(f.qb, format_quat(s.qb));
  add(f.va, format_vec(s.va));
  add(f.vb, format_vec(s.vb));
  add(f.vc, format_vec(s.vc));
  add(f.m, format_mat(s.m));
  add(f.s, fmt::format("{:.17g}", s.s));
  return text;
}

std::string describe_failure(const Summary& summary, const Case& c) {
  const bool random = c.sample.family != Family::kFixed;
  return fmt::format(
      "{} disagrees with {} ({}): max |ours - oracle| = {:.3g} > allowed {:.3g} (scale {:.3g}){}\n"
      "  input ({}): {}\n"
      "  ours   {} = {}\n"
      "  oracle {} = {}\n"
      "  replay: {}",
      summary.ours, summary.oracle, summary.library, c.distance.absolute, c.allowed, c.scale,
      c.distance.negated ? ", against -oracle (sign free)" : "", where(c.sample),
      describe_input(summary.fields, c.sample), summary.output, format_values(c.ours),
      summary.output, format_values(c.oracle),
      random ? fmt::format("--seed={} --first-sample={} --samples=1 --gtest_filter=*/{}",
                           summary.seed, c.sample.index, summary.name)
             : fmt::format("fixed case #{} (in every run) --gtest_filter=*/{}", c.sample.index,
                           summary.name));
}

Summary summary_header(const char* name, const char* ours, const char* oracle, const char* library,
                       const char* output, const char* note, const Fields& fields,
                       const Bound& bound, bool up_to_sign, bool bit_identical,
                       std::uint64_t seed) {
  Summary s;
  s.name = name;
  s.ours = ours;
  s.oracle = oracle;
  s.library = library;
  s.output = output;
  s.note = note;
  s.fields = fields;
  s.bound = bound;
  s.up_to_sign = up_to_sign;
  s.bit_identical_expected = bit_identical;
  s.seed = seed;
  return s;
}

std::int64_t now_ticks() { return std::chrono::steady_clock::now().time_since_epoch().count(); }

double seconds_since(std::int64_t start_ticks) {
  const std::chrono::steady_clock::duration elapsed{now_ticks() - start_ticks};
  return std::chrono::duration<double>(elapsed).count();
}

Accumulator::Accumulator(Summary header, std::size_t max_failures_kept)
    : summary_(std::move(header)), max_failures_kept_(max_failures_kept) {}

void Accumulator::add(const Sample& sample, std::span<const double> ours,
                      std::span<const double> oracle, double scale, double allowance) {
  const Distance d = distance(ours, oracle, summary_.up_to_sign);
  const double allowed = summary_.bound.allowed(scale) + allowance;
  // A NaN scale (bad input to the scale function) must fail, not pass.
  const bool ok = d.absolute <= allowed;
  double ratio = d.absolute / allowed;
  if (std::isnan(ratio)) ratio = std::numeric_limits<double>::infinity();
  if (sample.family == Family::kFixed) {
    ++summary_.fixed_samples;
  } else {
    ++summary_.random_samples;
  }
  const auto keep = [&] {
    return Case{sample,
                std::vector<double>(ours.begin(), ours.end()),
                std::vector<double>(oracle.begin(), oracle.end()),
                d,
                scale,
                allowed};
  };
  const bool first = !any_;
  any_ = true;
  if (first || d.absolute > summary_.worst_absolute) {
    summary_.worst_absolute = d.absolute;
    summary_.at_absolute = keep();
  }
  if (first || d.relative > summary_.worst_relative) {
    summary_.worst_relative = d.relative;
    summary_.at_relative = keep();
  }
  if (first || d.ulps > summary_.worst_ulps) {
    summary_.worst_ulps = d.ulps;
    summary_.at_ulps = keep();
  }
  if (first || ratio > summary_.worst_ratio) {
    summary_.worst_ratio = ratio;
    summary_.at_ratio = keep();
  }
  if (!ok) {
    ++summary_.failures;
    if (summary_.kept_failures.size() < max_failures_kept_)
      summary_.kept_failures.push_back(keep());
  }
}

Summary Accumulator::finish(double seconds) {
  summary_.seconds = seconds;
  return std::move(summary_);
}

void print_table(std::ostream& os, const std::vector<Summary>& summaries) {
  os << fmt::format("{:<34} {:<36} {:>8} {:>9} {:>9} {:>9} {:>8} {:>6}\n", "ours", "oracle",
                    "samples", "worst abs", "worst rel", "worst ulp", "of bound", "fails");
  for (const Summary& s : summaries) {
    os << fmt::format("{:<34} {:<36} {:>8} {:>9.2g} {:>9.2g} {:>9} {:>7.1f}% {:>6}\n", s.ours,
                      s.oracle, s.samples(), s.worst_absolute, s.worst_relative, s.worst_ulps,
                      100.0 * s.worst_ratio, s.failures);
    if (s.worst_absolute > 0.0) {
      os << fmt::format("    worst abs at {}: {}\n", where(s.at_absolute.sample),
                        describe_input(s.fields, s.at_absolute.sample));
    }
  }
}

// A Markdown table cell: a pipe would end the cell, even inside backticks.
std::string cell(const std::string& text) {
  std::string escaped;
  for (const char c : text) {
    if (c == '|') escaped += '\\';
    escaped += c;
  }
  return escaped;
}

void print_markdown_table(std::ostream& os, const std::vector<Summary>& summaries) {
  os << "| comparison | ours | oracle | samples | worst abs | worst rel | worst ulp | of bound | "
        "worst abs at |\n"
        "|---|---|---|---:|---:|---:|---:|---:|---|\n";
  for (const Summary& s : summaries) {
    os << fmt::format("| `{}` | `{}` | `{}` | {} | {:.2g} | {:.2g} | {} | {:.1f}% | {} |\n", s.name,
                      cell(s.ours), cell(s.oracle), s.samples(), s.worst_absolute, s.worst_relative,
                      s.worst_ulps, 100.0 * s.worst_ratio,
                      s.worst_absolute > 0.0 ? where(s.at_absolute.sample) : "(exact everywhere)");
  }
}

void print_markdown_results(std::ostream& os, const RunInfo& info, std::string_view build,
                            const std::vector<Summary>& summaries, std::string_view footer) {
  os << "# Differential worst cases\n\n"
     << "Generated by `differential_run --markdown` (differential/tools/differential_run.cc, "
        "differential/README.md); do not edit by hand. This run:\n\n"
     << "```\n"
     << info.command << "    # " << build << " build\n"
     << "```\n\n";
  print_markdown_table(os, summaries);
  os << "\n\"of bound\" is the worst `error / allowed` over all samples: how close the\n"
        "comparison came to failing. A relative error of `inf` means the oracle's output\n"
        "was exactly zero where ours was not (a dot product cancelling, an angle of\n"
        "exactly 0): the absolute error is the measure there. Huge ulp distances\n"
        "likewise come from components that are ~0 by cancellation. The full input of\n"
        "every worst case, and both outputs, are in the JSON report.\n\n"
     << footer << "\n";
}

nlohmann::json report_json(const RunInfo& info, const std::vector<Summary>& summaries) {
  nlohmann::json comparisons = nlohmann::json::array();
  bool passed = true;
  for (const Summary& s : summaries) {
    passed = passed && s.passed();
    nlohmann::json failures = nlohmann::json::array();
    for (const Case& c : s.kept_failures) failures.push_back(case_json(s, c));
    comparisons.push_back({
        {"name", s.name},
        {"ours", s.ours},
        {"oracle", s.oracle},
        {"library", s.library},
        {"output", s.output},
        {"note", s.note},
        {"up_to_sign", s.up_to_sign},
        {"bit_identical_expected", s.bit_identical_expected},
        {"bound",
         {{"absolute", s.bound.absolute},
          {"relative", s.bound.relative},
          {"unit_scale", s.bound.unit_scale},
          {"tiny_scale", s.bound.tiny_scale}}},
        {"samples", s.samples()},
        {"fixed_samples", s.fixed_samples},
        {"random_samples", s.random_samples},
        {"failures", s.failures},
        {"passed", s.passed()},
        {"worst_absolute", number(s.worst_absolute)},
        {"worst_relative", number(s.worst_relative)},
        {"worst_ulps", s.worst_ulps},
        {"worst_fraction_of_bound", number(s.worst_ratio)},
        {"worst_absolute_case", case_json(s, s.at_absolute)},
        {"worst_relative_case", case_json(s, s.at_relative)},
        {"worst_ulps_case", case_json(s, s.at_ulps)},
        {"worst_fraction_of_bound_case", case_json(s, s.at_ratio)},
        {"kept_failures", failures},
        {"seconds", s.seconds},
    });
  }
  return {{"schema", kReportSchema},
          {"suite", info.suite},
          {"command", info.command},
          {"seed", info.seed},
          {"random_samples_per_comparison", info.samples},
          {"first_sample", info.first_sample},
          {"passed", passed},
          {"comparisons", comparisons}};
}

std::optional<std::string> write_json_atomically(const std::filesystem::path& path,
                                                 const nlohmann::json& json) {
  std::error_code ec;
  if (path.has_parent_path()) {
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec)
      return fmt::format("cannot create directory {}: {}", path.parent_path().string(),
                         ec.message());
  }
  const std::filesystem::path temporary = path.string() + fmt::format(".tmp.{}", ::getpid());
  {
    std::ofstream file(temporary, std::ios::out | std::ios::trunc);
    if (!file) return fmt::format("cannot open {} for writing", temporary.string());
    file << json.dump(2) << '\n';
    file.flush();
    if (!file) {
      file.close();
      std::filesystem::remove(temporary, ec);
      return fmt::format("writing {} failed", temporary.string());
    }
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    const std::string message =
        fmt::format("cannot rename {} to {}: {}", temporary.string(), path.string(), ec.message());
    std::filesystem::remove(temporary, ec);
    return message;
  }
  return std::nullopt;
}

}  // namespace transforms::diff
