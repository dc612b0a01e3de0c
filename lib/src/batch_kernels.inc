// The batch loops, written once and compiled into one table per instruction
// set: included (only) by batch_sse2.cc, batch_avx2.cc and batch_avx512.cc,
// each of which defines TRANSFORMS_BATCH_TABLE (the table's name),
// TRANSFORMS_BATCH_NAME (its name as a string) and TRANSFORMS_BATCH_ISA (a
// namespace for this copy of the loops) and sets its target before the
// include. No #pragma once: included once per file, on purpose.
//
// Plain loops over restrict-qualified arrays, written so that the compiler
// vectorizes them (GCC and Clang at -O2/-O3 do), for whatever vector width
// the file's target has. The in-place loops read a vector completely before
// writing it. The expressions keep the evaluation order of rotate_vector_fast
// and rotate_by_matrix(quat_to_matrix(q), v), so that where the target has no
// FMA (nothing to contract a * b + c into) the results are bit-identical to
// theirs; with FMA the compiler contracts (GCC by default), and they agree to
// rounding (lib/test/batch_test.cc states the bound).
//
// The loops are reached through the table, by pointer: never inlined into the
// caller, which would cost GCC 12 the restrict promise (measured in issue 6:
// half the speed of the same loop kept out of line).

namespace transforms::detail {
namespace TRANSFORMS_BATCH_ISA {
namespace {

// One rotation, its sandwich coefficients: t = w v + u x v, out = v + 2 u x t.
struct Sandwich {
  double w, ux, uy, uz;

  Sandwich(double qw, double qx, double qy, double qz) : w(qw), ux(qx), uy(qy), uz(qz) {}

  void apply(double vx, double vy, double vz, double& ox, double& oy, double& oz) const {
    const double tx = w * vx + uy * vz - uz * vy;
    const double ty = w * vy + uz * vx - ux * vz;
    const double tz = w * vz + ux * vy - uy * vx;
    ox = vx + 2.0 * (uy * tz - uz * ty);
    oy = vy + 2.0 * (uz * tx - ux * tz);
    oz = vz + 2.0 * (ux * ty - uy * tx);
  }
};

// One rotation matrix, its entries held in locals: quat_to_matrix's
// expressions in the same order (so bit-identical without FMA), computed here
// instead of calling it: the call and its 72-byte result passed through memory
// cost about as much as rotating several vectors (measured in issue 6).
struct Matrix {
  double r00, r01, r02, r10, r11, r12, r20, r21, r22;

  Matrix(double w, double x, double y, double z)
      : r00(1.0 - 2.0 * (y * y + z * z)),
        r01(2.0 * (x * y - w * z)),
        r02(2.0 * (x * z + w * y)),
        r10(2.0 * (x * y + w * z)),
        r11(1.0 - 2.0 * (x * x + z * z)),
        r12(2.0 * (y * z - w * x)),
        r20(2.0 * (x * z - w * y)),
        r21(2.0 * (y * z + w * x)),
        r22(1.0 - 2.0 * (x * x + y * y)) {}

