// nearest_rotation.h: any finite matrix has a unit nearest rotation (the
// checked variant agrees or says kNotUnique), the same bit for bit after a
// power-of-two scale; a non-finite one gives NaN (no Debug abort) and
// kNonFinite; matrix_to_quat_checked accepts only what it documents.
#include "fuzz_support.h"

namespace {

bool all_nan(const transforms::Quaternion& q) {
  return std::isnan(q.w) && std::isnan(q.x) && std::isnan(q.y) && std::isnan(q.z);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace transforms;
  using namespace transforms::fuzz;
  Input in(data, size);
  Mat3 m;
  bool finite_matrix = true;
  double largest = 0.0, smallest = std::numeric_limits<double>::infinity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      const double e = in.real();
      m(r, c) = e;
      finite_matrix = finite_matrix && std::isfinite(e);
      largest = std::fmax(largest, std::fabs(e));
      if (e != 0.0) smallest = std::fmin(smallest, std::fabs(e));
    }
  }
  const Quaternion q = nearest_rotation_quat(m);
  const Result<Quaternion> checked = nearest_rotation_checked(m);
  const Mat3 r = nearest_rotation(m);
  if (!finite_matrix) {
    FUZZ_CHECK(all_nan(q), "nearest_rotation_quat of a non-finite matrix is not NaN");
    for (const double e : r.row_major()) FUZZ_CHECK(std::isnan(e), "nearest_rotation not NaN");
    FUZZ_CHECK(!checked.ok() && checked.error().code == ErrorCode::kNonFinite,
               "nearest_rotation_checked did not say kNonFinite");
    FUZZ_CHECK(!matrix_to_quat_checked(m).ok(), "matrix_to_quat_checked accepted a non-finite one");
    return 0;
  }
  FUZZ_CHECK(made_unit(q), "nearest_rotation_quat of a finite matrix is not unit");
  FUZZ_CHECK(checked.ok() || checked.error().code == ErrorCode::kNotUnique,
             "nearest_rotation_checked: %s", checked.error().message.c_str());
  if (checked.ok()) FUZZ_CHECK(checked.value() == q, "checked differs from unchecked");
  // 2^k, k from a byte, limited so that every nonzero entry stays normal and
  // below DBL_MAX / 4: an exact scale, which must change nothing.
  if (largest > 0.0) {
    const int low = std::numeric_limits<double>::min_exponent - std::ilogb(smallest);
    const int high = std::numeric_limits<double>::max_exponent - 3 - std::ilogb(largest);
    if (low <= high) {
      const int k = std::clamp(static_cast<int>(in.byte()) * 8 - 1024, low, high);
      Mat3 scaled = m;
      for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) scaled(i, j) = std::ldexp(m(i, j), k);
      }
      FUZZ_CHECK(nearest_rotation_quat(scaled) == q, "M times 2^%d has another nearest rotation",
                 k);
    }
  }
  const Result<Quaternion> exact = matrix_to_quat_checked(m);
  if (exact.ok()) FUZZ_CHECK(made_unit(exact.value()), "matrix_to_quat_checked is not unit");
  return 0;
}
