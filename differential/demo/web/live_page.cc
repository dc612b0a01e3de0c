// transforms_live_page: writes the chapter's live figure as one self-contained
// HTML file (the page, its script and the WebAssembly module inlined), which
// opens from the file system without a server.
//
//   transforms_live_page --out FILE [--module FILE] [--web-dir DIR]
//
// --module is the emscripten output of live_api.cc (-sSINGLE_FILE: the .wasm
// is inside it, as base64); --web-dir holds live.html and live.js. Both
// default to where the build put them. The poster (what a reader without
// JavaScript sees) is drawn here, natively, by the demo's own code: its
// picture (render_svg) and numbers at the chapter's caption pose.
//
// Exit status: 0 written; 2 bad input (a missing or unreadable file, an
// unusable --out), one line on stderr, nothing written.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <variant>

#include <CLI/CLI.hpp>

#include "live_steps.h"
#include "output_files.h"
#include "picture.h"
#include "scene.h"
#include "transforms_svg/svg.h"

#ifndef TRANSFORMS_LIVE_MODULE
#define TRANSFORMS_LIVE_MODULE ""
#endif
#ifndef TRANSFORMS_LIVE_WEB_DIR
#define TRANSFORMS_LIVE_WEB_DIR ""
#endif

namespace {

namespace fs = std::filesystem;
namespace demo = transforms::demo;
using transforms::svg::read_file;

constexpr int kExitBadInput = 2;
// The poster's legend says how many samples the answer key checked; the
// demo's default run checks this many.
constexpr std::uint64_t kPosterSamples = 512;

// Replaces every occurrence of {{NAME}}; false if there is none.
bool fill(std::string& page, const std::string& name, const std::string& value) {
  const std::string key = "{{" + name + "}}";
  if (page.find(key) == std::string::npos) return false;
  for (std::size_t at = page.find(key); at != std::string::npos;
       at = page.find(key, at + value.size())) {
    page.replace(at, key.size(), value);
  }
  return true;
}

// Replaces the one occurrence of {{NAME}} (the module and the script, which
// could themselves contain a "{{"); false if it is not there exactly once.
bool fill_once(std::string& page, const std::string& name, const std::string& value) {
  const std::string key = "{{" + name + "}}";
  const std::size_t at = page.find(key);
  if (at == std::string::npos || page.find(key, at + key.size()) != std::string::npos) return false;
  page.replace(at, key.size(), value);
  return true;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

std::string fixed(double value, int digits) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value + 0.0);
  return buffer;
}

std::string full(double value) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.17g", value + 0.0);
  return buffer;
}

std::string cell(const std::string& id, double value, int digits) {
  return "<td id=\"" + id + "\" data-value=\"" + full(value) + "\">" + fixed(value, digits) +
         "</td>";
}

// The demo's picture, inlined: no XML declaration, its ids prefixed with
// "poster-" so that they cannot collide with the live figure's, its style
// sheet kept to itself.
std::string poster_svg(const demo::Scene& scene) {
  demo::PictureInput picture;
  picture.scene = scene;
  picture.mode = demo::BreakMode::kNone;
  picture.tee_rotation_shown = demo::shown_tee_rotation(scene, picture.mode);
  picture.pusher = demo::read_pusher(scene);
  picture.arc = demo::composed_tip_arc(scene);
  picture.outcome = demo::measure_break(scene, picture.pusher, picture.mode);
  picture.seed = 0;
  picture.samples = kPosterSamples;
  std::string svg = demo::render_svg(picture);
  if (svg.rfind("<?xml", 0) == 0) svg.erase(0, svg.find('\n') + 1);
  svg = replace_all(svg, " id=\"", " id=\"poster-");
  svg = replace_all(svg, "url(#", "url(#poster-");
  svg = replace_all(svg, "href=\"#", "href=\"#poster-");
  // Its style sheet would apply to the whole page (an inline <svg>'s <style>
  // is the document's): keep it to the poster's own text.
  svg = replace_all(svg, "<style>text {", "<style>#poster-picture text {");
  return svg;
}

