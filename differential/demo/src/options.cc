#include "options.h"

#include <array>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>
#include <ostream>
#include <string>
#include <string_view>
#include <system_error>

#include <CLI/CLI.hpp>

namespace transforms::demo {
namespace {

constexpr std::string_view kProgram = "transforms_demo";
constexpr std::string_view kFlags =
    "flags: --seed N, --samples N, --smoke, --out DIR, --break MODE, --tee-pose X,Y,DEG, "
    "--pusher X,Y, --no-svg, --help";

std::string break_mode_list() {
  std::string list;
  for (const BreakMode mode : kBreakModes) {
    if (!list.empty()) list += ", ";
    list += to_string(mode);
  }
  return list;
}

// A whole decimal number: digits only, and it must fit in 64 bits.
std::optional<std::uint64_t> parse_decimal(std::string_view text) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string_view::npos) {
    return std::nullopt;
  }
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// Exactly N comma-separated finite decimal numbers, or nothing.
template <std::size_t N>
std::optional<std::array<double, N>> parse_numbers(std::string_view text) {
  std::array<double, N> values{};
  std::size_t count = 0;
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = text.find(',', begin);
    const std::string_view field = text.substr(
        begin, comma == std::string_view::npos ? std::string_view::npos : comma - begin);
    double value = 0.0;
    const auto [end, ec] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (field.empty() || ec != std::errc{} || end != field.data() + field.size() ||
        !std::isfinite(value)) {
      return std::nullopt;
    }
    if (count == N) return std::nullopt;  // too many
    values[count++] = value;
    if (comma == std::string_view::npos) break;
    begin = comma + 1;
  }
  if (count != N) return std::nullopt;
  return values;
}

// The message with control characters written as escapes (\n, \xNN), so
// that an argument holding a newline still gives one line (found by
// fuzz_options).
std::string one_line(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (u < 0x20 || u == 0x7f) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02x", u);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out;
}

ParseExit fail(std::ostream& err, const std::string& what) {
  err << kProgram << ": error: " << one_line(what) << '\n';
  return ParseExit{kExitBadInput};
}

// An option of N numbers: left unset if not given, else its N numbers; false
// (and "<expected>, got '<text>'" on err) if it is not N finite numbers.
template <std::size_t N>
bool read_numbers(const CLI::Option& option, const std::string& text, const std::string& expected,
                  std::optional<std::array<double, N>>& value, std::ostream& err) {
  if (option.count() == 0) return true;
  value = parse_numbers<N>(text);
  if (!value) fail(err, expected + ", got '" + text + "'");
  return value.has_value();
}

// Whether the first two numbers (X and Y, metres) lie within the range the
// picture draws (kMaxTableMetres); false and a message naming the flag if not.
template <std::size_t N>
bool on_the_table(std::string_view flag, std::string_view what, const std::string& text,
                  const std::array<double, N>& values, std::ostream& err) {
  if (std::fabs(values[0]) <= kMaxTableMetres && std::fabs(values[1]) <= kMaxTableMetres)
    return true;
  char range[32];
  std::snprintf(range, sizeof range, "%g", kMaxTableMetres);
  fail(err, std::string(flag) + ": " + std::string(what) + " must each be within -" + range +
                " to " + range + " m (the table the picture draws), got '" + text + "'");
  return false;
}

}  // namespace

