// The SVG plot: throughput against N, both axes logarithmic, one line per path,
// the crossovers drawn as labelled vertical lines. Plain SVG 1.1 text, so any
// browser renders it and a diff shows what changed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "report.h"
#include "transforms_svg/svg.h"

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
    {"BM_PlainSoaLoopNative", "plain SoA loop, -march=native", "#bcbd22", "1 3", 2.6},
    {"BM_RotateVectorsAos", "rotate_vectors, Vec3 array (ours)", "#2ca02c", "", 2.2},
    {"BM_RotateVectorsSoa", "rotate_vectors, SoA (ours, batch)", "#1f77b4", "", 3.0},
};

using svg::Point;

// Every coordinate of the plot is written with one decimal.
constexpr int kDecimals = 1;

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

// A series the run measured, with the style it is drawn in.
struct Plotted {
  const Style* style;
  Series series;
};

std::vector<Plotted> plotted_series(const BenchmarkRun& run) {
  std::vector<Plotted> plotted;
  for (const Style& style : kStyles) {
    Series s = series(run, style.name);
    if (!s.points.empty()) plotted.push_back(Plotted{&style, std::move(s)});
  }
  return plotted;
}

// The y axis: log10 of items per second over the 1-2-5 steps around every
// plotted value, with headroom above the fastest point for the crossover tags.
class YScale {
 public:
  explicit YScale(const std::vector<Plotted>& plotted) {
    double lo = 1e300, hi = 0;
    for (const Plotted& p : plotted) {
      for (const auto& [n, v] : p.series.points) {
        static_cast<void>(n);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    if (plotted.empty()) lo = 1e6, hi = 1e9;
    lo_ = std::log10(step_below(lo));
    hi_ = std::log10(step_above(1.3 * hi));
  }
  double operator()(double v) const {
    return kTop + kPlotH * (1.0 - (std::log10(v) - lo_) / (hi_ - lo_));
  }
  double lo() const { return lo_; }
  double hi() const { return hi_; }

 private:
  double lo_ = 0.0, hi_ = 1.0;
};

// The title and the two lines saying where and how the run was measured.
void draw_heading(svg::Document& svg, const BenchmarkRun& run, const std::string& label) {
  svg.text(Point{kLeft, 28}, "One rotation applied to N vectors: throughput (" + label + " build)",
           "font-size=\"17\" font-weight=\"bold\"");
  svg.text(Point{kLeft, 48},
           context(run, "cpu_model") + ", " + context(run, "num_cpus") + " CPUs (" +
               context(run, "host_name") + "), " + context(run, "date") + "; median of " +
               std::to_string(run.repetitions) +
               (run.repetitions == 1 ? " repetition" : " repetitions") +
               "; load average at start " + context(run, "load_avg"),
           "font-size=\"11\" fill=\"#555\"");
  svg.text(Point{kLeft, 63},
           "flags: " + context(run, "transforms_cxx_flags") +
               "; batch kernel (chosen at run time): " + context(run, "batch_kernel") +
               "; higher is better",
           "font-size=\"11\" fill=\"#555\"");
}

// Grid, ticks, the plot's frame and the axis titles. x: every power of two,
// labelled every second one; y: 1, 2, 5 per decade, within the range.
void draw_axes(svg::Document& svg, const YScale& y_of) {
  for (int k = 0; k <= kMaxLog2N; ++k) {
    const double x = x_of(std::int64_t{1} << k);
    svg.line(Point{x, kTop}, Point{x, kTop + kPlotH},
             k % 2 == 0 ? "stroke=\"#ddd\"" : "stroke=\"#f0f0f0\"");
    if (k % 2 == 0) {
      svg.text(Point{x, kTop + kPlotH + 18}, std::to_string(std::int64_t{1} << k),
               "text-anchor=\"middle\"");
    }
  }
  // (The 1e-9 keeps a step that lies on the range's end up to rounding.)
  for (double d = std::floor(y_of.lo()); d <= y_of.hi(); d += 1) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, d);
      if (std::log10(v) < y_of.lo() - 1e-9) continue;
      if (std::log10(v) > y_of.hi() + 1e-9) break;
      const double y = y_of(v);
      svg.line(Point{kLeft, y}, Point{kLeft + kPlotW, y},
               m == 1.0 ? "stroke=\"#ccc\"" : "stroke=\"#eee\"");
      svg.text(Point{kLeft - 6, y + 4}, rate_label(v), "text-anchor=\"end\"");
    }
  }
  svg.rect(Point{kLeft, kTop}, kPlotW, kPlotH, "fill=\"none\" stroke=\"#333\"");
  svg.text(Point{kLeft + kPlotW / 2, kHeight - 22},
           "N, vectors rotated by one quaternion (log scale)",
           "text-anchor=\"middle\" font-size=\"13\"");
  svg.raw("<text transform=\"translate(20," + svg.number(kTop + kPlotH / 2) +
          ") rotate(-90)\" text-anchor=\"middle\" font-size=\"13\">throughput, vectors per second "
          "(log scale)</text>\n");
}

