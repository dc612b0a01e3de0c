// The SVG plot: throughput against N, both axes logarithmic, one line per path,
// the crossovers drawn as labelled vertical lines. Plain SVG 1.1 text, so any
// browser renders it and a diff shows what changed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "report.h"

namespace transforms::bench {
namespace {

constexpr double kWidth = 1080, kHeight = 640;
constexpr double kLeft = 84, kRight = 330, kTop = 78,
                 kBottom = 64;  // margins; the legend sits on the right
constexpr double kPlotW = kWidth - kLeft - kRight, kPlotH = kHeight - kTop - kBottom;
// x is log2 N over [-0.5, 16.5]: N = 1 ... 65,536 with half an octave of margin,
// so that a line at N = 1 is not hidden by the axis.
constexpr double kLog2Lo = -0.5, kLog2Hi = 16.5;
constexpr int kMaxLog2N = 16;

struct Style {
  const char* name;
  const char* label;
  const char* color;
  const char* dash;  // SVG stroke-dasharray, "" for solid
  double width;
};

constexpr Style kStyles[] = {
    {"BM_RotateVectorPerVector", "rotate_vector per vector (chapter)", "#d62728", "6 3", 1.8},
    {"BM_RotateVectorFastPerVector", "rotate_vector_fast per vector", "#ff7f0e", "6 3", 1.8},
    {"BM_QuatToMatrixOnceThenRotate", "quat_to_matrix once + rotate_by_matrix", "#8c564b", "", 1.8},
    {"BM_MjuRotVecQuatPerVector", "mju_rotVecQuat per vector", "#7f7f7f", "2 3", 1.8},
    {"BM_EigenMatrixProduct", "Eigen R * V (3×N product)", "#9467bd", "", 1.8},
    {"BM_EigenLazyProduct", "Eigen R.lazyProduct(V)", "#e377c2", "2 3", 1.8},
    {"BM_PlainSoaLoop", "plain SoA loop (reference)", "#111111", "1 3", 2.6},
    {"BM_RotateVectorsAos", "rotate_vectors, Vec3 array (ours)", "#2ca02c", "", 2.2},
    {"BM_RotateVectorsSoa", "rotate_vectors, SoA (ours, batch)", "#1f77b4", "", 3.0},
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

std::string text(double x, double y, const std::string& s, const char* extra = "") {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\" " + extra + ">" + escape(s) + "</text>\n";
}

std::string line(double x1, double y1, double x2, double y2, const char* style) {
  return "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" +
         num(y2) + "\" " + style + "/>\n";
}

double x_of(std::int64_t n) {
  return kLeft + kPlotW * (std::log2(static_cast<double>(n)) - kLog2Lo) / (kLog2Hi - kLog2Lo);
}

// The 1-2-5 steps: the largest at or below v, the smallest at or above v.
double step_below(double v) {
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {5.0, 2.0, 1.0}) {
    if (m * decade <= v) return m * decade;
  }
  return decade;
}
double step_above(double v) {
  const double decade = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * decade >= v) return m * decade;
  }
  return 10.0 * decade;
}

// "200 M", "1 G", "1.52 G" for items per second, `digits` significant.
std::string rate_label(double v, int digits = 6) {
  char b[32];
  if (v >= 1e9) {
    std::snprintf(b, sizeof b, "%.*g G", digits, v / 1e9);
  } else {
    std::snprintf(b, sizeof b, "%.*g M", digits, v / 1e6);
  }
  return b;
}

std::string context(const BenchmarkRun& run, const char* key) {
  const auto it = run.context.find(key);
  return it == run.context.end() ? "?" : it->second;
}

}  // namespace

