#include "picture.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <numbers>
#include <string_view>
#include <vector>

#include "transforms_svg/svg.h"

namespace transforms::demo {
namespace {

using svg::fill;
using svg::fixed;
using svg::stroke;
// A point in pixels (x right, y down).
using Px = svg::Point;

// --- layout (pixels) -------------------------------------------------------
constexpr double kWidth = 900.0;
constexpr double kHeight = 700.0;
constexpr double kPlotLeft = 78.0;  // the plot of the table, left part
constexpr double kPlotTop = 74.0;
constexpr double kPlotRight = 600.0;
constexpr double kPlotBottom = 622.0;
constexpr double kPanelLeft = 628.0;  // legend and numbers, right part

// --- scene drawing (metres) --------------------------------------------------
constexpr double kAxisLength = 0.1;  // the chapter's arrows: basis * 0.1
constexpr double kGridStep = 0.05;
// At most this many grid lines per axis: the scene is bounded by the flags
// (kMaxTableMetres, ~420 lines at its limit); a view wider than that (a caller
// that does not check) gets no grid, not a picture whose size grows with it.
constexpr double kMaxGridLines = 2000;
constexpr double kMarginMetres = 0.045;  // room around the drawn points for labels
// An axis whose projection onto the table is shorter than this fraction of its
// length is pointing (nearly) along z: drawn end-on as a circle.
constexpr double kEndOnFraction = 0.2;
// Between end-on and this fraction, the axis is visibly tilted out of the
// table: drawn dashed and foreshortened, and labelled as tilted. (1 - 1e-9
// leaves ordinary rounding in an in-plane axis undashed.)
constexpr double kInPlaneFraction = 1.0 - 1e-9;

// Rough advance of one character of the 12-13 px labels, for keeping them
// inside the plot (DejaVu Sans averages ~0.55 em).
constexpr double kCharWidth = 7.2;

constexpr std::string_view kColorX = "#e54c40";       // the chapter's [229, 76, 64]
constexpr std::string_view kColorY = "#4cb24c";       // [76, 178, 76]
constexpr std::string_view kColorZ = "#4c66e5";       // [76, 102, 229]
constexpr std::string_view kColorPusher = "#4073d9";  // [64, 115, 217]
constexpr std::string_view kColorArc = "#8e44ad";
constexpr std::string_view kColorBug = "#e67e00";
constexpr std::string_view kColorText = "#222222";
constexpr std::string_view kColorMuted = "#666666";
constexpr std::string_view kColorGrid = "#e4e4e4";

// "1.39e-17": for residues near machine epsilon.
std::string sci(double value) {
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::scientific, 2);
  return std::string(buffer, result.ptr);
}

std::string xyz(const Vec3& v) {
  return "(" + fixed(v.x, 3) + ", " + fixed(v.y, 3) + ", " + fixed(v.z, 3) + ")";
}

// World metres -> pixels: uniform scale, y flipped (world y points up).
class View {
 public:
  View(double min_x, double max_x, double min_y, double max_y) {
    const double plot_w = kPlotRight - kPlotLeft, plot_h = kPlotBottom - kPlotTop;
    px_per_m_ = std::min(plot_w / (max_x - min_x), plot_h / (max_y - min_y));
    // Centre the content; the window is then the whole plot area.
    const double cx = 0.5 * (min_x + max_x), cy = 0.5 * (min_y + max_y);
    min_x_ = cx - 0.5 * plot_w / px_per_m_;
    max_x_ = cx + 0.5 * plot_w / px_per_m_;
    min_y_ = cy - 0.5 * plot_h / px_per_m_;
    max_y_ = cy + 0.5 * plot_h / px_per_m_;
  }
  Px operator()(const Vec3& p) const {
    return Px{kPlotLeft + (p.x - min_x_) * px_per_m_, kPlotBottom - (p.y - min_y_) * px_per_m_};
  }
  double px_per_m() const { return px_per_m_; }
  double min_x() const { return min_x_; }
  double max_x() const { return max_x_; }
  double min_y() const { return min_y_; }
  double max_y() const { return max_y_; }

