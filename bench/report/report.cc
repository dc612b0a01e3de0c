#include "report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <map>
#include <stdexcept>
#include <string_view>

#include "transforms/batch.h"

namespace transforms::bench {
namespace {

double items_of(const nlohmann::json& b, const std::string& name) {
  if (!b.contains("items_per_second") || !b["items_per_second"].is_number()) {
    throw std::runtime_error("benchmark JSON: " + name +
                             " has no items_per_second (SetItemsProcessed missing?)");
  }
  return b["items_per_second"].get<double>();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Appends the parts (std::string + chains trip a GCC 12 -Wrestrict false positive).
void add(std::string& out, std::initializer_list<std::string_view> parts) {
  for (std::string_view p : parts) out.append(p);
}

// A number with `decimals` decimals and a suffix ("%", "×").
std::string fixed(double value, int decimals, const char* suffix = "") {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f%s", decimals, value, suffix);
  return buffer;
}

std::string mega(std::optional<double> v) { return v ? fixed(*v / 1e6, 0) : "n/a"; }
std::string giga(std::optional<double> v) { return v ? fixed(*v / 1e9, 2) : "n/a"; }
std::string times(std::optional<double> v) { return v ? fixed(*v, 2, "×") : "n/a"; }

std::optional<double> lookup(const BenchmarkRun& run, const std::string& name) {
  const auto it = run.items_per_second.find(name);
  if (it == run.items_per_second.end()) return std::nullopt;
  return it->second;
}

std::optional<double> ratio(const BenchmarkRun& run, const std::string& a, const std::string& b) {
  const auto x = lookup(run, a), y = lookup(run, b);
  if (!x || !y || *y <= 0.0) return std::nullopt;
  return *x / *y;
}

std::string cv_of(const BenchmarkRun& run, const std::string& name) {
  const auto it = run.cv.find(name);
  return it == run.cv.end() ? "" : fixed(100.0 * it->second, 1, "%");
}

// The fastest of `candidates` (by name) in `run`, with `suffix` appended.
std::optional<std::string> fastest(const BenchmarkRun& run,
                                   const std::vector<std::string>& candidates,
                                   const std::string& suffix) {
  std::optional<std::string> best;
  for (const std::string& c : candidates) {
    const auto v = lookup(run, c + suffix);
    if (v && (!best || *v > *lookup(run, *best))) best = c + suffix;
  }
  return best;
}

struct Described {
  const char* name;
  const char* what;
};

// --- the rows of the tables --------------------------------------------------------

constexpr Described kPairRows[] = {
    {"BM_RotateVector", "`rotate_vector` (the chapter's sandwich, expanded)"},
    {"BM_RotateVectorFast", "`rotate_vector_fast` (two cross products)"},
    {"BM_QuatToMatrixThenRotate", "`quat_to_matrix` + `rotate_by_matrix`"},
    {"BM_MjuRotVecQuat", "`mju_rotVecQuat`"},
    {"BM_MjuQuat2MatRotVecMat", "`mju_quat2Mat` + `mju_rotVecMat`"},
    {"BM_EigenQuatTimesVec", "Eigen `q * v`"},
    {"BM_EigenToRotationMatrixTimesVec", "Eigen `q.toRotationMatrix() * v`"},
    {"BM_RotatePairsSoa", "`rotate_pairs`, struct of arrays (ours, batch)"},
    {"BM_RotatePairsAos", "`rotate_pairs`, arrays of Quaternion/Vec3 (ours, batch)"},
    {"BM_PlainPairsLoopSoa", "plain SoA loop (reference)"},
    {"BM_PlainPairsLoopSoaNative", "plain SoA loop, `-march=native` (reference)"},
};

constexpr Described kSweepRows[] = {
    {"BM_RotateVectorPerVector", "`rotate_vector` per vector"},
    {"BM_RotateVectorFastPerVector", "`rotate_vector_fast` per vector"},
    {"BM_QuatToMatrixOnceThenRotate", "`quat_to_matrix` once + `rotate_by_matrix`"},
    {"BM_MjuRotVecQuatPerVector", "`mju_rotVecQuat` per vector"},
    {"BM_MjuQuat2MatOnceThenRotVecMat", "`mju_quat2Mat` once + `mju_rotVecMat`"},
    {"BM_EigenMatrixProduct", "Eigen `R * V` (3×N product)"},
    {"BM_EigenLazyProduct", "Eigen `R.lazyProduct(V)`"},
    {"BM_PlainSoaLoop", "plain SoA loop (reference)"},
    {"BM_PlainSoaLoopNative", "plain SoA loop, `-march=native` (reference)"},
    {"BM_RotateVectorsSoa", "`rotate_vectors` SoA, kAuto (ours)"},
    {"BM_RotateVectorsSoaSandwich", "`rotate_vectors` SoA, kSandwich"},
    {"BM_RotateVectorsSoaMatrix", "`rotate_vectors` SoA, kMatrix"},
    {"BM_RotateVectorsAos", "`rotate_vectors` Vec3 array, kAuto (ours)"},
    {"BM_RotateVectorsAosSandwich", "`rotate_vectors` Vec3 array, kSandwich"},
    {"BM_RotateVectorsAosMatrix", "`rotate_vectors` Vec3 array, kMatrix"},
};

struct CrossoverRow {
  const char* sandwich;
  const char* matrix;
  const char* what;
};

constexpr CrossoverRow kCrossovers[] = {
    {"BM_RotateVectorPerVector", "BM_QuatToMatrixOnceThenRotate",
     "chapter sandwich per vector vs `quat_to_matrix` once (the issue's question)"},
    {"BM_RotateVectorFastPerVector", "BM_QuatToMatrixOnceThenRotate",
     "`rotate_vector_fast` per vector vs matrix once"},
    {"BM_MjuRotVecQuatPerVector", "BM_MjuQuat2MatOnceThenRotVecMat",
     "MuJoCo: `mju_rotVecQuat` vs `mju_quat2Mat` once"},
    {"BM_RotateVectorsSoaSandwich", "BM_RotateVectorsSoaMatrix",
     "our batch, SoA: kSandwich vs kMatrix (sets kAuto)"},
    {"BM_RotateVectorsAosSandwich", "BM_RotateVectorsAosMatrix",
     "our batch, Vec3 array: kSandwich vs kMatrix"},
};

const char* kPerPairCandidates[] = {"BM_RotateVector", "BM_RotateVectorFast",
                                    "BM_QuatToMatrixThenRotate", "BM_RotatePairsSoa",
                                    "BM_RotatePairsAos"};
const char* kOneRotationCandidates[] = {"BM_RotateVectorsSoa", "BM_RotateVectorsAos",
                                        "BM_QuatToMatrixOnceThenRotate"};

std::string context_line(const BenchmarkRun& run, const char* key) {
  const auto it = run.context.find(key);
  return it == run.context.end() ? "?" : it->second;
}

}  // namespace

// --- parsing -----------------------------------------------------------------------

BenchmarkRun parse_run(const nlohmann::json& document) {
  if (!document.is_object() || !document.contains("benchmarks") ||
      !document["benchmarks"].is_array()) {
    throw std::runtime_error(
        "benchmark JSON: no \"benchmarks\" array (is this Google Benchmark output?)");
  }
  BenchmarkRun run;
  if (document.contains("context") && document["context"].is_object()) {
    for (const auto& [key, value] : document["context"].items()) {
      if (value.is_string()) {
        run.context[key] = value.get<std::string>();
      } else if (value.is_array()) {  // e.g. load_avg: "2.53, 1.65, 0.79"
        std::string joined;
        for (const auto& element : value) {
          if (!joined.empty()) joined += ", ";
          joined += element.is_number() ? fixed(element.get<double>(), 2) : element.dump();
        }
        run.context[key] = joined;
      } else {
        run.context[key] = value.dump();
      }
    }
  }
  std::map<std::string, std::vector<double>> samples;
  for (const auto& b : document["benchmarks"]) {
    const std::string name = b.value("name", std::string());
    const std::string run_name = b.value("run_name", name);
    if (b.value("error_occurred", false)) {
      throw std::runtime_error("benchmark JSON: " + run_name + " reported an error: " +
                               b.value("error_message", std::string("(no message)")));
    }
    run.repetitions = std::max(run.repetitions, b.value("repetitions", 1));
    const std::string type = b.value("run_type", std::string("iteration"));
    if (type == "aggregate") {
      const std::string aggregate = b.value("aggregate_name", std::string());
      if (aggregate == "median") run.items_per_second[run_name] = items_of(b, name);
      if (aggregate == "cv") run.cv[run_name] = items_of(b, name);
    } else {
      samples[run_name].push_back(items_of(b, name));
    }
  }
  // Where there was no median aggregate, take the median of the repetitions.
  for (const auto& [name, values] : samples) run.items_per_second.try_emplace(name, median(values));
  return run;
}

std::optional<double> Series::at(std::int64_t n) const {
  for (const auto& [x, y] : points) {
    if (x == n) return y;
  }
  return std::nullopt;
}

Series series(const BenchmarkRun& run, const std::string& base) {
  Series s;
  const std::string prefix = base + "/";
  for (const auto& [name, value] : run.items_per_second) {
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string arg = name.substr(prefix.size());
    if (arg.empty() || arg.find_first_not_of("0123456789") != std::string::npos) continue;
    s.points.emplace_back(std::stoll(arg), value);
  }
  std::sort(s.points.begin(), s.points.end());
  return s;
}

std::optional<std::int64_t> crossover(const Series& sandwich, const Series& matrix) {
  constexpr std::size_t kInARow = 3;
  std::vector<std::pair<std::int64_t, bool>> ahead;  // (N, matrix >= sandwich) at each shared N
  for (const auto& [n, v] : sandwich.points) {
    if (const auto m = matrix.at(n)) ahead.emplace_back(n, *m >= v);
  }
  for (std::size_t i = 0; i < ahead.size(); ++i) {
    const std::size_t end = std::min(ahead.size(), i + kInARow);
    bool all = true;
    for (std::size_t j = i; j < end; ++j) all = all && ahead[j].second;
    if (all) return ahead[i].first;
  }
  return std::nullopt;
}

std::optional<std::int64_t> first_win(const Series& sandwich, const Series& matrix) {
  for (const auto& [n, v] : sandwich.points) {
    const auto m = matrix.at(n);
    if (m && *m >= v) return n;
  }
  return std::nullopt;
}

std::vector<Goal> goals(const BenchmarkRun& run) {
  std::vector<Goal> result;
  const std::vector<std::string> per_pair(std::begin(kPerPairCandidates),
                                          std::end(kPerPairCandidates));
  const std::vector<std::string> one_rotation(std::begin(kOneRotationCandidates),
                                              std::end(kOneRotationCandidates));

  for (const char* stream : {"/256", "/4096"}) {
    Goal g{std::string("fastest per-pair path ≥ 4× `mju_rotVecQuat`, ") + (stream + 1) + " pairs",
           fastest(run, per_pair, stream).value_or("(none)"),
           std::string("BM_MjuRotVecQuat") + stream, 4.0, std::nullopt};
    g.ratio = ratio(run, g.ours, g.reference);
    result.push_back(g);
  }

  const std::string ours256 = fastest(run, one_rotation, "/256").value_or("(none)");
  Goal g2{"one-rotation path ≥ 2× Eigen's `R * V` at N = 256", ours256, "BM_EigenMatrixProduct/256",
          2.0, std::nullopt};
  g2.ratio = ratio(run, g2.ours, g2.reference);
  result.push_back(g2);

  Goal g3{"one-rotation path ≥ 80% of the plain SoA loop built with `-march=native`, N = 256",
          ours256, "BM_PlainSoaLoopNative/256", 0.8, std::nullopt};
  g3.ratio = ratio(run, g3.ours, g3.reference);
  result.push_back(g3);
  return result;
}

// --- the scalar twins ------------------------------------------------------------------

std::optional<std::size_t> Twin::fastest_peer() const {
  std::optional<std::size_t> best;
  for (std::size_t p = 0; p < kPeerCount; ++p) {
    if (peers[p] && (!best || *peers[p] > *peers[*best])) best = p;
  }
  return best;
}

std::optional<double> Twin::ratio_to(std::size_t peer) const {
  if (!ours || !peers[peer] || *peers[peer] <= 0.0) return std::nullopt;
  return *ours / *peers[peer];
}

std::optional<double> Twin::ratio() const {
  const auto best = fastest_peer();
  return best ? ratio_to(*best) : std::nullopt;
}

std::vector<Twin> twins(const BenchmarkRun& run) {
  constexpr std::string_view kPrefix = "BM_Twin_";
  const auto ends_with = [](const std::string& s, const std::string& tail) {
    return s.size() > tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
  };
  std::map<std::string, Twin> by_name;
  for (const auto& [name, value] : run.items_per_second) {
    if (name.rfind(kPrefix, 0) != 0) continue;
    const std::string rest = name.substr(kPrefix.size());
    std::optional<double>* slot = nullptr;
    std::string function;
    if (ends_with(rest, "_ours")) {
      function = rest.substr(0, rest.size() - 5);
      slot = &by_name[function].ours;
    }
    for (std::size_t p = 0; p < kPeerCount && slot == nullptr; ++p) {
      const std::string tail = std::string("_") + kPeers[p].suffix;
      if (!ends_with(rest, tail)) continue;
      function = rest.substr(0, rest.size() - tail.size());
      slot = &by_name[function].peers[p];
    }
    if (slot == nullptr) continue;
    by_name[function].function = function;
    *slot = value;
  }
  std::vector<Twin> result;
  for (auto& [name, t] : by_name) result.push_back(t);
  return result;
}

std::string twins_table(const BenchmarkRun& run) {
  const std::vector<Twin> all = twins(run);
  std::string md = "| function (ours) | M calls/s | cv |";
  for (const Peer& p : kPeers) add(md, {" ÷ ", p.name, " |"});
  md += " fastest peer | its M calls/s | cv | ours ÷ fastest | ≥ 1.0 |\n|---|--:|--:|";
  for (std::size_t p = 0; p < kPeerCount; ++p) md += "--:|";
  md += "---|--:|--:|--:|---|\n";
  int misses = 0, measured = 0;
  std::string notes;
  for (const Twin& t : all) {
    const auto r = t.ratio();
    const auto best = t.fastest_peer();
    const bool miss = r && *r < 1.0;
    misses += miss ? 1 : 0;
    measured += r ? 1 : 0;
    add(md, {"| `", t.function, "` | ", mega(t.ours), " | ",
             cv_of(run, "BM_Twin_" + t.function + "_ours"), " |"});
    for (std::size_t p = 0; p < kPeerCount; ++p) {
      add(md, {" ", t.peers[p] ? times(t.ratio_to(p)) : "", " |"});
    }
    const std::string peer_bench =
        best ? "BM_Twin_" + t.function + "_" + kPeers[*best].suffix : std::string();
    add(md, {" ", best ? kPeers[*best].name : "(none)", " | ", best ? mega(t.peers[*best]) : "",
             " | ", best ? cv_of(run, peer_bench) : "", " | ", times(r), " | ",
             r ? (miss ? "**no**" : "yes") : "n/a", " |\n"});
    const std::string note = twin_note(t.function);
    if (miss && !note.empty()) {
      add(notes, {"- `", t.function, "` (", times(r), " ", kPeers[*best].name, "): ", note, "\n"});
    }
  }
  add(md, {"\n", std::to_string(all.size()), " functions, ", std::to_string(measured),
           " with a peer, ", std::to_string(misses), " below 1.0× their fastest peer.\n"});
  if (!notes.empty()) {
    md += "\nWhy each function below 1.0× is there (what the peer gives up, or is spared):\n\n" +
          notes;
  }
  return md;
}

// --- what a faster peer gives up -------------------------------------------------------

namespace {

// Spared by being header code: the same arithmetic, inlined into the caller's
// loop (and there often vectorized across calls), against our out-of-line call.
constexpr const char* kInlined =
    "the peer is header code, inlined into the caller's loop (where the compiler may also "
    "vectorize across calls); ours is an out-of-line call into libtransforms, by design "
    "(bench/README.md: no bodies in headers). Same arithmetic; the gap is the call.";

struct Note {
  const char* function;
  const char* text;
};

constexpr Note kNotes[] = {
    {"quat_conjugate", kInlined},
    {"quat_dot", kInlined},
    {"quat_multiply", kInlined},
    {"transpose", kInlined},
    {"determinant", kInlined},
    {"cross", kInlined},
    {"dot", kInlined},
    {"mat3_product", kInlined},
    {"rotate_by_matrix", kInlined},
    {"rotate_by_matrix_transpose", kInlined},
    {"quat_norm",
     "the peer's plain sqrt of the sum of squares overflows above 1.3e154 and underflows below "
     "1.5e-154; ours keeps the range check that makes it exact there (and is a call, the peer "
     "inlined)."},
    {"norm",
     "the peer's plain sqrt overflows above 1.3e154 and underflows below 1.5e-154; ours keeps "
     "the range check (and is a call, the peer inlined)."},
    {"normalize",
     "the peer divides by the plain norm (0 or inf at the ends of the range, NaN for a zero "
     "quaternion, where ours returns the documented identity); ours is a call, the peer "
     "inlined."},
    {"normalize3",
     "the peer divides by the plain norm (NaN for a zero vector, where ours returns the "
     "documented answer); ours is a call, the peer inlined."},
    {"quat_log",
     "glm's angle(q) * axis(q) gives an angle in [0, 2 pi) (not the shorter arc for w < 0) and an "
     "axis from 1 / sqrt(1 - w^2), which is (0, 0, 1) for any rotation below ~1e-8 rad "
     "(peer-accuracy.md measures both); ours takes the shorter arc with atan2, accurate for any "
     "tiny angle. Against MuJoCo's quat2Vel, the same promise, it is at least as fast."},
    {"slerp",
     "Eigen's and glm's are Shoemake's blend with the angle from acos(|a . b|): acos, then three "
     "independent sines, a shorter dependent chain than ours (norm, atan2, then sincos). The "
     "blend is less accurate (peer-accuracy.md: close pairs, pairs of opposite sign, half turns, "
     "extrapolation); written into our library it was nearly as fast as Eigen's (scratch A/B, "
     "in the commit log) but raised our errors for close pairs and for t outside [0, 1], so it "
     "was not taken."},
    {"angular_distance",
     "Eigen's 2 atan2(|v|, |w|) is our formula; the gap left is the call (Eigen inlines)."},
    {"quat_to_rpy",
     "glm's middle angle is asin of a clamped product, which loses half the digits near gimbal "
     "lock (peer-accuracy.md measures ours and glm's); it has no gimbal-lock rule either (ours: "
     "yaw 0, the rest in roll, q and -q the same angles)."},
    {"quat_to_euler_zyx",
     "Eigen starts from the matrix (given to it, not charged), for one fixed sequence; ours from "
     "the quaternion for any of the 24, with the middle angle from atan2 of two lengths (accurate "
     "next to gimbal lock) and the documented gimbal-lock and sign rules."},
    {"euler_to_quat_zyx",
     "Eigen's three AngleAxisd for one fixed sequence, inlined; ours takes any of the 24 "
     "sequences at run time (a call, a switch per axis)."},
    {"matrix_to_quat",
     "Eigen's and glm's do not normalize: a matrix orthonormal only to rounding gives a "
     "quaternion unit only to rounding, which every later product inherits; ours normalizes (as "
     "MuJoCo does: the documented promise), four squares, a square root and a division more, "
     "and is a call (the peer inlined)."},
    {"quat_exp",
     "the peer is the user's r / |r| into an angle-axis (no small-angle series, plain norm), "
     "inlined; ours is exact at r = 0 and finite for any finite r."},
    {"axis_angle_to_quat",
     "the peer inlined; ours returns the identity exactly for angle 0 (no -0.0) and is a call."},
    {"frame_transform_point",
     "Eigen's Isometry3d stores the 3x3 matrix: a point costs 9 multiplies, against 15 for our "
     "unit quaternion (4 numbers, renormalizable, what Frame promises)."},
    {"frame_transform_vector",
     "Eigen's Isometry3d stores the 3x3 matrix: 9 multiplies per vector against the "
     "quaternion's 15."},
    {"frame_compose",
     "Eigen's Isometry3d product is a 3x3 matrix product (vectorized, inlined); ours a Hamilton "
     "product and a quaternion rotation, no renormalization (frame.h)."},
    {"quat_to_matrix", kInlined},
    {"mul_quat_axis",
     "MuJoCo's mju_mulQuatAxis is the same product, also out of line: no promise between them; "
     "the difference is within this VM's run-to-run spread (compare the repeat run)."},
};

}  // namespace

std::string twin_note(const std::string& function) {
  for (const Note& n : kNotes) {
    if (function == n.function) return n.text;
  }
  return "";
}

// --- the roofline ----------------------------------------------------------------------

// rotate_pairs: reads q (4) and v (3), writes 3: 10 doubles = 80 bytes, 104
// moved with the written lines read first. The sandwich per pair (batch_kernels.inc):
// t = w v + u x v is 3 x (a multiply, two FMAs); v + 2 u x t is 3 x (a
// multiply, an FMA, an FMA for v + 2 (..)): 18 with FMA; without, 15
// multiplies and 15 adds. rotate_vectors (matrix): reads 3, writes 3: 48
// bytes, 72 moved; R v is 3 x (a multiply, two FMAs) = 9, without FMA 9
// multiplies and 6 adds (the sse2 peak, a 1:1 mix, overstates that limit).
const RooflinePath kRooflinePaths[2] = {
    {"rotate_pairs", "BM_RooflinePairs", 104.0, 80.0, 18, 30},
    {"rotate_vectors", "BM_RooflineVectors", 72.0, 48.0, 9, 15},
};

namespace {

constexpr double kTriadFootprintPerElement = 24.0;  // three arrays of doubles

std::string footprint_label(double bytes) {
  if (bytes < 1024.0 * 1024.0) return fixed(bytes / 1024.0, 0, " KiB");
  return fixed(bytes / (1024.0 * 1024.0), 0, " MiB");
}

}  // namespace

std::optional<double> dispatched_peak(const BenchmarkRun& run) {
  return lookup(run, "BM_PeakMultiplyAdd_" + context_line(run, "batch_kernel"));
}

std::vector<RooflinePoint> roofline(const BenchmarkRun& run) {
  std::vector<RooflinePoint> points;
  const auto peak = dispatched_peak(run);
  const Series triad = series(run, "BM_TriadBytes");
  if (!peak || triad.points.empty()) return points;
  const bool fma = context_line(run, "batch_kernel") != "sse2";
  for (const RooflinePath& path : kRooflinePaths) {
    for (const auto& [n, measured] : series(run, path.benchmark).points) {
      RooflinePoint p;
      p.path = path.path;
      p.n = n;
      p.measured = measured;
      p.footprint_bytes = path.footprint_per_item * static_cast<double>(n);
      p.compute_limit = *peak / (fma ? path.fma_instructions : path.sse2_instructions);
      // The triad measurement nearest in footprint (log scale).
      double best = 1e300;
      for (const auto& [elements, bytes_per_second] : triad.points) {
        const double footprint = kTriadFootprintPerElement * static_cast<double>(elements);
        const double distance = std::fabs(std::log(footprint / p.footprint_bytes));
        if (distance < best) {
          best = distance;
          p.memory_limit = bytes_per_second / path.bytes_per_item;
          p.triad_footprint = footprint;
        }
      }
      points.push_back(p);
    }
  }
  return points;
}

std::string roofline_table(const BenchmarkRun& run) {
  const std::vector<RooflinePoint> points = roofline(run);
  if (points.empty()) return "";
  std::string md = "\n#### Roofline: the batch paths against the machine's limits, same run\n\n";
  md +=
      "Peak: independent multiply-adds (`BM_PeakMultiplyAdd_<width>`), in FMA-class lane "
      "instructions per second (sse2 has no FMA: a multiply and an add are two). Memory: a "
      "triad `a[i] = b[i] + s c[i]` (`BM_TriadBytes`), 32 bytes moved per element (a store "
      "first reads its line: write-allocate).\n\n| width | G lane instructions/s |\n|---|--:|\n";
  for (const char* kernel : {"sse2", "avx2", "avx512"}) {
    const auto v = lookup(run, std::string("BM_PeakMultiplyAdd_") + kernel);
    if (!v) continue;
    const bool chosen = context_line(run, "batch_kernel") == kernel;
    add(md, {"| ", kernel, chosen ? " (dispatched)" : "", " | ", fixed(*v / 1e9, 1), " |\n"});
  }
  md += "\n| triad arrays | GB/s moved |\n|--:|--:|\n";
  for (const auto& [elements, v] : series(run, "BM_TriadBytes").points) {
    add(md, {"| ", footprint_label(kTriadFootprintPerElement * static_cast<double>(elements)),
             " | ", fixed(v / 1e9, 0), " |\n"});
  }
  md +=
      "\nEach path: compute limit = the dispatched width's peak ÷ its FMA-class instructions "
      "per item (rotate_pairs 18, rotate_vectors 9 with FMA; 30 and 15 without); memory "
      "limit = the triad's bandwidth at the nearest footprint ÷ the bytes it moves per item "
      "(104 per pair, 72 per vector, with write-allocate). Below 85%, the gap is the time "
      "per call beyond what the binding limit allows.\n\n";
  md +=
      "| path | N | arrays | M items/s | compute limit | memory limit (triad at) | binds | "
      "fraction | ≥ 85% | gap per call |\n|---|--:|--:|--:|--:|--:|---|--:|---|--:|\n";
  for (const RooflinePoint& p : points) {
    const bool met = p.fraction() >= 0.85;
    const double call_ns = 1e9 * static_cast<double>(p.n) / p.measured;
    const double limit_ns = 1e9 * static_cast<double>(p.n) / p.binding_limit();
    add(md, {"| `", p.path, "` | ", std::to_string(p.n), " | ", footprint_label(p.footprint_bytes),
             " | ", fixed(p.measured / 1e6, 0), " | ", fixed(p.compute_limit / 1e6, 0), " | ",
             fixed(p.memory_limit / 1e6, 0), " (", footprint_label(p.triad_footprint), ") | ",
             p.memory_bound() ? "memory" : "compute", " | ", fixed(100.0 * p.fraction(), 0, "%"),
             " | ", met ? "yes" : "**no**", " | ",
             met ? std::string() : fixed(call_ns - limit_ns, 0, " ns") + " of " + fixed(call_ns, 0, " ns"),
             " |\n"});
  }
  return md;
}

// --- the answers ------------------------------------------------------------------------

std::string answers_table(const BenchmarkRun& run) {
  std::string md = "#### The answers, from this run\n\n| question | answer |\n|---|--:|\n";
  const auto row = [&md](const std::string& question, const std::string& answer) {
    add(md, {"| ", question, " | ", answer, " |\n"});
  };
  const auto n_or_never = [](std::optional<std::int64_t> n) {
    return n ? std::to_string(*n) : std::string("never");
  };
  for (const CrossoverRow& c : kCrossovers) {
    const Series s = series(run, c.sandwich), m = series(run, c.matrix);
    if (s.points.empty() || m.points.empty()) continue;
    row(std::string("crossover N: ") + c.what, n_or_never(crossover(s, m)));
  }
  for (const Goal& g : goals(run)) {
    std::string verdict = "n/a";
    if (g.ratio) verdict = times(g.ratio) + (g.met() ? " (met)" : " (**missed**)");
    row("goal: " + g.description, verdict);
  }
  const std::vector<Twin> all = twins(run);
  if (!all.empty()) {
    std::string misses;
    int at_least = 0, measured = 0;
    for (const Twin& t : all) {
      const auto r = t.ratio();
      if (r) ++measured;
      if (r && *r >= 1.0) ++at_least;
      if (r && *r < 1.0)
        misses += (misses.empty() ? "" : ", ") + ("`" + t.function + "` " + times(r));
    }
    row("scalar functions at least as fast as their fastest peer (MuJoCo, Eigen, glm)",
        std::to_string(at_least) + " of " + std::to_string(measured) +
            (misses.empty() ? std::string() : "; below: " + misses));
  }
  row("batch kernel chosen at run time", context_line(run, "batch_kernel"));
  for (const RooflinePath& path : kRooflinePaths) {
    int at_least = 0, measured = 0;
    std::string below;
    for (const RooflinePoint& p : roofline(run)) {
      if (p.path != path.path || p.n < 256) continue;
      ++measured;
      if (p.fraction() >= 0.85) {
        ++at_least;
      } else {
        below += (below.empty() ? "" : ", ") + ("N = " + std::to_string(p.n) + " " +
                                                 fixed(100.0 * p.fraction(), 0, "%"));
      }
    }
    if (measured == 0) continue;
    row(std::string("roofline: `") + path.path + "` at ≥ 85% of its binding limit, N ≥ 256",
        std::to_string(at_least) + " of " + std::to_string(measured) + " N" +
            (below.empty() ? std::string() : "; below: " + below));
  }
  row("`rotate_vectors` SoA, N = 256, G vectors/s", giga(lookup(run, "BM_RotateVectorsSoa/256")));
  row("`rotate_pairs` SoA, 256 pairs, M pairs/s", mega(lookup(run, "BM_RotatePairsSoa/256")));
  row("`mju_rotVecQuat`, 256 pairs, M pairs/s", mega(lookup(run, "BM_MjuRotVecQuat/256")));
  row("Eigen `R * V`, N = 256, G vectors/s", giga(lookup(run, "BM_EigenMatrixProduct/256")));
  row("plain SoA loop built with `-march=native`, N = 256, G vectors/s",
      giga(lookup(run, "BM_PlainSoaLoopNative/256")));
  return md;
}

// --- the Markdown table --------------------------------------------------------------

// The build, the machine and the run.
std::string run_header(const BenchmarkRun& run, const std::string& label) {
  std::string md;
  md += "### Build: " + label + "\n\n";
  md += "- flags: `" + context_line(run, "transforms_cxx_flags") +
        "`; FMA available to the compiler: " + context_line(run, "fma_available") + "\n";
  md += "- machine: " + context_line(run, "cpu_model") + ", " + context_line(run, "num_cpus") +
        " CPUs (host " + context_line(run, "host_name") + "); compiler GCC " +
        context_line(run, "compiler") + "\n";
  md += "- run: " + context_line(run, "date") + ", load average at start " +
        context_line(run, "load_avg") + ", " + std::to_string(run.repetitions) +
        (run.repetitions == 1 ? " repetition" : " repetitions") +
        " (medians; cv = spread across them), seed " + context_line(run, "seed") +
        ", CPU affinity " + context_line(run, "cpus_allowed") + "\n\n";
  return md;
}

// One quaternion per vector: the stream of (rotation, vector) pairs.
std::string pairs_section(const BenchmarkRun& run) {
  std::string md;
  md += "#### One quaternion per vector: a stream of different (rotation, vector) pairs\n\n";
  md += "256 pairs stay in L1, 4096 in L2.\n\n";
  md +=
      "| path | benchmark | M pairs/s (256) | cv | × `mju_rotVecQuat` | M pairs/s (4096) | × "
      "`mju_rotVecQuat` |\n"
      "|---|---|--:|--:|--:|--:|--:|\n";
  for (const Described& row : kPairRows) {
    const std::string name = row.name;
    const std::string short_stream = name + "/256", long_stream = name + "/4096";
    if (!lookup(run, short_stream)) continue;
    add(md,
        {"| ", row.what, " | ", name, " | ", mega(lookup(run, short_stream)), " | ",
         cv_of(run, short_stream), " | ", times(ratio(run, short_stream, "BM_MjuRotVecQuat/256")),
         " | ", mega(lookup(run, long_stream)), " | ",
         times(ratio(run, long_stream, "BM_MjuRotVecQuat/4096")), " |\n"});
  }
  return md;
}

// One rotation, N = 256 vectors.
std::string one_rotation_section(const BenchmarkRun& run) {
  std::string md;
  md += "\n#### One rotation, N = 256 vectors\n\n";
  md += "| path | G vectors/s | cv | × Eigen `R * V` | × plain SoA loop |\n|---|--:|--:|--:|--:|\n";
  for (const Described& row : kSweepRows) {
    const std::string name = std::string(row.name) + "/256";
    if (!lookup(run, name)) continue;
    md += std::string("| ") + row.what + " | " + giga(lookup(run, name)) + " | " +
          cv_of(run, name) + " | " + times(ratio(run, name, "BM_EigenMatrixProduct/256")) + " | " +
          times(ratio(run, name, "BM_PlainSoaLoop/256")) + " |\n";
  }
  return md;
}

// The crossovers: from which N the matrix, built once, wins.
std::string crossover_section(const BenchmarkRun& run) {
  std::string md;
  md += "\n#### Crossover: from which N the matrix, built once, beats the sandwich per vector\n\n";
  md +=
      "Crossover: the first N where the matrix is at least as fast and stays so at the next two "
      "measured N.\n\n";
  md +=
      "| comparison | crossover N | first N where the matrix is ahead | matrix ÷ sandwich at N = 1 "
      "| at N = 256 |\n"
      "|---|--:|--:|--:|--:|\n";
  for (const CrossoverRow& row : kCrossovers) {
    const Series s = series(run, row.sandwich), m = series(run, row.matrix);
    if (s.points.empty() || m.points.empty()) continue;
    const auto n = crossover(s, m);
    const auto r1 = ratio(run, std::string(row.matrix) + "/1", std::string(row.sandwich) + "/1");
    const auto r256 =
        ratio(run, std::string(row.matrix) + "/256", std::string(row.sandwich) + "/256");
    const auto first = first_win(s, m);
    add(md,
        {"| ", row.what, " | ", n ? std::to_string(*n) : "never", " | ",
         first ? std::to_string(*first) : "never", " | ", times(r1), " | ", times(r256), " |\n"});
  }
  md += "\nThe library's `kMatrixCrossover` (kAuto's switch) is " +
        std::to_string(kMatrixCrossover) + ".\n";
  return md;
}

// Struct of arrays against array of Vec3.
std::string layout_section(const BenchmarkRun& run) {
  std::string md;
  md += "\n#### Layout: struct of arrays ÷ array of Vec3 (same function, same run)\n\n";
  md += "| N | `rotate_vectors` kAuto | kSandwich | kMatrix |\n|--:|--:|--:|--:|\n";
  for (const char* n : {"1", "16", "256", "4096", "65536"}) {
    const std::string s = std::string("/") + n;
    md += std::string("| ") + n + " | " +
          times(ratio(run, "BM_RotateVectorsSoa" + s, "BM_RotateVectorsAos" + s)) + " | " +
          times(ratio(run, "BM_RotateVectorsSoaSandwich" + s, "BM_RotateVectorsAosSandwich" + s)) +
          " | " +
          times(ratio(run, "BM_RotateVectorsSoaMatrix" + s, "BM_RotateVectorsAosMatrix" + s)) +
          " |\n";
  }
  add(md, {"| 256 pairs | `rotate_pairs`: ",
           times(ratio(run, "BM_RotatePairsSoa/256", "BM_RotatePairsAos/256")),
           " | | |\n| 4096 pairs | `rotate_pairs`: ",
           times(ratio(run, "BM_RotatePairsSoa/4096", "BM_RotatePairsAos/4096")), " | | |\n"});
  return md;
}

// Each batch kernel forced.
std::string kernels_section(const BenchmarkRun& run) {
  std::string md;
  md += "\n#### Batch kernels, each forced (`set_batch_kernel`), same run\n\n";
  md +=
      "| kernel | `rotate_pairs` SoA, 256: M pairs/s | × `mju_rotVecQuat` | 4096: × "
      "`mju_rotVecQuat` | `rotate_vectors` SoA, N = 256: G vectors/s | × Eigen `R * V` | × "
      "plain loop, `-march=native` |\n|---|--:|--:|--:|--:|--:|--:|\n";
  for (const char* kernel : {"sse2", "avx2", "avx512"}) {
    const std::string pairs = std::string("BM_RotatePairsSoa_") + kernel;
    const std::string one = std::string("BM_RotateVectorsSoa_") + kernel + "/256";
    if (!lookup(run, pairs + "/256") && !lookup(run, one)) continue;
    const bool chosen = context_line(run, "batch_kernel") == kernel;
    add(md, {"| ", kernel, chosen ? " (dispatched)" : "", " | ", mega(lookup(run, pairs + "/256")),
             " | ", times(ratio(run, pairs + "/256", "BM_MjuRotVecQuat/256")), " | ",
             times(ratio(run, pairs + "/4096", "BM_MjuRotVecQuat/4096")), " | ",
             giga(lookup(run, one)), " | ", times(ratio(run, one, "BM_EigenMatrixProduct/256")),
             " | ", times(ratio(run, one, "BM_PlainSoaLoopNative/256")), " |\n"});
  }
  return md;
}

// Issue 13's goals, from this run.
std::string goals_section(const BenchmarkRun& run) {
  std::string md;
  md += "\n#### Goals (issue 13), ratios from this run\n\n";
  md += "Batch kernel chosen at run time: " + context_line(run, "batch_kernel") + ".\n\n";
  md += "| goal | ours (fastest) | reference | ratio | verdict |\n|---|---|---|--:|---|\n";
  for (const Goal& g : goals(run)) {
    std::string verdict = "n/a";
    if (g.ratio) {
      verdict = g.met() ? "met" : "missed by " + fixed(100.0 * (1.0 - *g.ratio / g.target), 0, "%");
    }
    md += "| " + g.description + " | " + g.ours + " | " + g.reference + " | " + times(g.ratio) +
          " | " + verdict + " |\n";
  }
  return md;
}

// The whole sweep, every N.
std::string sweep_section(const BenchmarkRun& run) {
  std::string md;
  md += "\n#### The whole sweep, G vectors/s\n\n| benchmark |";
  std::vector<std::int64_t> axis;  // every N measured by any row
  for (const Described& row : kSweepRows) {
    for (const auto& [n, unused] : series(run, row.name).points) {
      static_cast<void>(unused);
      axis.push_back(n);
    }
  }
  std::sort(axis.begin(), axis.end());
  axis.erase(std::unique(axis.begin(), axis.end()), axis.end());
  for (std::int64_t n : axis) add(md, {" ", std::to_string(n), " |"});
  md += "\n|---|";
  for (std::size_t i = 0; i < axis.size(); ++i) md += "--:|";
  md += "\n";
  for (const Described& row : kSweepRows) {
    const Series s = series(run, row.name);
    if (s.points.empty()) continue;
    md += std::string("| ") + row.name + " |";
    for (std::int64_t n : axis) add(md, {" ", giga(s.at(n)), " |"});
    md += "\n";
  }
  return md;
}

std::string ratio_table(const BenchmarkRun& run, const std::string& label) {
  std::string md;
  md += run_header(run, label);
  md += answers_table(run) + "\n";
  if (!twins(run).empty()) {
    md += "#### Every scalar function against its peers (MuJoCo, Eigen, glm), per call\n\n";
    md +=
        "1024 different inputs per iteration (`twins*.cc`); ours out of line from the "
        "library, MuJoCo's from `libmujoco`, Eigen's and glm's inlined (header-only). "
        "A peer column is ours ÷ that peer; empty where the peer has no such function.\n\n";
    md += twins_table(run) + "\n";
  }
  md += pairs_section(run);
  md += one_rotation_section(run);
  md += crossover_section(run);
  md += layout_section(run);
  md += kernels_section(run);
  md += goals_section(run);
  md += sweep_section(run);
  md += roofline_table(run);
  return md;
}

}  // namespace transforms::bench