// N = 256, where the goals are stated: a wide pale band.
void draw_goal_band(svg::Document& svg) {
  svg.line(Point{x_of(256), kTop}, Point{x_of(256), kTop + kPlotH},
           "stroke=\"#bbb\" stroke-width=\"6\" opacity=\"0.35\"");
  svg.text(Point{x_of(256) + 5, kTop + kPlotH - 6}, "N = 256 (goals)",
           "font-size=\"10\" fill=\"#777\"");
}

// A crossover the plot marks: where the matrix path catches up.
struct Marker {
  const char* sandwich;
  const char* matrix;
  const char* what;
  const char* color;
};

constexpr Marker kMarkers[] = {
    {"BM_RotateVectorPerVector", "BM_QuatToMatrixOnceThenRotate", "matrix once ≥ rotate_vector",
     "#d62728"},
    {"BM_RotateVectorFastPerVector", "BM_QuatToMatrixOnceThenRotate",
     "matrix once ≥ rotate_vector_fast", "#ff7f0e"},
    {"BM_RotateVectorsSoaSandwich", "BM_RotateVectorsSoaMatrix", "batch: kMatrix ≥ kSandwich",
     "#1f77b4"},
};

// A marker whose two series the run measured, and its crossover (if any).
struct Crossing {
  const Marker* marker;
  std::optional<std::int64_t> n;
};

std::vector<Crossing> crossings(const BenchmarkRun& run) {
  std::vector<Crossing> found;
  for (const Marker& m : kMarkers) {
    const Series s = series(run, m.sandwich), mat = series(run, m.matrix);
    if (s.points.empty() || mat.points.empty()) continue;
    found.push_back(Crossing{&m, crossover(s, mat)});
  }
  return found;
}

// In the plot, a dashed line at each crossover (drawn under the series) ...
void draw_crossover_lines(svg::Document& svg, const std::vector<Crossing>& found) {
  for (const Crossing& c : found) {
    if (!c.n) continue;
    const double x = x_of(*c.n);
    svg.line(Point{x, kTop}, Point{x, kTop + kPlotH},
             std::string("stroke=\"") + c.marker->color +
                 "\" stroke-width=\"1.5\" stroke-dasharray=\"5 4\"");
  }
}

// ... and a short tag "N = 12" at its top, drawn over the series with a white
// halo, so that no line crosses the text; the sentence goes in the legend.
void draw_crossover_tags(svg::Document& svg, const std::vector<Crossing>& found) {
  constexpr const char* kHalo = "stroke=\"white\" stroke-width=\"4\" paint-order=\"stroke\" ";
  int row = 0;
  for (const Crossing& c : found) {
    if (!c.n) continue;
    svg.text(Point{x_of(*c.n) + 4, kTop + 14 + 14 * row++}, "N = " + std::to_string(*c.n),
             std::string(kHalo) + "font-size=\"11\" font-weight=\"bold\" fill=\"" +
                 c.marker->color + "\"");
  }
}

// A series' stroke: colour, width and dashes.
std::string series_stroke(const Style& style) {
  return std::string("stroke=\"") + style.color + "\" stroke-width=\"" +
         svg::fixed(style.width, kDecimals) + "\"" +
         (style.dash[0] ? std::string(" stroke-dasharray=\"") + style.dash + "\"" : std::string());
}

void draw_series(svg::Document& svg, const std::vector<Plotted>& plotted, const YScale& y_of) {
  for (const Plotted& p : plotted) {
    std::vector<Point> points;
    for (const auto& [n, v] : p.series.points) points.push_back(Point{x_of(n), y_of(v)});
    svg.polyline(points, "fill=\"none\" " + series_stroke(*p.style));
    for (const Point& point : points) {
      svg.circle(point, 2.2, std::string("fill=\"") + p.style->color + "\"");
    }
  }
}