 private:
  double px_per_m_ = 1.0;
  double min_x_ = 0.0, max_x_ = 1.0, min_y_ = 0.0, max_y_ = 1.0;
};

// Where place_label puts a label: its baseline point and anchor.
struct LabelSpot {
  Px at;
  const char* anchor;
  double left;  // estimated extent of the text
  double right;
};

LabelSpot label_spot(Px from, Px dir, double distance, std::size_t chars) {
  const Px p{from.x + distance * dir.x, from.y + distance * dir.y + 4.0 + 5.0 * dir.y};
  const double width = kCharWidth * static_cast<double>(chars);
  if (dir.x > 0.3) return LabelSpot{p, "start", p.x, p.x + width};
  if (dir.x < -0.3) return LabelSpot{p, "end", p.x - width, p.x};
  return LabelSpot{p, "middle", p.x - 0.5 * width, p.x + 0.5 * width};
}

// Whether two labels' estimated boxes (text height ~13 px) overlap.
bool overlap(const LabelSpot& a, const LabelSpot& b) {
  constexpr double kTextHeight = 13.0;
  return a.left < b.right && b.left < a.right && std::abs(a.at.y - b.at.y) < kTextHeight;
}

bool inside_plot(const LabelSpot& spot) {
  return spot.left >= kPlotLeft + 2.0 && spot.right <= kPlotRight - 2.0 &&
         spot.at.y >= kPlotTop + 14.0 && spot.at.y <= kPlotBottom - 4.0;
}

// A text label `distance` px from `from` in the unit direction `dir` (pixel
// space), anchored so that the text grows away from `from`.
void place_label(svg::Document& svg, Px from, Px dir, double distance, std::string_view content,
                 const std::string& attributes) {
  const LabelSpot spot = label_spot(from, dir, distance, content.size());
  svg.text(spot.at, content, attributes + " text-anchor=\"" + spot.anchor + "\"");
}

// The arrows of one frame as drawn: which directions they point in (pixel
// space, unit length) and the labels of axes seen end-on (text, colour).
struct DrawnAxes {
  std::vector<Px> arrow_directions;
  std::vector<std::pair<std::string, std::string_view>> end_on_labels;
};

// An axis along +z or -z, seen end-on: the usual "out of the page" dot, or
// "into the page" cross, in a circle at the origin.
void draw_end_on_axis(svg::Document& svg, Px o, const std::string& element_id,
                      std::string_view color, bool out_of_page) {
  svg.circle(o, 9.0,
             "id=\"" + element_id + "\" class=\"end-on\" fill=\"none\" " + stroke(color, 2.0));
  if (out_of_page) {
    svg.circle(o, 2.6, fill(color));
  } else {
    svg.line(Px{o.x - 6.0, o.y - 6.0}, Px{o.x + 6.0, o.y + 6.0}, stroke(color, 2.0));
    svg.line(Px{o.x - 6.0, o.y + 6.0}, Px{o.x + 6.0, o.y - 6.0}, stroke(color, 2.0));
  }
}

// A frame's three basis arrows and its origin. Column c of the rotation matrix
// is the frame's axis c in world coordinates; each is drawn 0.1 m long by its
// projection onto the table (see the header for end-on and tilted axes).
DrawnAxes draw_axes(svg::Document& svg, const View& view, const std::string& id,
                    const Quaternion& rotation, const Vec3& origin) {
  const Mat3 r = quat_to_matrix(rotation);
  struct Axis {
    std::string_view name;
    std::string_view color;
    std::string_view marker;
  };
  const std::array<Axis, 3> axes{Axis{"x", kColorX, "head-x"}, Axis{"y", kColorY, "head-y"},
                                 Axis{"z", kColorZ, "head-z"}};
  const Px o = view(origin);
  DrawnAxes drawn;
  for (int c = 0; c < 3; ++c) {
    const Axis& axis = axes[static_cast<std::size_t>(c)];
    const Vec3 a = kAxisLength * r.column(c);
    const std::string element_id = id + "-" + std::string(axis.name);
    const double in_plane = std::hypot(a.x, a.y) / kAxisLength;
    if (in_plane < kEndOnFraction) {
      draw_end_on_axis(svg, o, element_id, axis.color, a.z > 0.0);
      drawn.end_on_labels.emplace_back(
          std::string(axis.name) + (a.z > 0.0 ? " (out of the page)" : " (into the page)"),
          axis.color);
      continue;
    }
    const Px tip = view(origin + Vec3{a.x, a.y, 0.0});
    const bool tilted = in_plane < kInPlaneFraction;
    std::string attributes = "id=\"" + element_id + "\" " + stroke(axis.color, 3.0) +
                             " stroke-linecap=\"round\" marker-end=\"url(#" +
                             std::string(axis.marker) + ")\"";
    if (tilted) attributes += " stroke-dasharray=\"7 4\"";
    svg.line(o, tip, attributes);
    const double d = std::hypot(tip.x - o.x, tip.y - o.y);
    const Px dir{(tip.x - o.x) / d, (tip.y - o.y) / d};
    drawn.arrow_directions.push_back(dir);
    std::string text(axis.name);
    if (tilted) {
      text.append(a.z > 0.0 ? " (tilted out of the page, " : " (tilted into the page, ")
          .append(fixed(100.0 * in_plane, 0))
          .append("% shown)");
    }
    place_label(svg, tip, dir, 10.0, text,
                fill(axis.color) + " font-size=\"13\" font-weight=\"bold\"");
  }
  svg.circle(o, 3.5, "id=\"" + id + "-origin\" " + fill(kColorText));
  return drawn;
}

// The frame's name and its end-on axes' labels, around the origin `o`, in
// the directions farthest from the drawn arrows, so that labels do not sit on
// them.
void place_frame_labels(svg::Document& svg, Px o, const DrawnAxes& drawn, std::string_view label,
                        std::string_view label_color) {
  // Eight candidate directions, best (farthest from every arrow) first; ties
  // keep the fixed order, so the layout is deterministic.
  // On a tie, below the origin comes first (a frame's name reads well there,
  // and the arrows of an unrotated frame point up and right).
  constexpr double kD = 0.70710678118654752;  // cos 45 deg
  constexpr std::array<Px, 8> kDirections{Px{-kD, kD},  Px{0.0, 1.0}, Px{kD, kD},    Px{-1.0, 0.0},
                                          Px{1.0, 0.0}, Px{-kD, -kD}, Px{0.0, -1.0}, Px{kD, -kD}};
  std::array<std::pair<double, Px>, 8> candidates;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    const Px dir = kDirections[k];  // pixel space: y down
    double clearance = 2.0;         // the largest possible 1 - cos
    for (const Px& arrow : drawn.arrow_directions) {
      clearance = std::min(clearance, 1.0 - (dir.x * arrow.x + dir.y * arrow.y));
    }
    candidates[k] = {clearance, dir};
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  // Each label takes the best direction left in which it stays inside the
  // plot and clear of this frame's other labels (or, failing that, the best
  // one left).
  std::array<bool, 8> taken{};
  std::vector<LabelSpot> placed;
  auto place = [&](std::string_view text, const std::string& attributes) {
    std::size_t pick = candidates.size();
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      if (taken[k]) continue;
      if (pick == candidates.size()) pick = k;  // fallback: the best free one
      const LabelSpot spot = label_spot(o, candidates[k].second, 16.0, text.size());
      if (inside_plot(spot) && std::none_of(placed.begin(), placed.end(),
                                            [&](const LabelSpot& p) { return overlap(p, spot); })) {
        pick = k;
        break;
      }
    }
    if (pick == candidates.size()) return;
    taken[pick] = true;
    placed.push_back(label_spot(o, candidates[pick].second, 16.0, text.size()));
    place_label(svg, o, candidates[pick].second, 16.0, text, attributes);
  };
  place(label, fill(label_color) + " font-size=\"13\" font-weight=\"bold\"");
  for (const auto& [text, color] : drawn.end_on_labels) {
    place(text, fill(color) + " font-size=\"12\" font-weight=\"bold\"");
  }
}

