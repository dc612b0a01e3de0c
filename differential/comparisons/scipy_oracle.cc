// A fourth oracle: scipy 1.10's Rotation (and scipy.linalg's expm / logm for
// SE(3)), through reference values that
// differential/scipy/scipy_reference.py writes at test time from a fixed seed
// (the CTest fixture differential_scipy_reference; never checked in). The
// file's path is in TRANSFORMS_SCIPY_REFERENCE.
//
// scipy is SCALAR-LAST: every quaternion read from the file goes through
// from_xyzw, every one compared is ours in [w, x, y, z]. scipy's algorithms
// are its own (from_euler composes elementary quaternions, as_euler works on
// the matrix with an arccos, from_matrix is Markley's method, mean uses
// LAPACK's eigh, Slerp goes through rotation vectors).
//
// The cases are the file's, not drawn by Sampler: --samples does not apply.
// The file's family names map onto the report's families as follows:
// uniform, gimbal_lock, near_pi, tiny_angle, axis_aligned, antipodal and
// identity and large_magnitude as named; a matrix's large_noise as large_magnitude; a mean's
// identical as identity, sign_flips as antipodal, tight_cluster as
// tiny_angle, wide as near_pi, weighted as uniform.
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "comparisons.h"
#include "transforms/transforms.h"