std::string poster_rows(const demo::Scene& scene) {
  const demo::PusherReadout pusher = demo::read_pusher(scene);
  const transforms::Vec3& t = scene.world_from_tee.translation();
  std::string rows;
  rows += "    <tr><th scope=\"row\">tee translation (m)</th>" + cell("poster-tee-x", t.x, 3) +
          cell("poster-tee-y", t.y, 3) + "</tr>\n";
  rows += "    <tr><th scope=\"row\">tee yaw (\u00b0)</th>" +
          cell("poster-tee-yaw", scene.tee_yaw * 180.0 / std::numbers::pi, 1) + "<td></td></tr>\n";
  rows += "    <tr><th scope=\"row\">pusher in world (m)</th>" +
          cell("poster-pusher-world-x", scene.pusher_world.x, 3) +
          cell("poster-pusher-world-y", scene.pusher_world.y, 3) + "</tr>\n";
  rows += "    <tr><th scope=\"row\">pusher in tee frame (m)</th>" +
          cell("poster-pusher-tee-x", pusher.pusher_tee.x, 4) +
          cell("poster-pusher-tee-y", pusher.pusher_tee.y, 4) + "</tr>";
  return rows;
}

namespace live = demo::live;

// The live figure's view (metres): the table and live::kViewMarginMetres
// around it, so that the tee's arrows and T stay inside wherever its origin is.
constexpr double kViewMinX = live::kTableMinX - live::kViewMarginMetres;
constexpr double kViewMaxX = live::kTableMaxX + live::kViewMarginMetres;
constexpr double kViewMinY = live::kTableMinY - live::kViewMarginMetres;
constexpr double kViewMaxY = live::kTableMaxY + live::kViewMarginMetres;

// x, y, width and height attributes of a rectangle in metres.
std::string rect(double min_x, double min_y, double max_x, double max_y) {
  return "x=\"" + full(min_x) + "\" y=\"" + full(min_y) + "\" width=\"" + full(max_x - min_x) +
         "\" height=\"" + full(max_y - min_y) + "\"";
}

// The grid over the view, one line every live::kGridStepMetres.
std::string grid() {
  const long first_x = std::lround(std::ceil(kViewMinX / live::kGridStepMetres - 1e-9));
  const long last_x = std::lround(std::floor(kViewMaxX / live::kGridStepMetres + 1e-9));
  const long first_y = std::lround(std::ceil(kViewMinY / live::kGridStepMetres - 1e-9));
  const long last_y = std::lround(std::floor(kViewMaxY / live::kGridStepMetres + 1e-9));
  // vector-effect is not inherited: each line keeps its 1 px stroke itself.
  const std::string style = "\" vector-effect=\"non-scaling-stroke\"/>";
  std::string lines;
  for (long i = first_x; i <= last_x; ++i) {
    const std::string at = fixed(static_cast<double>(i) * live::kGridStepMetres, 2);
    lines += "<line x1=\"" + at + "\" y1=\"" + full(kViewMinY) + "\" x2=\"" + at + "\" y2=\"" +
             full(kViewMaxY) + style;
  }
  for (long i = first_y; i <= last_y; ++i) {
    const std::string at = fixed(static_cast<double>(i) * live::kGridStepMetres, 2);
    lines += "<line x1=\"" + full(kViewMinX) + "\" y1=\"" + at + "\" x2=\"" + full(kViewMaxX) +
             "\" y2=\"" + at + style;
  }
  return lines;
}

// "0.097 / 0.091 / 0.138": the three bugs' errors (the chapter's break_max_err,
// MuJoCo's long axis as the truth, as transforms_demo --break prints them).
std::string bug_errors(const demo::Scene& scene) {
  const demo::PusherReadout pusher = demo::read_pusher(scene);
  std::string text;
  for (const demo::BreakMode mode : demo::kBreakModes) {
    if (mode == demo::BreakMode::kNone) continue;
    if (!text.empty()) text += " / ";
    text += fixed(demo::measure_break(scene, pusher, mode).max_error, 3);
  }
  return text;
}

std::string pair(double x, double y, int digits) {
  return "(" + fixed(x, digits) + ", " + fixed(y, digits) + ")";
}