// A frame: its arrows, origin and labels.
void draw_frame(svg::Document& svg, const View& view, const std::string& id,
                const Quaternion& rotation, const Vec3& origin, std::string_view label,
                std::string_view label_color) {
  const DrawnAxes drawn = draw_axes(svg, view, id, rotation, origin);
  place_frame_labels(svg, view(origin), drawn, label, label_color);
}

// What a bug corrupts, as the picture marks it.
std::string_view bug_subject(BreakMode mode) {
  switch (mode) {
    case BreakMode::kQuatConvention: return "axis tip";
    case BreakMode::kComposeOrder: return "pusher";
    case BreakMode::kPointVsFrame: return "pusher";
    case BreakMode::kNone: break;
  }
  return "";
}

// --- the parts of the picture, in drawing order --------------------------------

// The window: every drawn point, plus a margin for labels.
View view_of(const PictureInput& in) {
  const Scene& scene = in.scene;
  const Vec3 tee_origin = scene.world_from_tee.translation();
  const Mat3 r_shown = quat_to_matrix(in.tee_rotation_shown);
  std::vector<Vec3> points{Vec3{}, Vec3{kAxisLength, 0, 0}, Vec3{0, kAxisLength, 0}, tee_origin,
                           scene.pusher_world};
  for (int c = 0; c < 3; ++c) points.push_back(tee_origin + kAxisLength * r_shown.column(c));
  points.insert(points.end(), in.arc.begin(), in.arc.end());
  if (in.mode != BreakMode::kNone) {
    points.push_back(in.outcome.correct_world);
    points.push_back(in.outcome.buggy_world);
  }
  double min_x = points[0].x, max_x = min_x, min_y = points[0].y, max_y = min_y;
  for (const Vec3& p : points) {
    min_x = std::min(min_x, p.x);
    max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y);
    max_y = std::max(max_y, p.y);
  }
  return View(min_x - kMarginMetres, max_x + kMarginMetres, min_y - kMarginMetres,
              max_y + kMarginMetres);
}

