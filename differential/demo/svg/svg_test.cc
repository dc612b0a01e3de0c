// The SVG writer's own checks: numbers, escaping, and the exact text of each
// element (the picture's and the plot's tests read the documents back).
#include "transforms_svg/svg.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace transforms::svg {
namespace {

TEST(SvgFixed, RoundsToTheGivenDecimals) {
  EXPECT_EQ(fixed(1.005, 1), "1.0");
  EXPECT_EQ(fixed(2.25, 1), "2.2");  // 2.25 is exact: ties to even
  EXPECT_EQ(fixed(1080.0, 0), "1080");
  EXPECT_EQ(fixed(-3.14159, 3), "-3.142");
}

TEST(SvgFixed, NegativeZeroIsWrittenAsZero) {
  EXPECT_EQ(fixed(-0.0, 2), "0.00");
  EXPECT_EQ(fixed(-0.001, 2), "0.00");  // rounds to -0.00
  EXPECT_EQ(fixed(-0.01, 2), "-0.01");
}

// From 1e60 the 64-byte buffer was too small: the text was uninitialised memory.
TEST(SvgFixed, HugeValuesAreWrittenInFull) {
  for (const double value : {1e60, -1e200, std::numeric_limits<double>::max()}) {
    const std::string text = fixed(value, 3);
    ASSERT_EQ(text.find_first_not_of("-0123456789."), std::string::npos) << text;
    EXPECT_EQ(text.substr(text.size() - 4), ".000");
    EXPECT_EQ(std::stod(text), value);
  }
  EXPECT_EQ(fixed(std::numeric_limits<double>::lowest(), 2).size(), 1u + 309u + 3u);
}

TEST(SvgEscape, ReplacesTheFourSpecialCharacters) {
  EXPECT_EQ(escape("a < b & c > \"d\""), "a &lt; b &amp; c &gt; &quot;d&quot;");
  EXPECT_EQ(escape("R\u00b7v"), "R\u00b7v");  // UTF-8 passes through
}

TEST(SvgReadFile, ReadsEveryByteAndRefusesAMissingFile) {
  const std::filesystem::path path =
      std::filesystem::temp_directory_path() / "transforms_svg_read_file_test.bin";
  const std::string bytes("<svg>\r\n\0\xff</svg>", 15);
  std::ofstream(path, std::ios::binary) << bytes;
  std::string text;
  EXPECT_TRUE(read_file(path, text));
  EXPECT_EQ(text, bytes);
  std::filesystem::remove(path);
  EXPECT_FALSE(read_file(path, text));
}

TEST(SvgDocument, WritesEachElementExactly) {
  Document svg(1);
  svg.begin("90", "70", "font-size=\"12\"");
  svg.background("white");
  svg.begin_group("id=\"g\"");
  svg.line(Point{1, 2}, Point{3.25, 4}, stroke("#123", 1.5));
  svg.circle(Point{5, 6}, 2.2, fill("red"));
  svg.rect(Point{0, 0}, 10, 20, "fill=\"none\"");
  const std::vector<Point> points{{1, 1}, {2, 3}};
  svg.polyline(points, "fill=\"none\"");
  svg.text(Point{7, 8}, "N < 5", "");
  svg.end_group();
  svg.end();
  EXPECT_EQ(svg.str(),
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"90\" height=\"70\" viewBox=\"0 0 "
            "90 70\" font-size=\"12\">\n"
            "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
            "<g id=\"g\">\n"
            "<line x1=\"1.0\" y1=\"2.0\" x2=\"3.2\" y2=\"4.0\" stroke=\"#123\" "
            "stroke-width=\"1.5\"/>\n"
            "<circle cx=\"5.0\" cy=\"6.0\" r=\"2.2\" fill=\"red\"/>\n"
            "<rect x=\"0.0\" y=\"0.0\" width=\"10.0\" height=\"20.0\" fill=\"none\"/>\n"
            "<polyline fill=\"none\" points=\"1.0,1.0 2.0,3.0\"/>\n"
            "<text x=\"7.0\" y=\"8.0\" >N &lt; 5</text>\n"
            "</g>\n"
            "</svg>\n");
}

}  // namespace
}  // namespace transforms::svg
