// transforms_demo: the chapter's transforms.py demo, as a command.
//
//   transforms_demo [--seed N] [--samples N | --smoke] [--out DIR]
//                   [--break none|quat-convention|compose-order|point-vs-frame]
//                   [--tee-pose X,Y,DEG] [--pusher X,Y] [--no-svg]
//
// Order of work: check that stdout is open, parse and validate every flag,
// check that --out can be created and its files replaced, compute everything
// (the report is collected, not printed), create the directory, stage the
// files under temporary names, rename them into place together, and only then
// print the report. If the report cannot be written (stdout full, closed, a
// broken pipe), the old files are put back and the exit is 2: a run either
// leaves its outputs and its report, or neither. See README.md next to this
// folder.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdarg>
#include <cstdio>
#include <cstring>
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
    // Sized by a first snprintf: a 48-byte buffer cut the line from |x| >= 1e42.
    const int length = std::snprintf(nullptr, 0, "%.4f", x + 0.0);
    std::string text(static_cast<std::size_t>(std::max(length, 0)) + 1, '\0');
    std::snprintf(text.data(), text.size(), "%.4f", x + 0.0);
    text.pop_back();
    if (text == "-0.0000") text = "0.0000";
    return text;
  };
  // Appended piece by piece: GCC 12 warns falsely (-Wrestrict, bug 105651)
  // on "[" + std::string at -O3.
  std::string text(1, '[');
  text.append(one(v.x)).append(", ").append(one(v.y)).append(", ").append(one(v.z)).append("]");
  return text;
}

// Blocks the terminating signals a user or a supervisor sends (SIGKILL
// cannot be) while it lives; a signal that came meanwhile is delivered when
// it goes. (A stdout that blocks for ever, a full pipe, then delays SIGTERM
// too: SIGKILL still works, and leaves the files as a crash does.)
class TerminationHeld {
 public:
  TerminationHeld() {
    sigset_t held;
    sigemptyset(&held);
    for (const int sig : {SIGTERM, SIGINT, SIGHUP, SIGQUIT}) sigaddset(&held, sig);
    sigprocmask(SIG_BLOCK, &held, &before_);
  }
  ~TerminationHeld() { sigprocmask(SIG_SETMASK, &before_, nullptr); }
  TerminationHeld(const TerminationHeld&) = delete;
  TerminationHeld& operator=(const TerminationHeld&) = delete;

 private:
  sigset_t before_;
};

int report_io_error(const IoError& error) {
  std::cerr << "transforms_demo: error: " << error.message << '\n';
  return kExitBadInput;
}

// The report, collected while the run computes and printed only once the
// outputs are in place.
class Report {
 public:
  [[gnu::format(printf, 2, 3)]] void add(const char* format, ...) {
    va_list args;
    va_start(args, format);
    va_list again;
    va_copy(again, args);
    const int n = std::vsnprintf(nullptr, 0, format, args);
    va_end(args);
    if (n > 0) {
      const std::size_t old_size = text_.size();
      text_.resize(old_size + static_cast<std::size_t>(n) + 1);
      std::vsnprintf(text_.data() + old_size, static_cast<std::size_t>(n) + 1, format, again);
      text_.resize(old_size + static_cast<std::size_t>(n));  // drop the terminating 0
    }
    va_end(again);
  }
  /// Writes everything to stdout and flushes; the error if any byte was lost.
  std::optional<IoError> print() const {
    errno = 0;
    const std::size_t written = std::fwrite(text_.data(), 1, text_.size(), stdout);
    const bool flushed = std::fflush(stdout) == 0;
    if (written == text_.size() && flushed && !std::ferror(stdout)) return std::nullopt;
    const int saved = errno;
    return IoError{std::string("cannot write the report to stdout: ") +
                   (saved != 0 ? std::strerror(saved) : "write error") +
                   "; the previous outputs were restored"};
  }

 private:
  std::string text_;
};