// The document's opening: size, data-* attributes for tests, title, arrow
// heads, label style and the white background.
void begin_document(svg::Document& svg, const PictureInput& in, const View& view) {
  svg.begin(fixed(kWidth, 0), fixed(kHeight, 0),
            "font-family=\"DejaVu Sans, Liberation Sans, Arial, sans-serif\" data-px-per-m=\"" +
                fixed(view.px_per_m(), 4) + "\" data-break=\"" + std::string(to_string(in.mode)) +
                "\"");
  svg.raw("<title>transforms_demo: the chapter's scene from above, --break " +
          std::string(to_string(in.mode)) + "</title>\n");
  svg.raw("<defs>\n");
  for (const auto& [id, color] :
       {std::pair{"head-x", kColorX}, std::pair{"head-y", kColorY}, std::pair{"head-z", kColorZ},
        std::pair{"head-legend", kColorText}}) {
    svg.raw("<marker id=\"" + std::string(id) +
            "\" viewBox=\"0 0 10 10\" refX=\"8\" refY=\"5\" markerWidth=\"4\" markerHeight=\"4\" "
            "orient=\"auto\"><path d=\"M 0 0 L 10 5 L 0 10 z\" " +
            fill(color) + "/></marker>\n");
  }
  // A white halo under every label keeps it readable where it crosses a line.
  svg.raw(
      "<style>text { paint-order: stroke; stroke: #ffffff; stroke-width: 3px; "
      "stroke-linejoin: round; }</style>\n");
  svg.raw("</defs>\n");
  svg.background("#ffffff");
}

void draw_title(svg::Document& svg, const PictureInput& in) {
  svg.text(Px{kPlotLeft - 50.0, 28.0},
           "ch0.3 transforms: the tee, the pusher and their frames, seen from above",
           fill(kColorText) + " font-size=\"17\" font-weight=\"bold\"");
  svg.text(Px{kPlotLeft - 50.0, 50.0},
           "seed " + std::to_string(in.seed) + " \u00b7 " + std::to_string(in.samples) +
               " samples checked against mju_* \u00b7 --break " + std::string(to_string(in.mode)) +
               " \u00b7 top view: +z points out of the page",
           fill(kColorMuted) + " font-size=\"12.5\"");
}