int fail(const std::string& message) {
  std::cerr << "transforms_live_page: error: " << message << '\n';
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "Writes the chapter's live figure (ch0.3 'See it work') as one self-contained HTML file."};
  std::string out_text, module_text = TRANSFORMS_LIVE_MODULE,
                        web_dir_text = TRANSFORMS_LIVE_WEB_DIR;
  app.add_option("--out", out_text,
                 "the HTML file to write, e.g. build/release/harness/demo/live.html")
      ->required();
  app.add_option("--module", module_text,
                 "the emscripten module (JavaScript with the .wasm inside)")
      ->default_str(module_text);
  app.add_option("--web-dir", web_dir_text, "the folder with live.html and live.js")
      ->default_str(web_dir_text);
  CLI11_PARSE(app, argc, argv);

  std::string page, script, module;
  const fs::path web_dir = web_dir_text;
  if (!read_file(web_dir / "live.html", page))
    return fail("cannot read " + (web_dir / "live.html").string());
  if (!read_file(web_dir / "live.js", script))
    return fail("cannot read " + (web_dir / "live.js").string());
  if (module_text.empty() || !read_file(module_text, module)) {
    return fail("cannot read the WebAssembly module '" + module_text +
                "' (built by the target transforms_live_module, which needs emscripten's emcc)");
  }
  // Inlined in <script> elements: a "</script" inside would end them early.
  if (module.find("</script") != std::string::npos ||
      script.find("</script") != std::string::npos) {
    return fail("the module or the script contains '</script' and cannot be inlined");
  }

  const demo::Scene caption = demo::placed(demo::chapter_scene(), demo::caption_placement());
  const demo::Scene code = demo::chapter_scene();
  const transforms::Vec3 caption_pusher_tee = demo::read_pusher(caption).pusher_tee;
  const bool filled =
      fill(page, "MOVE_STEP_MM", fixed(live::kMoveStepMetres * 1000.0, 0)) &&
      fill(page, "TURN_STEP_DEG", fixed(live::kTurnStepDegrees, 0)) &&
      fill(page, "POSTER_ROWS", poster_rows(caption)) &&
      fill(page, "POSTER_SVG", poster_svg(caption)) && fill(page, "GRID", grid()) &&
      fill(page, "VIEW_RECT", rect(kViewMinX, kViewMinY, kViewMaxX, kViewMaxY)) &&
      fill(page, "TABLE_RECT",
           rect(live::kTableMinX, live::kTableMinY, live::kTableMaxX, live::kTableMaxY)) &&
      fill(page, "GRID_STEP_M", fixed(live::kGridStepMetres, 2)) &&
      fill(page, "CAPTION_ERRORS", bug_errors(caption)) &&
      fill(page, "CODE_ERRORS", bug_errors(code)) &&
      fill(page, "CODE_TEE",
           pair(code.world_from_tee.translation().x, code.world_from_tee.translation().y, 2)) &&
      fill(page, "CODE_YAW", fixed(code.tee_yaw, 1)) &&
      fill(page, "CODE_PUSHER", pair(code.pusher_world.x, code.pusher_world.y, 2)) &&
      fill(page, "CAPTION_PUSHER_TEE", pair(caption_pusher_tee.x, caption_pusher_tee.y, 4)) &&
      fill(page, "CAPTION_PUSHER_TEE_3", pair(caption_pusher_tee.x, caption_pusher_tee.y, 3)) &&
      fill_once(page, "MODULE", module) && fill_once(page, "SCRIPT", script);
  if (!filled)
    return fail((web_dir / "live.html").string() + ": a {{PLACEHOLDER}} is missing");

  const fs::path out = out_text;
  const fs::path dir = out.has_parent_path() ? out.parent_path() : fs::path(".");
  if (auto error = demo::check_creatable_directory(dir)) return fail(error->message);
  demo::CreatedDirectories created;
  if (auto error = created.create(dir)) return fail(error->message);
  auto staged = demo::StagedFile::stage(dir, out.filename().string(), page);
  if (auto* error = std::get_if<demo::IoError>(&staged)) {
    created.remove_all();
    return fail(error->message);
  }
  if (auto error = std::get<demo::StagedFile>(staged).commit()) return fail(error->message);
  std::cout << "live figure: " << out.string() << " (" << page.size() / 1024 << " KiB)\n";
  return 0;
}
