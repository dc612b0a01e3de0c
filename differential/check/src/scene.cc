#include "scene.h"

#include <mujoco/mujoco.h>

#include <cmath>

#include "checks.h"
#include "oracle.h"
#include "transforms_diff/samples.h"
#include "transforms_reference/scene.h"

namespace transforms::check {
namespace {

using Numbers = std::vector<double>;

void put(Numbers& out, const Quaternion& q) { out.insert(out.end(), {q.w, q.x, q.y, q.z}); }
void put(Numbers& out, const Vec3& v) { out.insert(out.end(), {v.x, v.y, v.z}); }

double max_diff(const double* a, const double* b, int n) {
  double m = 0.0;
  for (int i = 0; i < n; ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

// One sample of `name`; nullopt if it could not be computed.
using Selected = std::function<bool(std::string_view)>;

std::optional<Numbers> one(Implementation& impl, const Selected& selected, std::string_view name,
                           const Numbers& in) {
  if (!selected(name)) return std::nullopt;
  const FunctionSpec& f = *find_function(name);
  const CallResult call = impl.call(f, in, 1);
  if (call.kind != CallResult::Kind::kOk) return std::nullopt;
  return call.values;
}

}  // namespace

std::map<std::string, double> measure_scene(Implementation& impl, const Selected& selected) {
  const reference::ChapterScene scene = reference::chapter_scene();
  std::map<std::string, double> figures;
  Numbers tee;  // world_from_tee as (pos, quat)
  put(tee, scene.tee_origin_world);
  put(tee, scene.world_from_tee);

  // #1: the bar rotated into the world.
  Numbers in;
  put(in, scene.world_from_tee);
  put(in, scene.tee_long_axis_tee);
  double truth[4], pusher_tee[3];
  mju_rotVecQuat(truth, in.data() + 4, in.data());
  if (const auto got = one(impl, selected, "rotate_vector", in))
    figures["quat_convention"] = max_diff(got->data(), truth, 3);

  // The pusher in the tee frame, by MuJoCo (the truth the other two use).
  Numbers pusher_in = tee;
  put(pusher_in, scene.pusher_world);
  oracle(*find_function("frame_inverse_transform_point"), pusher_in.data(), pusher_tee);

  // #2: world_from_tee . tee_from_pusher, translation.
  Numbers compose_in = tee;
  compose_in.insert(compose_in.end(), pusher_tee, pusher_tee + 3);
  put(compose_in, scene.tee_from_pusher);
  double composed[7];
  oracle(*find_function("frame_compose"), compose_in.data(), composed);
  if (const auto got = one(impl, selected, "frame_compose", compose_in)) {
    figures["compose_order"] = max_diff(got->data(), composed, 3);
  }

  // #3: the pusher read in the tee frame.
  std::optional<Numbers> got = one(impl, selected, "frame_inverse_transform_point", pusher_in);
  if (!got) {
    if (const auto inverse = one(impl, selected, "frame_inverse", tee)) {
      Numbers through = *inverse;
      put(through, scene.pusher_world);
      got = one(impl, selected, "frame_transform_point", through);
    }
  }
  if (got) figures["point_vs_frame"] = max_diff(got->data(), pusher_tee, 3);
  return figures;
}

std::map<std::string, std::string> probe_component_order(Implementation& impl, std::uint64_t seed,
                                                         const Selected& selected) {
  constexpr int kProbeSamples = 64;
  // Every failure is well above this; agreement to rounding is well below.
  constexpr double kAgrees = 1e-9;
  static constexpr const char* kOrders[] = {"", "[x, y, z, w]", "[y, z, w, x]", "[z, w, x, y]"};
  std::map<std::string, std::string> explained;
  for (const FunctionSpec& f : all_functions()) {
    bool has_quat = false;
    for (const Argument& a : f.input_args()) has_quat |= a.shape == Shape::kQuat;
    if (!has_quat || !impl.provides(f.name) || !selected(f.name) || f.name == "normalize3_checked" ||
        is_euler(f))
      continue;
    Numbers inputs;
    for (int i = 0; i < kProbeSamples; ++i) {
      diff::Sampler s(seed, diff::stream_id("check/probe/" + std::string(f.name)),
                      static_cast<std::uint64_t>(i));
      for (const Argument& a : f.input_args()) {
        switch (a.shape) {
          case Shape::kQuat: put(inputs, s.uniform_rotation()); break;
          case Shape::kVec3: put(inputs, s.unit_vector()); break;
          case Shape::kScalar: inputs.push_back(s.uniform(0.1, 1.0)); break;
          case Shape::kMat3: {
            const Quaternion q = s.uniform_rotation();
            double m[9];
            const double qq[4] = {q.w, q.x, q.y, q.z};
            mju_quat2Mat(m, qq);
            inputs.insert(inputs.end(), m, m + 9);
            break;
          }
        }
      }
    }
    // Shift k feeds a'[i] = q[(i + k) % 4] and reads q[i] = answer[(i - k) % 4].
    const auto worst_for = [&](int k) -> double {
      Numbers fed = inputs;
      const int width = f.input_size();
      for (int s = 0; s < kProbeSamples; ++s) {
        int offset = s * width;
        for (const Argument& a : f.input_args()) {
          if (a.shape == Shape::kQuat) {
            for (int i = 0; i < 4; ++i)
              fed[static_cast<std::size_t>(offset + i)] =
                  inputs[static_cast<std::size_t>(offset + (i + k) % 4)];
          }
          offset += size_of(a.shape);
        }
      }
      const CallResult call = impl.call(f, fed, kProbeSamples);
      if (call.kind != CallResult::Kind::kOk) return std::numeric_limits<double>::infinity();
      double worst = 0.0;
      const int out_width = f.output_size();
      Numbers expected(static_cast<std::size_t>(out_width)),
          got(static_cast<std::size_t>(out_width));
      for (int s = 0; s < kProbeSamples; ++s) {
        oracle(f, inputs.data() + s * width, expected.data());
        const double* answer = call.values.data() + s * out_width;
        int offset = 0;
        for (const Argument& a : f.output_args()) {
          for (int i = 0; i < size_of(a.shape); ++i) {
            got[static_cast<std::size_t>(offset + i)] =
                a.shape == Shape::kQuat ? answer[offset + (i - k + 4) % 4] : answer[offset + i];
          }
          offset += size_of(a.shape);
        }
        if (f.name == "matrix_to_quat" || f.name == "quat_z_to_vec") {
          double dot = 0;
          for (int i = 0; i < 4; ++i)
            dot += got[static_cast<std::size_t>(i)] * expected[static_cast<std::size_t>(i)];
          if (dot < 0)
            for (double& x : got) x = -x;
        }
        const double d = max_diff(got.data(), expected.data(), out_width);
        worst = std::isnan(d) ? std::numeric_limits<double>::infinity() : std::max(worst, d);
      }
      return worst;
    };
    if (worst_for(0) <= kAgrees) continue;  // right as it is: nothing to explain
    for (int k = 1; k < 4; ++k) {
      if (worst_for(k) <= kAgrees) {
        explained[std::string(f.name)] = kOrders[k];
        break;
      }
    }
  }
  return explained;
}

}  // namespace transforms::check