// The plot area, a grid line every kGridStep metres (the world's axes a
// little darker), labelled in metres.
void draw_grid(svg::Document& svg, const View& view) {
  svg.begin_group("id=\"grid\"");
  svg.rect(Px{kPlotLeft, kPlotTop}, kPlotRight - kPlotLeft, kPlotBottom - kPlotTop,
           "fill=\"#fbfbf8\" " + stroke("#bbbbbb", 1.0));
  const double lines_x = (view.max_x() - view.min_x()) / kGridStep;
  const double lines_y = (view.max_y() - view.min_y()) / kGridStep;
  if (!(lines_x <= kMaxGridLines && lines_y <= kMaxGridLines &&
        std::fabs(view.min_x()) + std::fabs(view.max_x()) <= kMaxGridLines * kGridStep &&
        std::fabs(view.min_y()) + std::fabs(view.max_y()) <= kMaxGridLines * kGridStep)) {
    svg.end_group();
    return;
  }
  // (The 1e-9 keeps a grid line that lies on the window's edge up to rounding.)
  const long first_x = static_cast<long>(std::ceil(view.min_x() / kGridStep - 1e-9));
  const long last_x = static_cast<long>(std::floor(view.max_x() / kGridStep + 1e-9));
  for (long i = first_x; i <= last_x; ++i) {
    const double x = static_cast<double>(i) * kGridStep;
    const Px bottom = view(Vec3{x, view.min_y(), 0.0}), top = view(Vec3{x, view.max_y(), 0.0});
    svg.line(bottom, top, stroke(i == 0 ? "#c8c8c8" : kColorGrid, 1.0));
    svg.text(Px{bottom.x, kPlotBottom + 16.0}, fixed(x, 2),
             fill(kColorMuted) + " font-size=\"11\" text-anchor=\"middle\"");
  }
  const long first_y = static_cast<long>(std::ceil(view.min_y() / kGridStep - 1e-9));
  const long last_y = static_cast<long>(std::floor(view.max_y() / kGridStep + 1e-9));
  for (long i = first_y; i <= last_y; ++i) {
    const double y = static_cast<double>(i) * kGridStep;
    const Px left = view(Vec3{view.min_x(), y, 0.0}), right = view(Vec3{view.max_x(), y, 0.0});
    svg.line(left, right, stroke(i == 0 ? "#c8c8c8" : kColorGrid, 1.0));
    svg.text(Px{kPlotLeft - 6.0, left.y + 4.0}, fixed(y, 2),
             fill(kColorMuted) + " font-size=\"11\" text-anchor=\"end\"");
  }
  svg.text(Px{0.5 * (kPlotLeft + kPlotRight), kPlotBottom + 36.0}, "world x (m)",
           fill(kColorText) + " font-size=\"13\" text-anchor=\"middle\"");
  svg.text(Px{kPlotLeft - 50.0, 0.5 * (kPlotTop + kPlotBottom)}, "world y (m)",
           fill(kColorText) + " font-size=\"13\" text-anchor=\"middle\" transform=\"rotate(-90 " +
               fixed(kPlotLeft - 50.0, 2) + " " + fixed(0.5 * (kPlotTop + kPlotBottom), 2) + ")\"");
  svg.end_group();
}

// The pusher's tee-frame coordinates, measured along the tee's true x and y.
void draw_pusher_in_tee(svg::Document& svg, const View& view, const PictureInput& in) {
  const Vec3 tee_origin = in.scene.world_from_tee.translation();
  const Mat3 r_true = quat_to_matrix(in.scene.world_from_tee.rotation());
  const Vec3 along_x = tee_origin + in.pusher.pusher_tee.x * r_true.column(0);
  svg.begin_group("id=\"pusher-in-tee\" fill=\"none\" stroke=\"" + std::string(kColorPusher) +
                  "\" stroke-width=\"1.2\" stroke-dasharray=\"2 3\"");
  svg.line(view(tee_origin), view(along_x), "");
  svg.line(view(along_x), view(in.scene.pusher_world), "");
  svg.end_group();
}

