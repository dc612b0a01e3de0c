#include "transforms_svg/svg.h"

#include <algorithm>
#include <charconv>
#include <limits>
#include <fstream>
#include <sstream>

namespace transforms::svg {

std::string fixed(double value, int decimals) {
  // Room for any double: a sign, up to 309 integer digits (DBL_MAX), the
  // point and the decimals. (A 64-byte buffer was too small from 1e60 on:
  // to_chars failed and the text was 64 bytes of uninitialised memory.)
  constexpr int kMaxIntegerDigits = std::numeric_limits<double>::max_exponent10 + 1;
  std::string text(static_cast<std::size_t>(kMaxIntegerDigits + std::max(decimals, 0) + 3), '\0');
  const auto result = std::to_chars(text.data(), text.data() + text.size(), value,
                                    std::chars_format::fixed, decimals);
  text.resize(result.ec == std::errc{} ? static_cast<std::size_t>(result.ptr - text.data()) : 0);
  if (!text.empty() && text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

std::string escape(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

bool read_file(const std::filesystem::path& path, std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  text = buffer.str();
  return static_cast<bool>(in) || in.eof();
}

std::string stroke(std::string_view color, double width) {
  return "stroke=\"" + std::string(color) + "\" stroke-width=\"" + fixed(width, 1) + "\"";
}

std::string fill(std::string_view color) { return "fill=\"" + std::string(color) + "\""; }

void Document::begin(std::string_view width, std::string_view height, std::string_view attributes) {
  out_ += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out_.append("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"")
      .append(width)
      .append("\" height=\"")
      .append(height)
      .append("\" viewBox=\"0 0 ")
      .append(width)
      .append(" ")
      .append(height)
      .append("\" ")
      .append(attributes)
      .append(">\n");
}

void Document::end() { out_ += "</svg>\n"; }

void Document::begin_group(std::string_view attributes) {
  out_.append("<g ").append(attributes).append(">\n");
}

void Document::end_group() { out_ += "</g>\n"; }

void Document::line(Point from, Point to, std::string_view attributes) {
  out_ += "<line x1=\"" + number(from.x) + "\" y1=\"" + number(from.y) + "\" x2=\"" + number(to.x) +
          "\" y2=\"" + number(to.y) + "\" ";
  out_.append(attributes).append("/>\n");
}

void Document::circle(Point centre, double radius, std::string_view attributes) {
  out_ += "<circle cx=\"" + number(centre.x) + "\" cy=\"" + number(centre.y) + "\" r=\"" +
          number(radius) + "\" ";
  out_.append(attributes).append("/>\n");
}

void Document::rect(Point top_left, double width, double height, std::string_view attributes) {
  out_ += "<rect x=\"" + number(top_left.x) + "\" y=\"" + number(top_left.y) + "\" width=\"" +
          number(width) + "\" height=\"" + number(height) + "\" ";
  out_.append(attributes).append("/>\n");
}

void Document::background(std::string_view color) {
  out_.append("<rect width=\"100%\" height=\"100%\" ").append(fill(color)).append("/>\n");
}

void Document::polyline(std::span<const Point> points, std::string_view attributes) {
  out_.append("<polyline ").append(attributes).append(" points=\"");
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k > 0) out_ += ' ';
    out_.append(number(points[k].x)).append(",").append(number(points[k].y));
  }
  out_ += "\"/>\n";
}

void Document::text(Point at, std::string_view content, std::string_view attributes) {
  out_ += "<text x=\"" + number(at.x) + "\" y=\"" + number(at.y) + "\" ";
  out_.append(attributes).append(">").append(escape(content)).append("</text>\n");
}

void Document::raw(std::string_view text) { out_ += text; }

}  // namespace transforms::svg