// What one run computes (the chapter's Demo section), before anything is written.
struct Computed {
  PusherReadout pusher;
  BreakOutcome outcome;
  AgreementErrors agreement;
  /// metrics.json, and transforms.svg unless --no-svg: (name, contents).
  std::vector<std::pair<std::string, std::string>> files;
};

Computed compute(const Options& options) {
  const Scene scene = scene_of(options);
  Computed c;
  c.pusher = read_pusher(scene);
  c.outcome = measure_break(scene, c.pusher, options.break_mode);
  std::mt19937_64 generator(options.seed);  // the only source of randomness
  c.agreement = max_error_against_mujoco(generator, options.samples);

  Metrics metrics;
  metrics.seed = options.seed;
  metrics.samples = options.samples;
  metrics.break_mode = options.break_mode;
  metrics.agreement = c.agreement;
  metrics.break_max_err = c.outcome.max_error;
  metrics.pusher_in_tee = c.pusher.pusher_tee;
  metrics.pusher_recovered = c.pusher.pusher_recovered_world;
  c.files.emplace_back("metrics.json", metrics_json(metrics));
  if (options.write_svg) {
    PictureInput picture;
    picture.scene = scene;
    picture.mode = options.break_mode;
    picture.tee_rotation_shown = shown_tee_rotation(scene, options.break_mode);
    picture.pusher = c.pusher;
    picture.arc = composed_tip_arc(scene);
    picture.outcome = c.outcome;
    picture.seed = options.seed;
    picture.samples = options.samples;
    c.files.emplace_back("transforms.svg", render_svg(picture));
  }
  return c;
}

bool agrees_with_mujoco(const AgreementErrors& agreement) {
  return agreement.quat_multiply <= kAgreementTolerance &&
         agreement.quat_to_matrix <= kAgreementTolerance &&
         agreement.rotate_vector <= kAgreementTolerance &&
         agreement.frame_roundtrip <= kAgreementTolerance;
}

// The chapter's print lines, after the banner.
void add_answers(Report& report, const Options& options, const Computed& c) {
  const AgreementErrors& agreement = c.agreement;
  report.add("checked %llu random quats/points against mju_* \u2014 worst disagreement:\n",
             static_cast<unsigned long long>(options.samples));
  report.add("  quat_multiply %.2e   quat_to_matrix %.2e   rotate_vector %.2e\n",
             agreement.quat_multiply, agreement.quat_to_matrix, agreement.rotate_vector);
  if (agrees_with_mujoco(agreement)) {
    report.add(
        "  frame round-trip %.2e  (all ~machine epsilon => the from-scratch math is correct)\n",
        agreement.frame_roundtrip);
  } else {
    report.add(
        "  frame round-trip %.2e  (DISAGREEMENT above %.0e: the from-scratch math is wrong)\n",
        agreement.frame_roundtrip, kAgreementTolerance);
  }
  report.add("pusher in the tee's frame: %s  (recovered world: %s)\n",
             rounded4(c.pusher.pusher_tee).c_str(),
             rounded4(c.pusher.pusher_recovered_world).c_str());
  if (options.break_mode == BreakMode::kNone) {
    report.add("break: none \u2014 the convention check agrees with MuJoCo to %.2e\n",
               c.outcome.max_error);
  } else {
    report.add("break: '%s' introduces %.4f of error \u2014 a wrong answer with no error message\n",
               std::string(to_string(options.break_mode)).c_str(), c.outcome.max_error);
    report.add("  (the mutation suite's mutant of that name: %.4f on the same scene)\n",
               chapter_bug(options.break_mode)->magnitude);
  }
  report.add("metrics: %s\n", (options.out / "metrics.json").string().c_str());
  if (options.write_svg) {
    report.add("picture: %s \u2014 open it in a browser\n",
               (options.out / "transforms.svg").string().c_str());
  }
}