// The "watch compositions" arc: the long-axis tip after each composition,
// joined, with its first and last steps labelled.
void draw_arc(svg::Document& svg, const View& view, const PictureInput& in) {
  svg.begin_group("id=\"arc\"");
  std::vector<Px> tips;
  for (const Vec3& tip : in.arc) tips.push_back(view(tip));
  svg.polyline(tips, "fill=\"none\" " + stroke(kColorArc, 1.2) + " stroke-opacity=\"0.5\"");
  for (std::size_t k = 0; k < tips.size(); ++k) {
    // Fading in with k, so the direction of travel reads at a glance.
    const double opacity =
        0.35 + 0.65 * static_cast<double>(k) / static_cast<double>(tips.size() - 1);
    svg.circle(tips[k], k == 0 ? 5.0 : 3.6,
               "class=\"arc-tip\" data-step=\"" + std::to_string(k) + "\" " + fill(kColorArc) +
                   " fill-opacity=\"" + fixed(opacity, 2) + "\"");
  }
  const Px centre = view(in.scene.world_from_tee.translation());
  const Px first = tips.front();
  const double dx = first.x - centre.x, dy = first.y - centre.y, d = std::hypot(dx, dy);
  svg.text(Px{first.x + 12.0 * dx / d + 2.0, first.y + 12.0 * dy / d - 2.0}, "step 0",
           fill(kColorArc) + " font-size=\"11\"");
  const Px last = tips.back();
  const double ex = last.x - centre.x, ey = last.y - centre.y, e = std::hypot(ex, ey);
  svg.text(Px{last.x + 12.0 * ex / e - 8.0, last.y + 12.0 * ey / e + 6.0},
           "step " + std::to_string(tips.size() - 1), fill(kColorArc) + " font-size=\"11\"");
  svg.end_group();
}

// The world frame, and the tee frame as the picture shows it (reindexed under
// --break quat-convention).
void draw_frames(svg::Document& svg, const View& view, const PictureInput& in) {
  svg.begin_group("id=\"world-frame\"");
  draw_frame(svg, view, "world", Quaternion::identity(), Vec3{}, "world", kColorText);
  svg.end_group();
  const Quaternion& shown = in.tee_rotation_shown;
  svg.begin_group("id=\"tee-frame\" data-rotation-wxyz=\"" + fixed(shown.w, 6) + " " +
                  fixed(shown.x, 6) + " " + fixed(shown.y, 6) + " " + fixed(shown.z, 6) + "\"");
  const bool tee_wrong = in.mode == BreakMode::kQuatConvention;
  draw_frame(svg, view, "tee", shown, in.scene.world_from_tee.translation(),
             tee_wrong ? "tee (arrows wrong)" : "tee", tee_wrong ? kColorBug : kColorText);
  svg.end_group();
}

// The pusher's dot, with three lines above it: its tee-frame and world
// coordinates, centred on it but kept inside the plot.
void draw_pusher(svg::Document& svg, const View& view, const PictureInput& in) {
  const Px pusher = view(in.scene.pusher_world);
  svg.begin_group("id=\"pusher-group\"");
  svg.circle(pusher, 8.0,
             "id=\"pusher\" " + fill(kColorPusher) + " stroke=\"#ffffff\" stroke-width=\"1.5\"");
  const std::string tee_line = xyz(in.pusher.pusher_tee) + " m";
  const std::string world_line = "world " + xyz(in.scene.pusher_world) + " m";
  const double half_width = 0.5 * kCharWidth * static_cast<double>(world_line.size());
  const double cx =
      std::clamp(pusher.x, kPlotLeft + half_width + 4.0, kPlotRight - half_width - 4.0);
  svg.text(Px{cx, pusher.y - 46.0}, "pusher, in the tee's frame:",
           fill(kColorPusher) + " font-size=\"12\" text-anchor=\"middle\"");
  svg.text(Px{cx, pusher.y - 30.0}, tee_line,
           "id=\"pusher-label\" " + fill(kColorPusher) +
               " font-size=\"13\" font-weight=\"bold\" text-anchor=\"middle\"");
  svg.text(Px{cx, pusher.y - 15.0}, world_line,
           fill(kColorMuted) + " font-size=\"11\" text-anchor=\"middle\"");
  svg.end_group();
}