std::string svg_plot(const BenchmarkRun& run, const std::string& label) {
  // The y range: the 1-2-5 steps around every plotted value.
  double lo = 1e300, hi = 0;
  std::vector<std::pair<const Style*, Series>> plotted;
  for (const Style& s : kStyles) {
    Series series_s = series(run, s.name);
    if (series_s.points.empty()) continue;
    for (const auto& [n, v] : series_s.points) {
      static_cast<void>(n);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
    plotted.emplace_back(&s, std::move(series_s));
  }
  if (plotted.empty()) lo = 1e6, hi = 1e9;
  // Headroom above the fastest point for the crossover labels.
  const double y_lo = std::log10(step_below(lo)), y_hi = std::log10(step_above(1.3 * hi));
  const auto y_of = [&](double v) {
    return kTop + kPlotH * (1.0 - (std::log10(v) - y_lo) / (y_hi - y_lo));
  };

  std::string svg;
  svg += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  svg += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + num(kWidth) + "\" height=\"" +
         num(kHeight) + "\" viewBox=\"0 0 " + num(kWidth) + " " + num(kHeight) +
         "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\">\n";
  svg += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg += text(kLeft, 28, "One rotation applied to N vectors: throughput (" + label + " build)",
              "font-size=\"17\" font-weight=\"bold\"");
  svg += text(kLeft, 48,
              context(run, "cpu_model") + ", " + context(run, "num_cpus") + " CPUs (" +
                  context(run, "host_name") + "), " + context(run, "date") + "; median of " +
                  std::to_string(run.repetitions) +
                  (run.repetitions == 1 ? " repetition" : " repetitions") +
                  "; load average at start " + context(run, "load_avg"),
              "font-size=\"11\" fill=\"#555\"");
  svg += text(kLeft, 63, "flags: " + context(run, "transforms_cxx_flags") + "; higher is better",
              "font-size=\"11\" fill=\"#555\"");

  // Grid and ticks. x: every power of two, labelled every second one.
  for (int k = 0; k <= kMaxLog2N; ++k) {
    const double x = x_of(std::int64_t{1} << k);
    svg += line(x, kTop, x, kTop + kPlotH, k % 2 == 0 ? "stroke=\"#ddd\"" : "stroke=\"#f0f0f0\"");
    if (k % 2 == 0) {
      svg += text(x, kTop + kPlotH + 18, std::to_string(std::int64_t{1} << k),
                  "text-anchor=\"middle\"");
    }
  }
  // y: 1, 2, 5 per decade, within the range.
  for (double d = std::floor(y_lo); d <= y_hi; d += 1) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, d);
      if (std::log10(v) < y_lo - 1e-9) continue;
      if (std::log10(v) > y_hi + 1e-9) break;
      const double y = y_of(v);
      svg += line(kLeft, y, kLeft + kPlotW, y, m == 1.0 ? "stroke=\"#ccc\"" : "stroke=\"#eee\"");
      svg += text(kLeft - 6, y + 4, rate_label(v), "text-anchor=\"end\"");
    }
  }
  svg += "<rect x=\"" + num(kLeft) + "\" y=\"" + num(kTop) + "\" width=\"" + num(kPlotW) +
         "\" height=\"" + num(kPlotH) + "\" fill=\"none\" stroke=\"#333\"/>\n";
  svg += text(kLeft + kPlotW / 2, kHeight - 22, "N, vectors rotated by one quaternion (log scale)",
              "text-anchor=\"middle\" font-size=\"13\"");
  svg += "<text transform=\"translate(20," + num(kTop + kPlotH / 2) +
         ") rotate(-90)\" text-anchor=\"middle\" font-size=\"13\">throughput, vectors per second "
         "(log scale)</text>\n";

  // N = 256, where the goals are stated.
  svg += line(x_of(256), kTop, x_of(256), kTop + kPlotH,
              "stroke=\"#bbb\" stroke-width=\"6\" opacity=\"0.35\"");
  svg +=
      text(x_of(256) + 5, kTop + kPlotH - 6, "N = 256 (goals)", "font-size=\"10\" fill=\"#777\"");

  // Crossovers.
  struct Marker {
    const char* sandwich;
    const char* matrix;
    const char* what;
    const char* color;
  };
  const Marker markers[] = {
      {"BM_RotateVectorPerVector", "BM_QuatToMatrixOnceThenRotate", "matrix once ≥ rotate_vector",
       "#d62728"},
      {"BM_RotateVectorFastPerVector", "BM_QuatToMatrixOnceThenRotate",
       "matrix once ≥ rotate_vector_fast", "#ff7f0e"},
      {"BM_RotateVectorsSoaSandwich", "BM_RotateVectorsSoaMatrix", "batch: kMatrix ≥ kSandwich",
       "#1f77b4"},
  };
  // In the plot, a dashed line and a short tag "N = 12" at its top (drawn over
  // the series, with a white halo, so that no line crosses the text); the
  // sentence goes in the legend panel, where nothing is drawn.
  std::string marker_tags;
  std::vector<std::pair<const Marker*, std::optional<std::int64_t>>> found;
  constexpr const char* kHalo = "stroke=\"white\" stroke-width=\"4\" paint-order=\"stroke\" ";
  int marker_row = 0;
  for (const Marker& m : markers) {
    const Series s = series(run, m.sandwich), mat = series(run, m.matrix);
    if (s.points.empty() || mat.points.empty()) continue;
    const auto n = crossover(s, mat);
    found.emplace_back(&m, n);
    if (!n) continue;
    const double x = x_of(*n);
    svg += line(
        x, kTop, x, kTop + kPlotH,
        (std::string("stroke=\"") + m.color + "\" stroke-width=\"1.5\" stroke-dasharray=\"5 4\"")
            .c_str());
    marker_tags +=
        text(x + 4, kTop + 14 + 14 * marker_row++, "N = " + std::to_string(*n),
             (std::string(kHalo) + "font-size=\"11\" font-weight=\"bold\" fill=\"" + m.color + "\"")
                 .c_str());
  }

  // The series.
  for (const auto& [style, s] : plotted) {
    std::string points;
    for (const auto& [n, v] : s.points) points += num(x_of(n)) + "," + num(y_of(v)) + " ";
    svg += std::string("<polyline fill=\"none\" stroke=\"") + style->color + "\" stroke-width=\"" +
           num(style->width) + "\"" +
           (style->dash[0] ? std::string(" stroke-dasharray=\"") + style->dash + "\""
                           : std::string()) +
           " points=\"" + points + "\"/>\n";
    for (const auto& [n, v] : s.points) {
      svg += "<circle cx=\"" + num(x_of(n)) + "\" cy=\"" + num(y_of(v)) + "\" r=\"2.2\" fill=\"" +
             style->color + "\"/>\n";
    }
  }

  svg += marker_tags;

  // Legend, in the order of the speed at N = 256 (fastest first), so it reads
  // like the plot's right-hand side.
  std::vector<std::pair<double, const Style*>> order;
  for (const auto& [style, s] : plotted) order.emplace_back(s.at(256).value_or(0.0), style);
  std::sort(order.begin(), order.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  const double lx = kLeft + kPlotW + 18;
  double ly = kTop + 8;
  svg += text(lx, ly, "path (at N = 256)", "font-weight=\"bold\"");
  for (const auto& [v, style] : order) {
    ly += 22;
    svg += std::string("<line x1=\"") + num(lx) + "\" y1=\"" + num(ly - 4) + "\" x2=\"" +
           num(lx + 28) + "\" y2=\"" + num(ly - 4) + "\" stroke=\"" + style->color +
           "\" stroke-width=\"" + num(style->width) + "\"" +
           (style->dash[0] ? std::string(" stroke-dasharray=\"") + style->dash + "\""
                           : std::string()) +
           "/>\n";
    svg += text(lx + 34, ly, style->label);
    svg += text(lx + 34, ly + 12, v > 0 ? rate_label(v, 3) + " vectors/s" : "",
                "font-size=\"10\" fill=\"#666\"");
    ly += 8;
  }
  // The crossovers, in words.
  ly += 30;
  svg += text(lx, ly, "crossover (dashed lines)", "font-weight=\"bold\"");
  for (const auto& [m, n] : found) {
    ly += 17;
    svg +=
        text(lx, ly,
             std::string(m->what) + (n ? " from N = " + std::to_string(*n) : ": never in 1..65536"),
             (std::string("font-size=\"11\" fill=\"") + m->color + "\"").c_str());
  }
  svg += text(lx, ly + 17, "(ahead at that N and the next two)", "font-size=\"10\" fill=\"#666\"");
  svg += "</svg>\n";
  return svg;
}

}  // namespace transforms::bench
