// A small SVG 1.1 writer: the document, its shapes and its numbers, written as
// text in the order they are called (later shapes are drawn over earlier
// ones). Shared by the demo's picture (differential/demo/src/picture.cc) and
// the benchmark plot (bench/report/svg_plot.cc).
//
// Coordinates are pixels, y down, as SVG has them. Numbers are written in
// fixed point with a number of decimals chosen per document, locale-
// independent, so the same calls give the same bytes on every machine and a
// diff of two outputs shows what changed. Attributes are passed as text
// (`stroke(...) + " stroke-dasharray=\"5 3\""`); text content is escaped here,
// attribute text is the caller's.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace transforms::svg {

/// A point in pixels (x to the right, y down).
struct Point {
  double x = 0.0;
  double y = 0.0;
};

/// `value` with `decimals` digits after the point, locale-independent; a
/// negative zero ("-0.00") is written as "0.00".
std::string fixed(double value, int decimals);

/// `text` with &, <, > and " replaced by their entities, for element text
/// and attribute values.
std::string escape(std::string_view text);

/// Reads the whole of `path` (bytes, unchanged) into `text`; false if it cannot
/// be opened or read. For the pages that embed a drawn picture or a module
/// (ci/report's page, the live figure's page).
bool read_file(const std::filesystem::path& path, std::string& text);

/// The attributes `stroke="<color>" stroke-width="<width>"` (one decimal).
std::string stroke(std::string_view color, double width);

/// The attribute `fill="<color>"`.
std::string fill(std::string_view color);

/// One SVG document, built up element by element.
class Document {
 public:
  /// Coordinates, sizes and radii are written with `decimals` digits.
  explicit Document(int decimals) : decimals_(decimals) {}

  /// The XML declaration and the opening `<svg>` tag: `width` and `height`
  /// (as text, so the caller picks their precision) also give the viewBox;
  /// `attributes` go on the tag (font, data-* for tests).
  void begin(std::string_view width, std::string_view height, std::string_view attributes);
  /// The closing `</svg>` tag.
  void end();

  /// `<g attributes>` ... `</g>`: a group, e.g. with an id tests look for.
  void begin_group(std::string_view attributes);
  void end_group();

  void line(Point from, Point to, std::string_view attributes);
  void circle(Point centre, double radius, std::string_view attributes);
  void rect(Point top_left, double width, double height, std::string_view attributes);
  /// A rectangle covering the whole canvas.
  void background(std::string_view color);
  /// Points joined in order, written `x,y x,y ...`.
  void polyline(std::span<const Point> points, std::string_view attributes);
  /// `content` (escaped) with its baseline starting at `at` (see
  /// text-anchor for other alignments).
  void text(Point at, std::string_view content, std::string_view attributes);
  /// Anything else (defs, style, a transformed text), written as given.
  void raw(std::string_view text);

  /// A coordinate as this document writes it.
  std::string number(double value) const { return fixed(value, decimals_); }
  const std::string& str() const { return out_; }

 private:
  int decimals_;
  std::string out_;
};

}  // namespace transforms::svg