// Under --break: where the bug puts the corrupted quantity, joined to where
// it belongs, with the size of the error.
void draw_bug(svg::Document& svg, const View& view, const PictureInput& in) {
  const Px good = view(in.outcome.correct_world), bad = view(in.outcome.buggy_world);
  svg.begin_group("id=\"bug\"");
  svg.line(good, bad, stroke(kColorBug, 1.6) + " stroke-dasharray=\"5 3\"");
  svg.circle(bad, 7.0, "id=\"bug-marker\" fill=\"none\" " + stroke(kColorBug, 2.5));
  // A short label beyond the marker, away from the correct point; turned
  // a quarter (then a half) if that would leave the plot.
  const std::string label = "bug: " + fixed(in.outcome.max_error, 4) + " m";
  // (The floor only keeps a bug that moves nothing from dividing by zero.)
  const double d = std::max(std::hypot(bad.x - good.x, bad.y - good.y), 1e-9);
  const Px away{(bad.x - good.x) / d, (bad.y - good.y) / d};
  for (const Px dir : {away, Px{away.y, -away.x}, Px{-away.y, away.x}, Px{-away.x, -away.y}}) {
    if (!inside_plot(label_spot(bad, dir, 16.0, label.size()))) continue;
    place_label(svg, bad, dir, 16.0, label,
                "id=\"bug-label\" " + fill(kColorBug) + " font-size=\"12\" font-weight=\"bold\"");
    break;
  }
  svg.end_group();
}

// The legend panel right of the plot, written top to bottom: each entry
// moves `y` down by its height.
class Legend {
 public:
  explicit Legend(svg::Document& svg) : svg_(svg) {}

  void heading(std::string_view text) {
    svg_.text(Px{kX, y_}, text, "font-weight=\"bold\" font-size=\"13\"");
    y_ += 20.0;
  }
  void arrow(std::string_view color, std::string_view marker, std::string_view label, bool dashed) {
    svg_.line(Px{kX, y_}, Px{kX + 24.0, y_},
              stroke(color, 3.0) + " marker-end=\"url(#" + std::string(marker) + ")\"" +
                  (dashed ? " stroke-dasharray=\"7 4\"" : ""));
    svg_.text(Px{kTextX, y_ + 4.0}, label, "");
    y_ += 20.0;
  }
  // A symbol drawn by `draw` at the entry's symbol point, then one or two
  // lines of text beside it.
  template <typename Draw>
  void entry(Draw draw, std::string_view first, std::string_view second = "") {
    draw(Px{kX + 10.0, y_});
    svg_.text(Px{kTextX, y_ + 4.0}, first, "");
    if (second.empty()) {
      y_ += 20.0;
      return;
    }
    svg_.text(Px{kTextX, y_ + 18.0}, second, "");
    y_ += 36.0;
  }
  // One line of the numbers block.
  void line(const std::string& text, std::string_view attributes = "") {
    svg_.text(Px{kX, y_}, text, "font-size=\"11.5\" " + std::string(attributes));
    y_ += 17.0;
  }
  void skip(double pixels) { y_ += pixels; }
  double y() const { return y_; }

  static constexpr double kX = kPanelLeft;             // symbols and headings
  static constexpr double kTextX = kPanelLeft + 34.0;  // text beside a symbol

 private:
  svg::Document& svg_;
  double y_ = kPlotTop + 8.0;
};

// What each mark in the plot means.
void legend_symbols(svg::Document& svg, Legend& legend, BreakMode mode) {
  legend.heading("Frames (arrows 0.1 m long)");
  legend.arrow(kColorX, "head-x", "x axis", false);
  legend.arrow(kColorY, "head-y", "y axis", false);
  legend.entry(
      [&](Px at) {
        svg.circle(at, 7.0, "fill=\"none\" " + stroke(kColorZ, 2.0));
        svg.circle(at, 2.2, fill(kColorZ));
      },
      "z axis, seen end-on (out of page)");
  legend.arrow(kColorMuted, "head-legend", "axis tilted off the table plane,", true);
  svg.text(Px{Legend::kTextX, legend.y() - 4.0}, "drawn as its projection", "");
  legend.skip(22.0);
  legend.heading("Objects");
  legend.entry([&](Px at) { svg.circle(at, 6.0, fill(kColorPusher)); },
               "pusher (fixed in the world)");
  legend.entry(
      [&](Px at) {
        svg.line(Px{at.x - 10.0, at.y}, Px{at.x + 14.0, at.y},
                 stroke(kColorPusher, 1.2) + " stroke-dasharray=\"2 3\"");
      },
      "its tee-frame coordinates,", "measured along the tee's x, then y");
  legend.entry([&](Px at) { svg.circle(at, 4.0, fill(kColorArc)); },
               "long-axis tip (0.06 m) after k", "compositions of +15\u00b0 yaw, k = 0..23");
  if (mode != BreakMode::kNone) {
    legend.entry([&](Px at) { svg.circle(at, 6.0, "fill=\"none\" " + stroke(kColorBug, 2.5)); },
                 "where the bug puts the " + std::string(bug_subject(mode)) + ";",
                 "dashed: to where it belongs");
  }
  legend.skip(8.0);
}