// The legend panel: the paths in the order of their speed at N = 256
// (fastest first), so it reads like the plot's right-hand side, then the
// crossovers in words.
void draw_legend(svg::Document& svg, const std::vector<Plotted>& plotted,
                 const std::vector<Crossing>& found, const std::string& kernel) {
  std::vector<std::pair<double, const Style*>> order;
  for (const Plotted& p : plotted) order.emplace_back(p.series.at(256).value_or(0.0), p.style);
  std::sort(order.begin(), order.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  const double lx = kLeft + kPlotW + 18;
  double ly = kTop + 8;
  svg.text(Point{lx, ly}, "path (at N = 256)", "font-weight=\"bold\"");
  for (const auto& [v, style] : order) {
    ly += 22;
    svg.line(Point{lx, ly - 4}, Point{lx + 28, ly - 4}, series_stroke(*style));
    // Our batch paths name the kernel the run-time dispatch chose.
    const bool batch = std::string_view(style->name).rfind("BM_RotateVectors", 0) == 0;
    svg.text(
        Point{lx + 34, ly},
        batch ? std::string(style->label) + " [" + kernel + " kernel]" : std::string(style->label),
        "");
    svg.text(Point{lx + 34, ly + 12}, v > 0 ? rate_label(v, 3) + " vectors/s" : "",
             "font-size=\"10\" fill=\"#666\"");
    ly += 8;
  }
  ly += 30;
  svg.text(Point{lx, ly}, "crossover (dashed lines)", "font-weight=\"bold\"");
  for (const Crossing& c : found) {
    ly += 17;
    svg.text(Point{lx, ly},
             std::string(c.marker->what) +
                 (c.n ? " from N = " + std::to_string(*c.n) : ": never in 1..65536"),
             std::string("font-size=\"11\" fill=\"") + c.marker->color + "\"");
  }
  svg.text(Point{lx, ly + 17}, "(ahead at that N and the next two)",
           "font-size=\"10\" fill=\"#666\"");
}

}  // namespace

std::string svg_plot(const BenchmarkRun& run, const std::string& label) {
  const std::vector<Plotted> plotted = plotted_series(run);
  const YScale y_of(plotted);
  const std::vector<Crossing> found = crossings(run);

  svg::Document svg(kDecimals);
  svg.begin(svg.number(kWidth), svg.number(kHeight),
            "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\"");
  svg.background("white");
  draw_heading(svg, run, label);
  draw_axes(svg, y_of);
  draw_goal_band(svg);
  draw_crossover_lines(svg, found);
  draw_series(svg, plotted, y_of);
  draw_crossover_tags(svg, found);
  draw_legend(svg, plotted, found, context(run, "batch_kernel"));
  svg.end();
  return svg.str();
}

}  // namespace transforms::bench

// --- the roofline plot -------------------------------------------------------------------