namespace transforms::diff {
namespace {

using nlohmann::json;
constexpr double kEps = std::numeric_limits<double>::epsilon();

// ---- the reference file ------------------------------------------------------------

struct Reference {
  json doc;
  std::map<std::string, const json*> sets;
  std::string library;
};

const Reference& reference() {
  static const Reference loaded = [] {
    Reference r;
    const char* path = std::getenv("TRANSFORMS_SCIPY_REFERENCE");
    if (path == nullptr || *path == '\0') {
      throw std::runtime_error(
          "TRANSFORMS_SCIPY_REFERENCE is not set: run through ctest (its fixture "
          "differential_scipy_reference writes the file), or run "
          "differential/scipy/scipy_reference.py --seed N --out FILE and point the variable at "
          "FILE");
    }
    std::ifstream in(path);
    if (!in) throw std::runtime_error(std::string("cannot read the scipy reference ") + path);
    r.doc = json::parse(in);
    for (const json& set : r.doc.at("sets")) r.sets[set.at("name").get<std::string>()] = &set;
    r.library = "scipy " + r.doc.at("scipy").get<std::string>();
    return r;
  }();
  return loaded;
}

Family family_of(const std::string& name) {
  static const std::map<std::string, Family> names{{"uniform", Family::kUniform},
                                                   {"gimbal_lock", Family::kGimbalLock},
                                                   {"near_pi", Family::kNearPi},
                                                   {"tiny_angle", Family::kTinyAngle},
                                                   {"axis_aligned", Family::kAxisAligned},
                                                   {"antipodal", Family::kAntipodal},
                                                   {"identity", Family::kIdentity},
                                                   {"large_noise", Family::kLargeMagnitude},
                                                   {"large_magnitude", Family::kLargeMagnitude},
                                                   {"identical", Family::kIdentity},
                                                   {"sign_flips", Family::kAntipodal},
                                                   {"tight_cluster", Family::kTinyAngle},
                                                   {"wide", Family::kNearPi},
                                                   {"weighted", Family::kUniform}};
  const auto it = names.find(name);
  if (it == names.end()) throw std::runtime_error("scipy reference: unknown family " + name);
  return it->second;
}

Quaternion xyzw(const json& v) {
  const std::array<double, 4> a{v.at(0).get<double>(), v.at(1).get<double>(), v.at(2).get<double>(),
                                v.at(3).get<double>()};
  return from_xyzw(a);
}
Vec3 vec3(const json& v, std::size_t first = 0) {
  return Vec3{v.at(first).get<double>(), v.at(first + 1).get<double>(),
              v.at(first + 2).get<double>()};
}

/// One case turned into a sample and both outputs.
struct Observation {
  Sample sample;
  std::vector<double> ours, oracle;
  double scale = 1.0;
  double allowance = 0.0;
};

using Observe = void (*)(const json& c, const std::string& seq, Observation& o);

struct SetSpec {
  std::string set = {};  ///< the set's name in the file, also the comparison's name
  std::string seq = {};  ///< the Euler sequence, if any
  const char* ours = "";
  const char* oracle = "";
  const char* output = "";
  Fields fields = {};
  Bound bound = kDefaultBound;
  bool up_to_sign = false;
  const char* note = "";
  Observe observe = nullptr;
};

Summary run_set(const SetSpec& spec, const RunConfig& config) {
  const auto start = std::chrono::steady_clock::now();
  const Reference& ref = reference();
  const auto it = ref.sets.find(spec.set);
  if (it == ref.sets.end()) throw std::runtime_error("scipy reference has no set " + spec.set);
  const std::string ours = spec.seq.empty() ? spec.ours : std::string(spec.ours) + " " + spec.seq;
  Accumulator acc(summary_header(spec.set.c_str(), ours.c_str(), spec.oracle, ref.library.c_str(),
                                 spec.output, spec.note, spec.fields, spec.bound, spec.up_to_sign,
                                 false, ref.doc.at("seed").get<std::uint64_t>()),
                  config.max_failures_kept);
  std::uint64_t index = 0;
  for (const json& c : it->second->at("cases")) {
    Observation o;
    o.sample.family = family_of(c.at("family").get<std::string>());
    o.sample.index = index++;
    spec.observe(c, spec.seq, o);
    acc.add(o.sample, o.ours, o.oracle, o.scale, o.allowance);
  }
  return acc.finish(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
}

std::vector<double> wxyz(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
std::vector<double> xyz(const Vec3& v) { return {v.x, v.y, v.z}; }

EulerSequence sequence(const std::string& name) { return EulerSequence::parse(name).value(); }

// ---- bounds --------------------------------------------------------------------

// scipy 1.10's as_euler takes the middle angle as arccos of a matrix entry
// (each entry of its transformed matrix carries a few eps of rounding), which
// loses accuracy as ~kArccosLoss / sin(middle) next to a singularity, and up
// to sqrt(kArccosLoss) at it (2.1e-8 measured at an exact lock); the outer
// angles it then derives inherit the same conditioning. Ours uses atan2 of
// lengths and is accurate there: the allowance is scipy's loss, not ours.
constexpr double kArccosLoss = 8 * kEps;

double arccos_allowance(const std::string& seq, double scipy_middle) {
  const bool proper = EulerSequence::parse(seq).value().proper();
  const double s = std::fabs(proper ? std::sin(scipy_middle) : std::cos(scipy_middle));
  return kArccosLoss / std::fmax(s, std::sqrt(kArccosLoss));
}

// scipy's from_matrix on a noisy matrix is Markley's method (a normalized
// column of the 4x4 matrix K): it equals the Frobenius-nearest rotation only
// for an exact rotation, and differs from it to first order in the noise.
// kMarkleyNoiseGain times the noise's Frobenius norm is allowed on top of
// rounding (measured worst: see differential/README.md); on noise-free cases
// the comparison is as tight as any other. The SVD comparison below is the
// tight check of nearest_rotation_quat.
constexpr double kMarkleyNoiseGain = 1.0;

// The mean is an eigenvector: either side's rounding moves it by ~eps / gap,
// the gap between the two largest eigenvalues per unit weight (in the file).
constexpr double kMeanGapLoss = 8 * kEps;

// SE(3) against scipy.linalg's expm / logm of the 4x4 twist matrix: Pade
// approximation with scaling and squaring, and inverse scaling and squaring,
// each accurate to a modest multiple of eps |T| (logm's squarings lose more,
// worst near a half turn, which the file keeps 2e-3 away). Frames are compared
// as [w, x, y, z, tx, ty, tz], the quaternion's sign matched to scipy's first
// (a sign flip is the same rotation; it must not flip the translation too),
// on the scale 1 + |translation|. kLinalgBound: measured worst ~1e-13 relative
// (see differential/README.md), allowed 1e-12, still 1e-3 of the smallest
// real bug (a wrong sign or a dropped term is O(|omega| |upsilon|)).
constexpr Bound kLinalgBound{.absolute = 1e-12, .relative = 1e-12, .unit_scale = 1.0};

Frame frame_of(const json& v, std::size_t first) {
  return Frame(normalize(xyzw(json::array({v[first], v[first + 1], v[first + 2], v[first + 3]}))),
               vec3(v, first + 4));
}

/// Frames a (in[0..6]) and b (in[7..13]) of a case, recorded in the sample as
/// (qa, va) and (qb, vb).
std::pair<Frame, Frame> frame_pair(const json& in, Sample& sample) {
  const Frame a = frame_of(in, 0), b = frame_of(in, 7);
  sample.qa = a.rotation();
  sample.va = a.translation();
  sample.qb = b.rotation();
  sample.vb = b.translation();
  return {a, b};
}

/// nearest_rotation_quat of the case's matrix against the oracle's [x, y, z, w].
void observe_nearest_rotation(const json& c, Observation& o) {
  for (std::size_t i = 0; i < 9; ++i) o.sample.m.m[i] = c.at("in").at(i);
  o.ours = wxyz(nearest_rotation_quat(o.sample.m));
  o.oracle = wxyz(xyzw(c.at("out")));
}

/// ours as [w, x, y, z, t]; the oracle's [x, y, z, w, t] as [w, x, y, z, t];
/// ours' quaternion sign matched to the oracle's.
void observe_frames(const Frame& ours, const json& out, Observation& o) {
  const Quaternion theirs = xyzw(out);
  Quaternion q = ours.rotation();
  if (q.w * theirs.w + q.x * theirs.x + q.y * theirs.y + q.z * theirs.z < 0.0) q = quat_negate(q);
  const Vec3 t = ours.translation();
  o.ours = {q.w, q.x, q.y, q.z, t.x, t.y, t.z};
  o.oracle = {theirs.w,
              theirs.x,
              theirs.y,
              theirs.z,
              out[4].get<double>(),
              out[5].get<double>(),
              out[6].get<double>()};
  o.scale = 1.0 + norm(vec3(out, 4));
}

// ---- the comparisons ---------------------------------------------------------------

void observe_from_euler(const json& c, const std::string& seq, Observation& o) {
  o.sample.va = vec3(c.at("in"));
  o.ours =
      wxyz(euler_to_quat(sequence(seq), EulerAngles{o.sample.va.x, o.sample.va.y, o.sample.va.z}));
  o.oracle = wxyz(xyzw(c.at("out")));
}

void observe_as_euler(const json& c, const std::string& seq, Observation& o) {
  o.sample.qa = xyzw(c.at("in"));
  const EulerAngles a = quat_to_euler(o.sample.qa, sequence(seq)).angles;
  const Vec3 theirs = vec3(c.at("out"));
  // The outer angles live on a circle: +pi and -pi are the same angle, and
  // rounding may put the two sides on either side of the cut. Ours is taken
  // as scipy's plus the wrapped difference.
  const auto near = [](double ours, double oracle) {
    return oracle + std::remainder(ours - oracle, 2.0 * std::numbers::pi);
  };
  o.ours = {near(a.first, theirs.x), a.second, near(a.third, theirs.z)};
  o.oracle = xyz(theirs);
  o.allowance = arccos_allowance(seq, theirs.y);
}

std::vector<SetSpec> euler_specs() {
  std::vector<SetSpec> specs;
  for (const EulerSequence s : all_euler_sequences()) {
    specs.push_back(SetSpec{.set = "scipy_from_euler_" + std::string(s.name()),
                            .seq = std::string(s.name()),
                            .ours = "euler_to_quat",
                            .oracle = "Rotation.from_euler(seq, angles).as_quat()",
                            .output = "[w, x, y, z] up to sign",
                            .fields = {.va = "angles"},
                            .up_to_sign = true,
                            .note = "scipy's [x, y, z, w] read with from_xyzw",
                            .observe = observe_from_euler});
  }
  for (const EulerSequence s : all_euler_sequences()) {
    specs.push_back(SetSpec{
        .set = "scipy_as_euler_" + std::string(s.name()),
        .seq = std::string(s.name()),
        .ours = "quat_to_euler",
        .oracle = "Rotation.from_quat(q).as_euler(seq)",
        .output = "(first, second, third) rad",
        .fields = {.qa = "q"},
        .note = "outer angles compared modulo 2 pi; scipy's arccos loss next to gimbal lock "
                "allowed (kArccosLoss); both put 0 in the third angle at lock",
        .observe = observe_as_euler});
  }
  return specs;
}

std::vector<SetSpec> other_specs() {
  return {
      SetSpec{.set = "scipy_from_rotvec",
              .ours = "quat_exp(r)",
              .oracle = "Rotation.from_rotvec(r).as_quat()",
              .output = "[w, x, y, z]",
              .fields = {.va = "r"},
              .observe =
                  [](const json& c, const std::string&, Observation& o) {
                    o.sample.va = vec3(c.at("in"));
                    o.ours = wxyz(quat_exp(o.sample.va));
                    o.oracle = wxyz(xyzw(c.at("out")));
                  }},
      SetSpec{.set = "scipy_as_rotvec",
              .ours = "quat_log(q)",
              .oracle = "Rotation.from_quat(q).as_rotvec()",
              .output = "(x, y, z)",
              .fields = {.qa = "q"},
              .observe =
                  [](const json& c, const std::string&, Observation& o) {
                    o.sample.qa = xyzw(c.at("in"));
                    o.ours = xyz(quat_log(o.sample.qa));
                    o.oracle = xyz(vec3(c.at("out")));
                  }},
      SetSpec{.set = "scipy_from_matrix_noisy",
              .ours = "nearest_rotation_quat(M)",
              .oracle = "Rotation.from_matrix(M).as_quat() (Markley)",
              .output = "[w, x, y, z] up to sign",
              .fields = {.m = "M"},
              .up_to_sign = true,
              .note = "Markley's method is not the Frobenius-nearest rotation on noisy input: "
                      "kMarkleyNoiseGain * |noise| allowed",
              .observe =
                  [](const json& c, const std::string&, Observation& o) {
                    observe_nearest_rotation(c, o);
                    o.allowance = kMarkleyNoiseGain * c.at("noise").get<double>();
                  }},
      SetSpec{.set = "numpy_svd_nearest_rotation",
              .ours = "nearest_rotation_quat(M)",
              .oracle = "U diag(1, 1, det) V^T from numpy.linalg.svd(M), then from_matrix",
              .output = "[w, x, y, z] up to sign",
              .fields = {.m = "M"},
              .up_to_sign = true,
              .note = "the tight check of the nearest rotation: LAPACK's SVD against our "
                      "eigenvector",
              .observe = [](const json& c, const std::string&,
                            Observation& o) { observe_nearest_rotation(c, o); }},
      SetSpec{.set = "scipy_mean",
              .ours = "quat_mean(q, weights)",
              .oracle = "Rotation.from_quat(q).mean(weights).as_quat()",
              .output = "[w, x, y, z] up to sign",
              .fields = {.qa = "q[0]", .qb = "q[1]", .s = "count"},
              .up_to_sign = true,
              .note = "2 to 8 rotations, signs flipped at random; the witness shows the first "
                      "two, the set's case of that index in the reference file has all; "
                      "kMeanGapLoss / gap allowed",
              .observe =
                  [](const json& c, const std::string&, Observation& o) {
                    std::vector<Quaternion> qs;
                    for (const json& q : c.at("in")) qs.push_back(xyzw(q));
                    std::vector<double> weights;
                    if (!c.at("weights").is_null())
                      weights = c.at("weights").get<std::vector<double>>();
                    o.sample.qa = qs.at(0);
                    o.sample.qb = qs.at(1);
                    o.sample.s = static_cast<double>(qs.size());
                    o.ours = wxyz(quat_mean(qs, weights));
                    o.oracle = wxyz(xyzw(c.at("out")));
                    o.allowance = kMeanGapLoss / c.at("gap").get<double>();
                  }},
      SetSpec{.set = "scipy_expm_frame_exp",
              .ours = "frame_exp(xi)",
              .oracle = "scipy.linalg.expm([[hat(omega), upsilon], [0, 0]])",
              .output = "[w, x, y, z, tx, ty, tz]",
              .fields = {.va = "omega", .vb = "upsilon"},
              .bound = kLinalgBound,
              .note = "Sophus' twist as a 4x4 matrix exponential; quaternion sign matched first",
              .observe =
                  [](const json& c, const std::string&, Observation& o) {
                    o.sample.va = vec3(c.at("in"));
                    o.sample.vb = vec3(c.at("in"), 3);
                    observe_frames(frame_exp(Twist{o.sample.va, o.sample.vb}), c.at("out"), o);
                  }},
      SetSpec{.set = "scipy_logm_frame_log",
              .ours = "frame_log(X)",
              .oracle = "real(scipy.linalg.logm(X)): (omega, upsilon)",
              .output = "(omega, upsilon)",
              .fields = {.qa = "rotation", .va = "translation"},
              .bound = kLinalgBound,
              .note = "rotations up to pi - 2e-3 (logm's branch is not unique at a half turn)",
              .observe =
                  [](const json& c, const std::string&, Observation& o) {
                    const Frame x = frame_of(c.at("in"), 0);
                    o.sample.qa = x.rotation();
                    o.sample.va = x.translation();
                    const Twist xi = frame_log(x);
                    o.ours = {xi.rotation.x,    xi.rotation.y,    xi.rotation.z,
                              xi.translation.x, xi.translation.y, xi.translation.z};
                    const json& out = c.at("out");
                    for (std::size_t i = 0; i < 6; ++i) o.oracle.push_back(out[i].get<double>());
                    o.scale = 1.0 + norm(o.sample.va);
                  }},
      SetSpec{.set = "scipy_expm_logm_interpolate",
              .ours = "interpolate(a, b, t)",
              .oracle = "a expm(t logm(a^-1 b)) (scipy.linalg)",
              .output = "[w, x, y, z, tx, ty, tz]",
              .fields = {.qa = "a.rotation",
                         .qb = "b.rotation",
                         .va = "a.translation",
                         .vb = "b.translation",
                         .s = "t"},
              .bound = kLinalgBound,
              .note = "relative rotations up to pi - 2e-3",
              .observe =
                  [](const json& c, const std::string&, Observation& o) {
                    const auto [a, b] = frame_pair(c.at("in"), o.sample);
                    o.sample.s = c.at("in")[14].get<double>();
                    observe_frames(interpolate(a, b, o.sample.s), c.at("out"), o);
                  }},
      SetSpec{.set = "numpy_solve_between",
              .ours = "a.between(b)",
              .oracle = "numpy.linalg.solve(A, B) (4x4 homogeneous matrices)",
              .output = "[w, x, y, z, tx, ty, tz]",
              .fields = {.qa = "a.rotation",
                         .qb = "b.rotation",
                         .va = "a.translation",
                         .vb = "b.translation"},
              .bound = kDifferentFormulaBound,
              .observe =
                  [](const json& c, const std::string&, Observation& o) {
                    const auto [a, b] = frame_pair(c.at("in"), o.sample);
                    observe_frames(a.between(b), c.at("out"), o);
                  }},
      SetSpec{.set = "scipy_slerp",
              .ours = "slerp(a, b, t)",
              .oracle = "Slerp([0, 1], Rotation.from_quat([a, b]))([t]).as_quat()",
              .output = "[w, x, y, z] up to sign",
              .fields = {.qa = "a", .qb = "b", .s = "t"},
              .up_to_sign = true,
              .note = "pairs exactly half a turn apart (|a . b| < 1e-9) not drawn: a tie",
              .observe =
                  [](const json& c, const std::string&, Observation& o) {
                    const json& in = c.at("in");
                    o.sample.qa = xyzw(json::array({in[0], in[1], in[2], in[3]}));
                    o.sample.qb = xyzw(json::array({in[4], in[5], in[6], in[7]}));
                    o.sample.s = in[8].get<double>();
                    o.ours = wxyz(slerp(o.sample.qa, o.sample.qb, o.sample.s));
                    o.oracle = wxyz(xyzw(c.at("out")));
                  }},
  };
}

}  // namespace

std::vector<Comparison> scipy_comparisons() {
  std::vector<SetSpec> specs = euler_specs();
  for (SetSpec& s : other_specs()) specs.push_back(std::move(s));
  std::vector<Comparison> all;
  for (const SetSpec& spec : specs) {
    all.emplace_back(spec.set, [spec](const RunConfig& config) { return run_set(spec, config); });
  }
  return all;
}

}  // namespace transforms::diff