  void apply(double vx, double vy, double vz, double& ox, double& oy, double& oz) const {
    ox = r00 * vx + r01 * vy + r02 * vz;
    oy = r10 * vx + r11 * vy + r12 * vz;
    oz = r20 * vx + r21 * vy + r22 * vz;
  }
};

// The one-rotation loops take the quaternion as four doubles (in registers)
// and build the operator inside: passed as a struct it went through memory
// (measured in issue 6: N = 1 at 20 ns against 8).
template <class Op>
void soa(double qw, double qx, double qy, double qz, std::size_t n, const double* __restrict vx,
         const double* __restrict vy, const double* __restrict vz, double* __restrict ox,
         double* __restrict oy, double* __restrict oz) {
  const Op op(qw, qx, qy, qz);
  for (std::size_t i = 0; i < n; ++i) op.apply(vx[i], vy[i], vz[i], ox[i], oy[i], oz[i]);
}

template <class Op>
void soa_in_place(double qw, double qx, double qy, double qz, std::size_t n, double* __restrict x,
                  double* __restrict y, double* __restrict z) {
  const Op op(qw, qx, qy, qz);
  for (std::size_t i = 0; i < n; ++i) {
    const double vx = x[i], vy = y[i], vz = z[i];
    op.apply(vx, vy, vz, x[i], y[i], z[i]);
  }
}

template <class Op>
void aos(double qw, double qx, double qy, double qz, std::size_t n, const Vec3* __restrict v,
         Vec3* __restrict out) {
  const Op op(qw, qx, qy, qz);
  for (std::size_t i = 0; i < n; ++i)
    op.apply(v[i].x, v[i].y, v[i].z, out[i].x, out[i].y, out[i].z);
}

template <class Op>
void aos_in_place(double qw, double qx, double qy, double qz, std::size_t n, Vec3* __restrict v) {
  const Op op(qw, qx, qy, qz);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 in = v[i];
    op.apply(in.x, in.y, in.z, v[i].x, v[i].y, v[i].z);
  }
}

// Many pairs: quaternion i on vector i, the operator built per element (for
// the matrix: asked for explicitly only, it loses; kept for measurement).
template <class Op>
void pairs_soa(std::size_t n, const double* __restrict qw, const double* __restrict qx,
               const double* __restrict qy, const double* __restrict qz,
               const double* __restrict vx, const double* __restrict vy,
               const double* __restrict vz, double* __restrict ox, double* __restrict oy,
               double* __restrict oz) {
  for (std::size_t i = 0; i < n; ++i) {
    const Op op(qw[i], qx[i], qy[i], qz[i]);
    op.apply(vx[i], vy[i], vz[i], ox[i], oy[i], oz[i]);
  }
}

template <class Op>
void pairs_soa_in_place(std::size_t n, const double* __restrict qw, const double* __restrict qx,
                        const double* __restrict qy, const double* __restrict qz,
                        double* __restrict x, double* __restrict y, double* __restrict z) {
  for (std::size_t i = 0; i < n; ++i) {
    const Op op(qw[i], qx[i], qy[i], qz[i]);
    const double vx = x[i], vy = y[i], vz = z[i];
    op.apply(vx, vy, vz, x[i], y[i], z[i]);
  }
}

template <class Op>
void pairs_aos(std::size_t n, const Quaternion* __restrict q, const Vec3* __restrict v,
               Vec3* __restrict out) {
  for (std::size_t i = 0; i < n; ++i) {
    const Op op(q[i].w, q[i].x, q[i].y, q[i].z);
    op.apply(v[i].x, v[i].y, v[i].z, out[i].x, out[i].y, out[i].z);
  }
}

template <class Op>
void pairs_aos_in_place(std::size_t n, const Quaternion* __restrict q, Vec3* __restrict v) {
  for (std::size_t i = 0; i < n; ++i) {
    const Op op(q[i].w, q[i].x, q[i].y, q[i].z);
    const Vec3 in = v[i];
    op.apply(in.x, in.y, in.z, v[i].x, v[i].y, v[i].z);
  }
}

}  // namespace
}  // namespace TRANSFORMS_BATCH_ISA

extern const BatchKernelTable TRANSFORMS_BATCH_TABLE;
const BatchKernelTable TRANSFORMS_BATCH_TABLE = {
    TRANSFORMS_BATCH_NAME,
    {TRANSFORMS_BATCH_ISA::soa<TRANSFORMS_BATCH_ISA::Sandwich>,
     TRANSFORMS_BATCH_ISA::soa<TRANSFORMS_BATCH_ISA::Matrix>},
    {TRANSFORMS_BATCH_ISA::soa_in_place<TRANSFORMS_BATCH_ISA::Sandwich>,
     TRANSFORMS_BATCH_ISA::soa_in_place<TRANSFORMS_BATCH_ISA::Matrix>},
    {TRANSFORMS_BATCH_ISA::aos<TRANSFORMS_BATCH_ISA::Sandwich>,
     TRANSFORMS_BATCH_ISA::aos<TRANSFORMS_BATCH_ISA::Matrix>},
    {TRANSFORMS_BATCH_ISA::aos_in_place<TRANSFORMS_BATCH_ISA::Sandwich>,
     TRANSFORMS_BATCH_ISA::aos_in_place<TRANSFORMS_BATCH_ISA::Matrix>},
    {TRANSFORMS_BATCH_ISA::pairs_soa<TRANSFORMS_BATCH_ISA::Sandwich>,
     TRANSFORMS_BATCH_ISA::pairs_soa<TRANSFORMS_BATCH_ISA::Matrix>},
    {TRANSFORMS_BATCH_ISA::pairs_soa_in_place<TRANSFORMS_BATCH_ISA::Sandwich>,
     TRANSFORMS_BATCH_ISA::pairs_soa_in_place<TRANSFORMS_BATCH_ISA::Matrix>},
    {TRANSFORMS_BATCH_ISA::pairs_aos<TRANSFORMS_BATCH_ISA::Sandwich>,
     TRANSFORMS_BATCH_ISA::pairs_aos<TRANSFORMS_BATCH_ISA::Matrix>},
    {TRANSFORMS_BATCH_ISA::pairs_aos_in_place<TRANSFORMS_BATCH_ISA::Sandwich>,
     TRANSFORMS_BATCH_ISA::pairs_aos_in_place<TRANSFORMS_BATCH_ISA::Matrix>},
};

}  // namespace transforms::detail