std::variant<Options, ParseExit> parse_options(int argc, const char* const* argv, std::ostream& out,
                                               std::ostream& err) {
  CLI::App app(
      "transforms_demo: the chapter ch0.3 demo. Checks the from-scratch toolkit against MuJoCo's "
      "mju_* functions on random quaternions and points, reads the pusher in the tee's frame, "
      "optionally injects one of the three classic bugs and measures it, and writes metrics.json "
      "and a picture, transforms.svg.",
      std::string(kProgram));
  std::string seed_text = "0";
  std::string samples_text = std::to_string(kSmokeSamples);
  std::string break_text = "none";
  std::string out_text = "outputs/ch0.3-transforms";
  std::string tee_pose_text;
  std::string pusher_text;
  bool smoke = false;
  bool no_svg = false;

  app.add_option("--seed", seed_text,
                 "Seed of the std::mt19937_64 that draws the random quaternions and points "
                 "(a whole number, 0 to 2^64-1). Printed by every run, so any run can be replayed.")
      ->type_name("N")
      ->default_str("0");
  CLI::Option* samples_option =
      app.add_option(
             "--samples", samples_text,
             "How many random (quaternion, point) samples to check against mju_*: a whole "
             "number >= 1 (0 is refused: it would check nothing and report a perfect score).")
          ->type_name("N")
          ->default_str(std::to_string(kSmokeSamples));
  app.add_flag("--smoke", smoke,
               "CI run: exactly 512 samples (so it cannot be combined with --samples); two runs "
               "with the same flags write byte-identical metrics.json and transforms.svg.");
  app.add_option("--out", out_text,
                 "Directory for metrics.json and transforms.svg; created, with missing parents, "
                 "if it does not exist.")
      ->type_name("DIR")
      ->default_str("outputs/ch0.3-transforms");
  std::string break_help =
      "Inject one classic bug and measure the error it introduces: none (correct code)";
  for (const ChapterBug& bug : kChapterBugs)
    break_help += ", " + std::string(bug.id) + " (" + std::string(bug.summary) + ")";
  app.add_option("--break", break_text, break_help + ".")->type_name("MODE")->default_str("none");
  CLI::Option* tee_pose_option =
      app.add_option("--tee-pose", tee_pose_text,
                     "The tee's pose on the table: X,Y in metres and its yaw about +z in "
                     "degrees, e.g. 0.100,-0.040,26 (the chapter's 'See it work' caption). "
                     "Default: the chapter code's pose, 0.12,-0.05 and 0.9 rad.")
          ->type_name("X,Y,DEG");
  CLI::Option* pusher_option =
      app.add_option("--pusher", pusher_text,
                     "The pusher's position in world, X,Y in metres, e.g. 0.220,0.120. "
                     "Default: 0.20,0.10.")
          ->type_name("X,Y");
  app.add_flag("--no-svg,--no-rerun", no_svg,
               "Skip the picture (transforms.svg). --no-rerun, the chapter's spelling, is the "
               "same flag.");
  app.footer(
      "Outputs: DIR/metrics.json (the chapter's keys, sorted, doubles rounded to 6 decimals; the "
      "unrounded errors print to stdout) and DIR/transforms.svg, each written to a temporary file "
      "and renamed into place, so a failed run never leaves a half-written file.\n"
      "Exit status: 0 success; 1 the toolkit disagreed with mju_* beyond 1e-12 (outputs still "
      "written) or an internal error; 2 bad flags or an unusable --out, with a one-line message "
      "on stderr and nothing written.");

  // CLI11 takes the next argument as --out's value even when it is a flag:
  // "--out --no-svg" would write into a folder named "--no-svg". A value that
  // starts with '-' must be attached, --out=-dir, to say that it is meant.
  // (--seed, --samples and --break reject such values anyway: not a number,
  // not a mode.)
  for (int i = 1; i + 1 < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--") break;
    if (arg == "--out" && argv[i + 1][0] == '-') {
      return fail(err, std::string(arg) + ": the value '" + argv[i + 1] +
                           "' looks like a flag; give a value, or write " + std::string(arg) + "=" +
                           argv[i + 1] + " if that is the value you mean");
    }
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return ParseExit{kExitOk};
  } catch (const CLI::ExtrasError&) {
    std::string extras;
    for (const std::string& extra : app.remaining())
      extras += (extras.empty() ? "'" : ", '") + extra + "'";
    return fail(err, "unknown argument " + extras + "; " + std::string(kFlags));
  } catch (const CLI::ParseError& e) {
    return fail(err, std::string(e.what()) + "; " + std::string(kFlags));
  }

  Options options;
  const std::optional<std::uint64_t> seed = parse_decimal(seed_text);
  if (!seed) {
    return fail(err, "--seed: expected a whole number from 0 to 18446744073709551615, got '" +
                         seed_text + "'");
  }
  options.seed = *seed;

  if (smoke && samples_option->count() > 0) {
    return fail(err, "--smoke fixes the run at 512 samples; give --smoke or --samples N, not both");
  }
  const std::optional<std::uint64_t> samples = parse_decimal(samples_text);
  if (!samples || *samples == 0) {
    return fail(err,
                "--samples: expected a whole number >= 1 (at most 18446744073709551615), got '" +
                    samples_text + "'");
  }
  options.samples = smoke ? kSmokeSamples : *samples;
  options.smoke = smoke;

  const std::optional<BreakMode> mode = parse_break_mode(break_text);
  if (!mode) {
    return fail(err, "--break: unknown mode '" + break_text + "'; allowed: " + break_mode_list());
  }
  options.break_mode = *mode;

  if (out_text.empty()) {
    return fail(err, "--out: empty path; give a directory, e.g. --out outputs/ch0.3-transforms");
  }
  options.out = out_text;
  options.write_svg = !no_svg;

  if (!read_numbers(*tee_pose_option, tee_pose_text,
                    "--tee-pose: expected three finite decimal numbers X,Y,DEG (metres, metres, "
                    "degrees), e.g. 0.100,-0.040,26",
                    options.tee_pose, err) ||
      !read_numbers(*pusher_option, pusher_text,
                    "--pusher: expected two finite decimal numbers X,Y (metres), e.g. 0.220,0.120",
                    options.pusher, err)) {
    return ParseExit{kExitBadInput};
  }
  if (options.tee_pose && !on_the_table("--tee-pose", "X,Y", tee_pose_text, *options.tee_pose, err))
    return ParseExit{kExitBadInput};
  if (options.pusher && !on_the_table("--pusher", "X,Y", pusher_text, *options.pusher, err))
    return ParseExit{kExitBadInput};
  return options;
}

Scene scene_of(const Options& options) {
  const Scene chapter = chapter_scene();
  TablePlacement placement{.tee_x = chapter.world_from_tee.translation().x,
                           .tee_y = chapter.world_from_tee.translation().y,
                           .tee_yaw = chapter.tee_yaw,
                           .pusher_x = chapter.pusher_world.x,
                           .pusher_y = chapter.pusher_world.y};
  if (!options.tee_pose && !options.pusher) return chapter;
  if (options.tee_pose) {
    placement.tee_x = (*options.tee_pose)[0];
    placement.tee_y = (*options.tee_pose)[1];
    placement.tee_yaw = (*options.tee_pose)[2] * std::numbers::pi / 180.0;
  }
  if (options.pusher) {
    placement.pusher_x = (*options.pusher)[0];
    placement.pusher_y = (*options.pusher)[1];
  }
  return placed(chapter, placement);
}

}  // namespace transforms::demo