// Stages every file, then renames them into place together; on failure
// nothing is left behind (the directories this run created are removed).
std::variant<CommittedFiles, IoError> write_all(
    const Options& options, const std::vector<std::pair<std::string, std::string>>& files,
    CreatedDirectories& created) {
  if (auto error = created.create(options.out)) return *error;
  std::vector<StagedFile> staged;
  for (const auto& [name, contents] : files) {
    auto result = StagedFile::stage(options.out, name, contents);
    if (auto* error = std::get_if<IoError>(&result)) {
      staged.clear();  // removes the temporary files before their directory
      created.remove_all();
      return *error;
    }
    staged.push_back(std::move(std::get<StagedFile>(result)));
  }
  auto committed = CommittedFiles::commit_all(staged);
  staged.clear();
  if (std::holds_alternative<IoError>(committed)) created.remove_all();
  return committed;
}

int run(const Options& options) {
  const auto start = std::chrono::steady_clock::now();
  if (auto error = check_creatable_directory(options.out)) return report_io_error(*error);
  std::vector<std::string> names{"metrics.json"};
  if (options.write_svg) names.emplace_back("transforms.svg");
  if (auto error = check_replaceable_files(options.out, names)) return report_io_error(*error);
  Report report;

#ifdef NDEBUG
  constexpr const char* kAsserts = "toolkit asserts off";
#else
  constexpr const char* kAsserts = "toolkit asserts on";
#endif
  report.add("transforms_demo (ch0.3-transforms) | build %s, %s | seed %llu | %llu samples%s\n",
             TRANSFORMS_DEMO_BUILD_TYPE, kAsserts, static_cast<unsigned long long>(options.seed),
             static_cast<unsigned long long>(options.samples), options.smoke ? " (smoke)" : "");

  const Computed computed = compute(options);
  // From the first temporary file to the last rename and the report, a
  // SIGTERM (or SIGINT, SIGHUP, SIGQUIT) waits: delivered in between, it left
  // hidden temporary and backup files and could leave a new metrics.json
  // beside the old transforms.svg. It takes effect when `held` goes, once
  // the files are in place together or put back.
  const TerminationHeld held;
  CreatedDirectories created;
  auto committed = write_all(options, computed.files, created);
  if (auto* error = std::get_if<IoError>(&committed)) return report_io_error(*error);

  add_answers(report, options, computed);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.add("wall-clock: %.3f s (build %s; printed here, never in metrics.json)\n", seconds,
             TRANSFORMS_DEMO_BUILD_TYPE);
  if (auto error = report.print()) {
    std::get<CommittedFiles>(committed).rollback();
    created.remove_all();
    return report_io_error(*error);
  }
  std::get<CommittedFiles>(committed).finish();
  return agrees_with_mujoco(computed.agreement) ? kExitOk : kExitDisagreement;
}

}  // namespace
}  // namespace transforms::demo

int main(int argc, char** argv) {
  using namespace transforms::demo;
  // A file size limit (ulimit -f) must fail the write, not kill the run
  // halfway: with SIGXFSZ ignored, write(2) returns EFBIG and the run cleans up.
  std::signal(SIGXFSZ, SIG_IGN);
  // Likewise a closed pipe on stdout: EPIPE, the outputs put back, exit 2.
  std::signal(SIGPIPE, SIG_IGN);
  // A closed stdout (>&-) is refused before any file is opened: the first one
  // would otherwise get descriptor 1, and the report would go into it.
  if (::fcntl(STDOUT_FILENO, F_GETFD) < 0) {
    std::fprintf(stderr, "transforms_demo: error: stdout is closed; nothing written\n");
    return kExitBadInput;
  }
  try {
    auto parsed = parse_options(argc, argv, std::cout, std::cerr);
    if (const auto* exit = std::get_if<ParseExit>(&parsed)) return exit->status;
    return run(std::get<Options>(parsed));
  } catch (const std::exception& e) {
    std::cerr << "transforms_demo: internal error: " << e.what() << '\n';
    return kExitDisagreement;
  }
}
