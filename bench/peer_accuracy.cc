// bench_peer_accuracy: what a faster peer gives up, measured. For the functions
// where Eigen or glm is faster than ours (bench_report's twin table), the
// largest error of ours and of the peer against a long-double evaluation of
// the same mathematics, on seeded inputs (seed printed) in families that
// include the hard cases: close pairs, pairs of opposite sign, half turns,
// extrapolation; tiny and near-pi rotations; gimbal lock. Markdown on stdout
// (ci/bench.sh writes it to bench/results/peer-accuracy.md). Long double
// (x87, 64-bit mantissa) is 2^11 more precise than double: enough to measure
// errors of an ulp, not a correctly rounded reference (the accuracy suite's
// MPFR reference is that).
#include <Eigen/Geometry>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/quaternion.hpp>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <cstdio>
#include <random>
#include "transforms/transforms.h"
using namespace transforms;
using LD = long double;
constexpr double kEps = 0x1p-52;
struct QL { LD w, x, y, z; };
QL ld(const Quaternion& q) { return {q.w, q.x, q.y, q.z}; }
QL mul(const QL& a, const QL& b) {
  return {a.w*b.w - a.x*b.x - a.y*b.y - a.z*b.z, a.w*b.x + a.x*b.w + a.y*b.z - a.z*b.y,
          a.w*b.y - a.x*b.z + a.y*b.w + a.z*b.x, a.w*b.z + a.x*b.y - a.y*b.x + a.z*b.w};
}
QL conj(const QL& q) { return {q.w, -q.x, -q.y, -q.z}; }
QL slerp_ref(const Quaternion& a, const Quaternion& b, double t) {
  QL d = mul(conj(ld(a)), ld(b));
  if (d.w < 0) d = {-d.w, -d.x, -d.y, -d.z};
  LD s = std::sqrt(d.x*d.x + d.y*d.y + d.z*d.z);
  if (s == 0) return ld(a);
  LD th = std::atan2(s, d.w), st = std::sin(t * th) / s;
  return mul(ld(a), QL{std::cos(t * th), st * d.x, st * d.y, st * d.z});
}
LD unit_error(const Quaternion& q) {  // | |q| - 1 |, eps units
  const QL l = ld(q);
  return std::fabs(std::sqrt(l.w * l.w + l.x * l.x + l.y * l.y + l.z * l.z) - 1) / kEps;
}
LD qerr(const Quaternion& q, const QL& r) {  // max component error, eps units
  return std::fmax(std::fmax(std::fabs(q.w - r.w), std::fabs(q.x - r.x)), std::fmax(std::fabs(q.y - r.y), std::fabs(q.z - r.z))) / kEps;
}
constexpr std::uint64_t kAccuracySeed = 20261222;
std::mt19937_64 rng(kAccuracySeed);
double u01() { return uniform_unit_interval(rng); }
Vec3 rand_axis() { for (;;) { Vec3 v{2*u01()-1, 2*u01()-1, 2*u01()-1}; double n = norm(v); if (n > 0.1 && n < 1) return (1/n) * v; } }
Quaternion turn(double angle) { return axis_angle_to_quat(rand_axis(), angle); }
Quaternion neg(const Quaternion& q) { return {-q.w, -q.x, -q.y, -q.z}; }
int main() {
  constexpr int kN = 200000;
  const char* fam[] = {"random", "close (1e-1..1e-15 rad apart)", "close, b of the other sign (-b near a)", "near a half turn apart", "random, t in [-1, 2]"};
  std::printf("### What the faster peers give up, measured\n\n`bench_peer_accuracy` (bench/peer_accuracy.cc): largest error against a long-double "
              "evaluation of the same mathematics, in units of eps = 2^-52, %d inputs per family, seed %llu.\n\n",
              kN, static_cast<unsigned long long>(kAccuracySeed));
  std::printf("#### slerp: largest component error (and largest | |q| - 1 |)\n\n| family | ours | Eigen's slerp |\n|---|--:|--:|\n");
  for (int f = 0; f < 5; ++f) {
    LD worst = 0, worst_unit = 0, eigen_worst = 0, eigen_unit = 0;
    for (int i = 0; i < kN; ++i) {
      Quaternion a = random_unit_quaternion(rng), b;
      double t = u01();
      const double k = std::pow(10.0, -1.0 - 14.0 * u01());
      switch (f) {
        case 0: b = random_unit_quaternion(rng); break;
        case 1: b = quat_multiply(a, turn(k)); break;
        case 2: b = neg(quat_multiply(a, turn(k))); break;
        case 3: b = quat_multiply(a, turn(M_PI - k)); break;
        default: b = random_unit_quaternion(rng); t = 3 * u01() - 1; break;
      }
      const Quaternion q = slerp(a, b, t);
      const QL r = slerp_ref(a, b, t);
      worst = std::fmax(worst, qerr(q, r));
      worst_unit = std::fmax(worst_unit, unit_error(q));
      {
        const Eigen::Quaterniond e = Eigen::Quaterniond(a.w, a.x, a.y, a.z).slerp(t, Eigen::Quaterniond(b.w, b.x, b.y, b.z));
        const Quaternion qe{e.w(), e.x(), e.y(), e.z()};
        eigen_worst = std::fmax(eigen_worst, qerr(qe, r));
        eigen_unit = std::fmax(eigen_unit, unit_error(qe));
      }
    }
    std::printf("| %s | %.2Lf (%.2Lf) | %.2Lf (%.2Lf) |\n", fam[f], worst, worst_unit, eigen_worst, eigen_unit);
  }
  // quat_log and angular_distance: relative error of the vector / angle.
  std::printf("\n#### quat_log: largest relative error of the rotation vector; angular_distance: absolute error of the angle\n\n"
              "glm's twin is angle(q) * axis(q).\n\n| family | quat_log | glm angle * axis | angular_distance |\n|---|--:|--:|--:|\n");
  const char* lfam[] = {"random", "tiny (1e-1..1e-300 rad)", "near pi (pi - 1e-1..1e-15)", "random, w < 0"};
  for (int f = 0; f < 4; ++f) {
    LD worst = 0, worst_d = 0, glm_worst = 0;
    for (int i = 0; i < kN; ++i) {
      Quaternion q;
      switch (f) {
        case 0: q = random_unit_quaternion(rng); break;
        case 1: q = turn(std::pow(10.0, -1.0 - 299.0 * u01())); break;
        case 2: q = turn(M_PI - std::pow(10.0, -1.0 - 14.0 * u01())); break;
        default: q = random_unit_quaternion(rng); if (q.w > 0) q = neg(q); break;
      }
      const Vec3 r = quat_log(q);
      QL p = ld(q); if (p.w < 0) p = {-p.w, -p.x, -p.y, -p.z};
      const LD s = std::sqrt(p.x*p.x + p.y*p.y + p.z*p.z);
      const LD ang = 2 * std::atan2(s, p.w), f_ = s == 0 ? 0 : ang / s;
      const LD rx = f_ * p.x, ry = f_ * p.y, rz = f_ * p.z, rn = std::sqrt(rx*rx + ry*ry + rz*rz);
      if (rn > 0) {
        worst = std::fmax(worst, std::sqrt((r.x-rx)*(r.x-rx) + (r.y-ry)*(r.y-ry) + (r.z-rz)*(r.z-rz)) / rn / kEps);
        const glm::dvec3 g = glm::angle(glm::dquat(q.w, q.x, q.y, q.z)) * glm::axis(glm::dquat(q.w, q.x, q.y, q.z));
        glm_worst = std::fmax(glm_worst, std::sqrt((g.x-rx)*(g.x-rx) + (g.y-ry)*(g.y-ry) + (g.z-rz)*(g.z-rz)) / rn / kEps);
      }
      // angular_distance(a, a q) = the angle of q.
      const Quaternion a = random_unit_quaternion(rng);
      const Quaternion b = quat_multiply(a, q);
      QL d = mul(conj(ld(a)), ld(b));
      const LD ds = std::sqrt(d.x*d.x + d.y*d.y + d.z*d.z), dref = 2 * std::atan2(ds, std::fabs(d.w));
      worst_d = std::fmax(worst_d, std::fabs(angular_distance(a, b) - dref) / kEps);  // absolute: the angle of two nearly equal doubles is not relatively accurate from their difference, for any method
    }
    std::printf("| %s | %.2Lf | %.3Le | %.2Lf |\n", lfam[f], worst, glm_worst, worst_d);
  }
  // Euler: ZYX (Tait-Bryan) and ZYZ (proper); all angles, absolute, eps units;
  // near gimbal lock the middle angle only (the outer ones are ill-conditioned).
  std::printf("\n#### quat_to_euler: largest angle error (near gimbal lock: the middle angle, the outer ones being ill-conditioned there)\n\n"
              "glm's twin of the `xyz` (roll, pitch, yaw) decomposition is eulerAngles(q), its middle angle from asin.\n\n"
              "| sequence | family | ours | glm eulerAngles, middle angle |\n|---|---|--:|--:|\n");
  for (const char* name : {"ZYX", "ZYZ", "xyz"}) {
    const EulerSequence seq = EulerSequence::parse(name).value();
    for (int f = 0; f < 2; ++f) {
      LD worst = 0, glm_mid = 0;
      for (int i = 0; i < kN; ++i) {
        EulerAngles in{M_PI * (2 * u01() - 1), 0.0, M_PI * (2 * u01() - 1)};
        const double k = std::pow(10.0, -1.0 - 14.0 * u01());
        if (seq.proper()) in.second = f == 0 ? M_PI * u01() : (u01() < 0.5 ? k : M_PI - k);
        else in.second = f == 0 ? (M_PI / 2) * (2 * u01() - 1) : (u01() < 0.5 ? M_PI / 2 - k : -M_PI / 2 + k);
        const Quaternion q = euler_to_quat(seq, in);
        const EulerDecomposition e = quat_to_euler(q, seq);
        // Reference: the same mathematics in long double.
        QL c = ld(q);
        const LD lead = c.w != 0 ? c.w : c.x != 0 ? c.x : c.y != 0 ? c.y : c.z;
        if (lead < 0) c = {-c.w, -c.x, -c.y, -c.z};
        const bool intrinsic = seq.intrinsic();
        const int ii = static_cast<int>(seq.axis(intrinsic ? 0 : 2)), j = static_cast<int>(seq.axis(1)), kk = 3 - ii - j;
        const LD eps = (j - ii + 3) % 3 == 1 ? 1 : -1;
        auto comp = [&](int ax) { return ax == 0 ? c.x : ax == 1 ? c.y : c.z; };
        LD A = c.w, B = comp(ii), C = comp(j), D = comp(kk);
        if (!seq.proper()) { const LD w = A, qi = B, qj = C, qk = D; A = w - qj; B = qi - eps * qk; C = qj + w; D = qk + eps * qi; }
        const LD beta = 2 * std::atan2(std::sqrt(C*C + D*D), std::sqrt(A*A + B*B));
        LD middle = seq.proper() ? beta : beta - M_PIl / 2;
        worst = std::fmax(worst, std::fabs(e.angles.second - middle) / kEps);
        if (f == 0 && !e.gimbal_lock) {
          const LD hs = std::atan2(B, A), hd = std::atan2(eps * D, C);
          LD al = hs + hd, ga = hs - hd;
          if (!seq.proper()) ga = -eps * ga;
          auto wrap = [](LD x) { return x > M_PIl ? x - 2 * M_PIl : x < -M_PIl ? x + 2 * M_PIl : x; };
          al = wrap(al); ga = wrap(ga);
          const LD first = intrinsic ? al : ga, third = intrinsic ? ga : al;
          LD d1 = std::fabs(e.angles.first - first), d3 = std::fabs(e.angles.third - third);
          d1 = std::fmin(d1, std::fabs(d1 - 2 * M_PIl)); d3 = std::fmin(d3, std::fabs(d3 - 2 * M_PIl));
          worst = std::fmax(worst, std::fmax(d1, d3) / kEps);
        }
        if (std::string_view(name) == "xyz") {
          const glm::dvec3 g = glm::eulerAngles(glm::dquat(q.w, q.x, q.y, q.z));
          glm_mid = std::fmax(glm_mid, std::fabs(g.y - middle) / kEps);
        }
      }
      std::printf("| %s | %s | %.2Lf | %s |\n", name, f == 0 ? "random" : "near gimbal lock (1e-1..1e-15 rad)", worst,
                  std::string_view(name) == "xyz" ? std::to_string(static_cast<double>(glm_mid)).c_str() : "");
    }
  }
  return 0;
}