// The scene's numbers, and what the run found.
void legend_numbers(Legend& legend, const PictureInput& in) {
  legend.heading("Numbers (metres)");
  legend.line("tee: yaw " + fixed(in.scene.tee_yaw, 3) + " rad at " +
              xyz(in.scene.world_from_tee.translation()));
  legend.line("pusher, world: " + xyz(in.scene.pusher_world));
  legend.line("pusher, tee: " + xyz(in.pusher.pusher_tee));
  legend.line("recovered world: " + xyz(in.pusher.pusher_recovered_world));
  legend.skip(6.0);
  if (in.mode == BreakMode::kNone) {
    legend.line("--break none: the convention check");
    legend.line("agrees with MuJoCo to " + sci(in.outcome.max_error) + " m");
    return;
  }
  const std::string bug_fill = "fill=\"" + std::string(kColorBug) + "\"";
  legend.line("--break " + std::string(to_string(in.mode)) + ":",
              bug_fill + " font-weight=\"bold\"");
  legend.line(fixed(in.outcome.max_error, 4) + " m of error, no error message", bug_fill);
  if (in.mode == BreakMode::kQuatConvention) {
    legend.line("the tee's [w,x,y,z] handed over as", bug_fill);
    legend.line("[x,y,z,w]; its arrows are drawn so.", bug_fill);
    legend.line("The arc and the pusher use the", bug_fill);
    legend.line("correct pose.", bug_fill);
  } else if (in.mode == BreakMode::kComposeOrder) {
    legend.line("tee_from_pusher.compose(world_from_tee)", bug_fill);
    legend.line("instead of", bug_fill);
    legend.line("world_from_tee.compose(tee_from_pusher)", bug_fill);
  } else {
    legend.line("world_from_tee.transform_point(pusher)", bug_fill);
    legend.line("instead of its inverse: the marker is", bug_fill);
    legend.line("where those tee coordinates point", bug_fill);
  }
}

// A bar one grid step long at the bottom of the legend panel.
void draw_scale_bar(svg::Document& svg, const View& view) {
  const double x = Legend::kX, y = kPlotBottom - 8.0;
  const double bar = kGridStep * view.px_per_m();
  svg.line(Px{x, y}, Px{x + bar, y}, stroke(kColorText, 2.0));
  svg.line(Px{x, y - 5.0}, Px{x, y + 5.0}, stroke(kColorText, 2.0));
  svg.line(Px{x + bar, y - 5.0}, Px{x + bar, y + 5.0}, stroke(kColorText, 2.0));
  svg.text(Px{x + bar + 8.0, y + 4.0}, fixed(kGridStep, 2) + " m (grid step)", "");
}

void draw_legend(svg::Document& svg, const View& view, const PictureInput& in) {
  svg.begin_group("id=\"legend\" font-size=\"12\" fill=\"" + std::string(kColorText) + "\"");
  Legend legend(svg);
  legend_symbols(svg, legend, in.mode);
  legend_numbers(legend, in);
  draw_scale_bar(svg, view);
  svg.end_group();
}

}  // namespace

std::string render_svg(const PictureInput& in) {
  const View view = view_of(in);
  svg::Document svg(2);
  begin_document(svg, in, view);
  draw_title(svg, in);
  draw_grid(svg, view);
  draw_pusher_in_tee(svg, view, in);
  draw_arc(svg, view, in);
  draw_frames(svg, view, in);
  draw_pusher(svg, view, in);
  if (in.mode != BreakMode::kNone) draw_bug(svg, view, in);
  draw_legend(svg, view, in);
  svg.end();
  return svg.str();
}

}  // namespace transforms::demo
