// transforms_demo: the chapter's transforms.py demo, as a command.
//
//   transforms_demo [--seed N] [--samples N | --smoke] [--out DIR]
//                   [--break none|quat-convention|compose-order|point-vs-frame]
//                   [--tee-pose X,Y,DEG] [--pusher X,Y] [--no-svg]
//
// Order of work: parse and validate every flag, check that --out can be
// created, compute everything, stage the files under temporary names, and only
// then create the directory and rename the files into place; stdout reports
// the run once the outputs exist. See README.md next to this folder.
#include <chrono>
#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "metrics.h"
#include "options.h"
#include "output_files.h"
#include "picture.h"
#include "scene.h"

#ifndef TRANSFORMS_DEMO_BUILD_TYPE
#define TRANSFORMS_DEMO_BUILD_TYPE "unknown"
#endif

namespace transforms::demo {
namespace {

// The four residues are a few ulps of values of size ~1 (~1e-15); a real
// disagreement (a flipped sign, two swapped components) is of size ~1. 1e-12
// sits a thousand times above the first and far below the second.
constexpr double kAgreementTolerance = 1e-12;

// "[0.1672, 0.0306, 0.0000]", as the chapter's np.round(v, 4), without -0.
std::string rounded4(const Vec3& v) {
  auto one = [](double x) {
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.4f", x + 0.0);
    std::string text(buffer);
    if (text == "-0.0000") text = "0.0000";
    return text;
  };
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict, bug 105651)
  // on "[" + std::string at -O3.
  std::string text(1, '[');
  text.append(one(v.x)).append(", ").append(one(v.y)).append(", ").append(one(v.z)).append("]");
  return text;
}

int report_io_error(const IoError& error) {
  std::cerr << "transforms_demo: error: " << error.message << '\n';
  return kExitBadInput;
}

int run(const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  if (auto error = check_creatable_directory(options.out)) return report_io_error(*error);

#ifdef NDEBUG
  constexpr const char* kAsserts = "toolkit asserts off";
#else
  constexpr const char* kAsserts = "toolkit asserts on";
#endif
  std::printf("transforms_demo (ch0.3-transforms) | build %s, %s | seed %llu | %llu samples%s\n",
              TRANSFORMS_DEMO_BUILD_TYPE, kAsserts, static_cast<unsigned long long>(options.seed),
              static_cast<unsigned long long>(options.samples), options.smoke ? " (smoke)" : "");
  std::fflush(stdout);

  // --- compute (the chapter's Demo section) ---------------------------------
  const Scene scene = scene_of(options);
  const PusherReadout pusher = read_pusher(scene);
  const BreakOutcome outcome = measure_break(scene, pusher, options.break_mode);
  std::mt19937_64 generator(options.seed);  // the only source of randomness
  const AgreementErrors agreement = max_error_against_mujoco(generator, options.samples);

  Metrics metrics;
  metrics.seed = options.seed;
  metrics.samples = options.samples;
  metrics.break_mode = options.break_mode;
  metrics.agreement = agreement;
  metrics.break_max_err = outcome.max_error;
  metrics.pusher_in_tee = pusher.pusher_tee;
  metrics.pusher_recovered = pusher.pusher_recovered_world;

  std::vector<std::pair<std::string, std::string>> files{{"metrics.json", metrics_json(metrics)}};
  if (options.write_svg) {
    PictureInput picture;
    picture.scene = scene;
    picture.mode = options.break_mode;
    picture.tee_rotation_shown = shown_tee_rotation(scene, options.break_mode);
    picture.pusher = pusher;
    picture.arc = composed_tip_arc(scene);
    picture.outcome = outcome;
    picture.seed = options.seed;
    picture.samples = options.samples;
    files.emplace_back("transforms.svg", render_svg(picture));
  }

  // --- write: everything staged first, then renamed into place --------------
  CreatedDirectories created;
  if (auto error = created.create(options.out)) return report_io_error(*error);
  {
    std::vector<StagedFile> staged;
    for (const auto& [name, contents] : files) {
      auto result = StagedFile::stage(options.out, name, contents);
      if (auto* error = std::get_if<IoError>(&result)) {
        staged.clear();  // removes the temporary files before their directory
        created.remove_all();
        return report_io_error(*error);
      }
      staged.push_back(std::move(std::get<StagedFile>(result)));
    }
    for (StagedFile& file : staged) {
      if (auto error = file.commit()) {
        // Both files are complete; one may already be in place. Rare enough
        // (a rename within one directory) to report rather than undo.
        std::cerr << "transforms_demo: error: " << error->message << '\n';
        return kExitDisagreement;
      }
    }
  }

  // --- report (the chapter's print lines) -----------------------------------
  const bool agrees = agreement.quat_multiply <= kAgreementTolerance &&
                      agreement.quat_to_matrix <= kAgreementTolerance &&
                      agreement.rotate_vector <= kAgreementTolerance &&
                      agreement.frame_roundtrip <= kAgreementTolerance;
  std::printf("checked %llu random quats/points against mju_* \u2014 worst disagreement:\n",
              static_cast<unsigned long long>(options.samples));
  std::printf("  quat_multiply %.2e   quat_to_matrix %.2e   rotate_vector %.2e\n",
              agreement.quat_multiply, agreement.quat_to_matrix, agreement.rotate_vector);
  if (agrees) {
    std::printf(
        "  frame round-trip %.2e  (all ~machine epsilon => the from-scratch math is correct)\n",
        agreement.frame_roundtrip);
  } else {
    std::printf(
        "  frame round-trip %.2e  (DISAGREEMENT above %.0e: the from-scratch math is wrong)\n",
        agreement.frame_roundtrip, kAgreementTolerance);
  }
  std::printf("pusher in the tee's frame: %s  (recovered world: %s)\n",
              rounded4(pusher.pusher_tee).c_str(), rounded4(pusher.pusher_recovered_world).c_str());
  if (options.break_mode == BreakMode::kNone) {
    std::printf("break: none \u2014 the convention check agrees with MuJoCo to %.2e\n",
                outcome.max_error);
  } else {
    std::printf(
        "break: '%s' introduces %.4f of error \u2014 a wrong answer with no error message\n",
        std::string(to_string(options.break_mode)).c_str(), outcome.max_error);
  }
  std::printf("metrics: %s\n", (options.out / "metrics.json").string().c_str());
  if (options.write_svg) {
    std::printf("picture: %s \u2014 open it in a browser\n",
                (options.out / "transforms.svg").string().c_str());
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("wall-clock: %.3f s (build %s; printed here, never in metrics.json)\n", seconds,
              TRANSFORMS_DEMO_BUILD_TYPE);
  return agrees ? kExitOk : kExitDisagreement;
}

}  // namespace
}  // namespace transforms::demo

int main(int argc, char** argv) {
  using namespace transforms::demo;
  try {
    auto parsed = parse_options(argc, argv, std::cout, std::cerr);
    if (const auto* exit = std::get_if<ParseExit>(&parsed)) return exit->status;
    return run(std::get<Options>(parsed));
  } catch (const std::exception& e) {
    std::cerr << "transforms_demo: internal error: " << e.what() << '\n';
    return kExitDisagreement;
  }
}