namespace transforms::bench {
namespace {

// x: log2 N over the roofline's sweep (2^8 ... 2^22), half an octave of margin.
constexpr double kRoofLog2Lo = 7.5, kRoofLog2Hi = 22.5;

double roof_x(double n) {
  return kLeft + kPlotW * (std::log2(n) - kRoofLog2Lo) / (kRoofLog2Hi - kRoofLog2Lo);
}

struct RoofStyle {
  const char* path;
  const char* color;
};
constexpr RoofStyle kRoofStyles[] = {{"rotate_pairs", "#d62728"}, {"rotate_vectors", "#1f77b4"}};

}  // namespace

std::string svg_roofline(const BenchmarkRun& run, const std::string& label) {
  const std::vector<RooflinePoint> points = roofline(run);
  double lo = 1e300, hi = 0;
  for (const RooflinePoint& p : points) {
    lo = std::min({lo, p.measured, p.memory_limit, p.compute_limit});
    hi = std::max({hi, p.measured, p.memory_limit, p.compute_limit});
  }
  if (points.empty()) lo = 1e8, hi = 1e10;
  const double y_lo = std::log10(step_below(lo)), y_hi = std::log10(step_above(1.2 * hi));
  const auto y_of = [&](double v) {
    return kTop + kPlotH * (1.0 - (std::log10(v) - y_lo) / (y_hi - y_lo));
  };

  svg::Document svg(kDecimals);
  svg.begin(svg.number(kWidth), svg.number(kHeight),
            "font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"12\"");
  svg.background("white");
  svg.text(Point{kLeft, 28}, "Batch paths under the roofline (" + label + " build)",
           "font-size=\"17\" font-weight=\"bold\"");
  svg.text(Point{kLeft, 48},
           context(run, "cpu_model") + ", " + context(run, "date") + "; median of " +
               std::to_string(run.repetitions) + " repetitions; load average at start " +
               context(run, "load_avg") + "; batch kernel " + context(run, "batch_kernel"),
           "font-size=\"11\" fill=\"#555\"");
  svg.text(Point{kLeft, 63},
           "solid: measured; dashed: compute limit (peak of the dispatched width); dotted: "
           "memory limit (triad at the same footprint)",
           "font-size=\"11\" fill=\"#555\"");
  for (int k = 8; k <= 22; ++k) {
    const double x = roof_x(std::pow(2.0, k));
    svg.line(Point{x, kTop}, Point{x, kTop + kPlotH},
             k % 2 == 0 ? "stroke=\"#ddd\"" : "stroke=\"#f0f0f0\"");
    if (k % 2 == 0) {
      svg.text(Point{x, kTop + kPlotH + 18}, std::to_string(std::int64_t{1} << k),
               "text-anchor=\"middle\"");
    }
  }
  for (double d = std::floor(y_lo); d <= y_hi; d += 1) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double v = m * std::pow(10.0, d);
      if (std::log10(v) < y_lo - 1e-9) continue;
      if (std::log10(v) > y_hi + 1e-9) break;
      svg.line(Point{kLeft, y_of(v)}, Point{kLeft + kPlotW, y_of(v)},
               m == 1.0 ? "stroke=\"#ccc\"" : "stroke=\"#eee\"");
      svg.text(Point{kLeft - 6, y_of(v) + 4}, rate_label(v), "text-anchor=\"end\"");
    }
  }
  svg.rect(Point{kLeft, kTop}, kPlotW, kPlotH, "fill=\"none\" stroke=\"#333\"");
  svg.text(Point{kLeft + kPlotW / 2, kHeight - 22}, "N, items per call (log scale)",
           "text-anchor=\"middle\" font-size=\"13\"");
  svg.raw("<text transform=\"translate(20," + svg.number(kTop + kPlotH / 2) +
          ") rotate(-90)\" text-anchor=\"middle\" font-size=\"13\">items per second (pairs or "
          "vectors, log scale)</text>\n");

  double ly = kTop + 8;
  const double lx = kLeft + kPlotW + 18;
  svg.text(Point{lx, ly}, "path", "font-weight=\"bold\"");
  for (const RoofStyle& style : kRoofStyles) {
    std::vector<Point> measured, compute, memory;
    double lowest = 1e300;
    std::int64_t lowest_n = 0;
    for (const RooflinePoint& p : points) {
      if (p.path != style.path) continue;
      const double x = roof_x(static_cast<double>(p.n));
      measured.push_back(Point{x, y_of(p.measured)});
      compute.push_back(Point{x, y_of(p.compute_limit)});
      memory.push_back(Point{x, y_of(p.memory_limit)});
      if (p.fraction() < lowest) lowest = p.fraction(), lowest_n = p.n;
    }
    if (measured.empty()) continue;
    const std::string color = std::string("stroke=\"") + style.color + "\"";
    svg.polyline(compute, "fill=\"none\" " + color + " stroke-width=\"1.5\" stroke-dasharray=\"7 4\"");
    svg.polyline(memory, "fill=\"none\" " + color + " stroke-width=\"1.5\" stroke-dasharray=\"2 3\"");
    svg.polyline(measured, "fill=\"none\" " + color + " stroke-width=\"2.6\"");
    for (const Point& point : measured) {
      svg.circle(point, 2.6, std::string("fill=\"") + style.color + "\"");
    }
    ly += 22;
    svg.line(Point{lx, ly - 4}, Point{lx + 28, ly - 4}, color + " stroke-width=\"2.6\"");
    svg.text(Point{lx + 34, ly}, style.path, "");
    svg.text(Point{lx + 34, ly + 13},
             "lowest: " + svg::fixed(100.0 * lowest, 0) + "% of its limit, N = " +
                 std::to_string(lowest_n),
             "font-size=\"10\" fill=\"#666\"");
    ly += 10;
  }
  svg.end();
  return svg.str();
}

}  // namespace transforms::bench
