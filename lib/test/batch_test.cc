#include "transforms/batch.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <ostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "expect.h"

namespace transforms {

// Test parameters print by name.
void PrintTo(BatchKernel kernel, std::ostream* os) { *os << batch_kernel_name(kernel); }

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// How far two correct evaluations of one rotation may differ, relative to |v|.
// Each is within about 8 eps |v| of the exact rotation: the sandwich rounds
// w v + u x v (3 roundings per component, |t| <= |v|) and then v + 2 u x t
// (3 more); the matrix rounds each entry (~3) and then a 3-term dot product
// (3 more). Two of them: 16 eps |v|. A wrong sign, a swapped component or a
// wrong factor is off by O(|v|) and trips it by ~10^15.
constexpr double kAgreementTol = 16 * kEps;

// Without hardware FMA in the target the compiler cannot contract a * b + c,
// so the batch kernels, which keep the formulas and evaluation order of
// rotate_vector_fast and rotate_by_matrix, must reproduce them bit for bit:
// the sse2 kernel of a build without FMA (the default build). The avx2 and
// avx512 kernels have FMA, and so does every kernel of a build with it (e.g.
// -DTRANSFORMS_NATIVE=ON, i.e. -march=native): GCC contracts by default,
// possibly differently in a vectorized loop than in the scalar function, and
// only agreement to rounding (kAgreementTol) is required.
#if defined(__FP_FAST_FMA)
constexpr bool kBuildMayContract = true;
#else
constexpr bool kBuildMayContract = false;
#endif

bool may_contract() { return kBuildMayContract || batch_kernel() != BatchKernel::kSse2; }

// Same result as the scalar function: bit for bit where contraction is
// impossible, to rounding otherwise.
void expect_same_bits_unless_contracted(const Vec3& actual, const Vec3& expected, double scale) {
  if (may_contract()) {
    expect_near(actual, expected, kAgreementTol * scale);
  } else {
    EXPECT_EQ(actual, expected);
  }
}

// Stopping at the first failure: the loops over vectors return after one. A wrong
// formula is wrong for nearly every vector, and thousands of messages per test
// (26 MB for one test, measured in issue 6) cost the mutation suite, which runs
// this suite once per mutant and kernel, seconds and its output limit.

// Replayable random cases: the seed is printed, and is fixed.
constexpr std::uint64_t kSeed = 0x6261746368;  // "batch"

struct Cases {
  std::vector<Quaternion> rotations;
  std::vector<Vec3> vectors;
};

double uniform_symmetric(std::mt19937_64& rng) { return 2.0 * uniform_unit_interval(rng) - 1.0; }

// Hard rotations and vectors first, then random ones; the two lists have the
// same length so they also serve as pairs.
Cases make_cases(std::size_t random_count) {
  std::printf("batch_test: seed %llu\n", static_cast<unsigned long long>(kSeed));
  std::mt19937_64 rng(kSeed);
  Cases c;
  const Vec3 diagonal = normalize3(Vec3{1, 1, 1});
  c.rotations = {
      Quaternion::identity(),
      quat_negate(Quaternion::identity()),      // the same rotation, antipodal
      axis_angle_to_quat(Vec3{0, 0, 1}, 1e-9),  // tiny angle: cos(angle/2) == 1 to double accuracy
      axis_angle_to_quat(diagonal, pi - 1e-9),  // near a half turn, w ~ 5e-10
      Quaternion{0, 1, 0, 0},                   // exact half turn about x
      axis_angle_to_quat(Vec3{0, 1, 0}, pi / 2),              // axis-aligned quarter turn
      quat_negate(axis_angle_to_quat(diagonal, 2 * pi / 3)),  // w < 0
      yaw_quaternion(-0.7),
  };
  c.vectors = {
      Vec3{0, 0, 0},
      Vec3{1, 0, 0},
      Vec3{0, -1, 0},
      Vec3{0, 0, 1},
      Vec3{1e150, -2e150, 3e150},
      Vec3{1e-150, 2e-150, -3e-150},
      Vec3{0.3, -0.2, 0.9},
      Vec3{-5, 7, 11},
  };
  for (std::size_t i = 0; i < random_count; ++i) {
    c.rotations.push_back(random_unit_quaternion(rng));
    c.vectors.push_back(
        Vec3{uniform_symmetric(rng), uniform_symmetric(rng), uniform_symmetric(rng)});
  }
  return c;
}

constexpr BatchMethod kAllMethods[] = {BatchMethod::kAuto, BatchMethod::kSandwich,
                                       BatchMethod::kMatrix};

std::string method_name(BatchMethod m) {
  switch (m) {
    case BatchMethod::kAuto: return "kAuto";
    case BatchMethod::kSandwich: return "kSandwich";
    case BatchMethod::kMatrix: return "kMatrix";
  }
  return "?";
}

// The chapter's sandwich literally, two Hamilton products: a formula no batch
// kernel shares (rotate_vector itself now evaluates the kernels' expansion).
Vec3 literal_sandwich(const Quaternion& q, const Vec3& v) {
  return quat_multiply(quat_multiply(q, Quaternion{0.0, v.x, v.y, v.z}), quat_conjugate(q)).vec();
}

// The message must name the problem; the output must be untouched.
template <class F>
void expect_invalid_argument(F&& f, const std::string& fragment) {
  try {
    f();
    ADD_FAILURE() << "expected std::invalid_argument mentioning \"" << fragment << "\"";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

// --- every kernel ------------------------------------------------------------------
// Each batch test runs once per kernel (sse2, avx2, avx512), forced with
// set_batch_kernel; a kernel this CPU cannot run is reported as skipped.

constexpr BatchKernel kAllKernels[] = {BatchKernel::kSse2, BatchKernel::kAvx2,
                                       BatchKernel::kAvx512};

class EveryKernel : public ::testing::TestWithParam<BatchKernel> {
 protected:
  void SetUp() override {
    if (!batch_kernel_supported(GetParam())) {
      GTEST_SKIP() << "this CPU cannot run " << batch_kernel_name(GetParam());
    }
    set_batch_kernel(GetParam());
    ASSERT_EQ(batch_kernel(), GetParam());
  }
  void TearDown() override { set_batch_kernel(BatchKernel::kAuto); }
};

std::string kernel_name(const ::testing::TestParamInfo<BatchKernel>& info) {
  return batch_kernel_name(info.param);
}

class RotateVectorsTest : public EveryKernel {};
class RotatePairsTest : public EveryKernel {};
INSTANTIATE_TEST_SUITE_P(Kernel, RotateVectorsTest, ::testing::ValuesIn(kAllKernels), kernel_name);
INSTANTIATE_TEST_SUITE_P(Kernel, RotatePairsTest, ::testing::ValuesIn(kAllKernels), kernel_name);

// checks: batch.kernel_name, batch.kernel_supported
TEST(BatchKernelTest, NamesAndTheAlwaysAvailable) {
  EXPECT_STREQ(batch_kernel_name(BatchKernel::kAuto), "auto");
  EXPECT_STREQ(batch_kernel_name(BatchKernel::kSse2), "sse2");
  EXPECT_STREQ(batch_kernel_name(BatchKernel::kAvx2), "avx2");
  EXPECT_STREQ(batch_kernel_name(BatchKernel::kAvx512), "avx512");
  EXPECT_TRUE(batch_kernel_supported(BatchKernel::kAuto));
  EXPECT_TRUE(batch_kernel_supported(BatchKernel::kSse2));
  EXPECT_NE(batch_kernel(), BatchKernel::kAuto);
  // The wider kernels need the narrower one's features too.
  if (batch_kernel_supported(BatchKernel::kAvx512)) {
    EXPECT_TRUE(batch_kernel_supported(BatchKernel::kAvx2));
  }
}

TEST(BatchKernelTest, DefaultIsTheWidestSupported) {
  if (std::getenv("TRANSFORMS_BATCH_KERNEL") != nullptr) {
    GTEST_SKIP() << "TRANSFORMS_BATCH_KERNEL is set (BatchKernelEnvTest checks it)";
  }
  set_batch_kernel(BatchKernel::kAuto);
  BatchKernel widest = BatchKernel::kSse2;
  for (BatchKernel k : kAllKernels) {
    if (batch_kernel_supported(k)) widest = k;
  }
  EXPECT_EQ(batch_kernel(), widest) << "chose " << batch_kernel_name(batch_kernel());
  std::printf("batch_test: default kernel %s\n", batch_kernel_name(batch_kernel()));
}

// "sse2, avx2": the kernels this CPU runs, narrowest first, as the refusals list them.
std::string supported_kernels() {
  std::string list;
  for (BatchKernel k : kAllKernels) {
    if (!batch_kernel_supported(k)) continue;
    list += (list.empty() ? "" : ", ") + std::string(batch_kernel_name(k));
  }
  return list;
}

// Where every kernel runs (AVX-512 here), this skips: the ctest entry
// unit_batch_test_without_avx512 runs it on valgrind's CPU, which has none.
// checks: batch.set_kernel
TEST(BatchKernelTest, ForcingAnUnsupportedKernelThrowsAndChangesNothing) {
  set_batch_kernel(BatchKernel::kSse2);
  int unsupported = 0;
  for (BatchKernel k : kAllKernels) {
    if (batch_kernel_supported(k)) continue;
    ++unsupported;
    expect_invalid_argument([k] { set_batch_kernel(k); },
                            std::string("transforms::set_batch_kernel: this CPU cannot run ") +
                                batch_kernel_name(k) + " (it can: " + supported_kernels() + ")");
    EXPECT_EQ(batch_kernel(), BatchKernel::kSse2);
  }
  set_batch_kernel(BatchKernel::kAuto);
  if (unsupported == 0) GTEST_SKIP() << "this CPU runs every kernel";
}

// Documented for a value cast from an integer outside the enum (a scoped enum
// holds any int): no name but "?", never supported, and forcing it is refused
// by name, not as a kernel this CPU lacks.
// checks: batch.kernel_name, batch.kernel_supported, batch.set_kernel
TEST(BatchKernelTest, AValueOutsideTheEnum) {
  constexpr auto kStray = static_cast<BatchKernel>(7);
  EXPECT_STREQ(batch_kernel_name(kStray), "?");
  EXPECT_FALSE(batch_kernel_supported(kStray));
  set_batch_kernel(BatchKernel::kSse2);
  expect_invalid_argument([] { set_batch_kernel(kStray); },
                          "transforms::set_batch_kernel: 7 is not a BatchKernel");
  EXPECT_EQ(batch_kernel(), BatchKernel::kSse2);
  set_batch_kernel(BatchKernel::kAuto);
}

// Run by CTest with TRANSFORMS_BATCH_KERNEL set (unit_batch_kernel_env_*): the
// variable chooses the kernel, or, naming none this CPU can run, makes
// batch_kernel() and every batch call throw naming the variable and its value.
// checks: batch.kernel_env, batch.kernel_env_bad
TEST(BatchKernelEnvTest, TheVariableChoosesTheKernel) {
  const char* value = std::getenv("TRANSFORMS_BATCH_KERNEL");
  if (value == nullptr) GTEST_SKIP() << "TRANSFORMS_BATCH_KERNEL is not set";
  const std::string wanted(value);
  std::printf("batch_test: TRANSFORMS_BATCH_KERNEL=%s\n", value);
  set_batch_kernel(BatchKernel::kAuto);  // the default choice, which reads it
  std::optional<BatchKernel> named;
  for (BatchKernel k :
       {BatchKernel::kAuto, BatchKernel::kSse2, BatchKernel::kAvx2, BatchKernel::kAvx512}) {
    if (wanted == batch_kernel_name(k)) named = k;
  }
  if (named && batch_kernel_supported(*named)) {
    // (unit_batch_kernel_env_avx512_without_avx512 fails on this line's output:
    // there the variable names a kernel the CPU lacks.)
    std::printf("batch_test: the variable's kernel runs here\n");
    if (*named == BatchKernel::kAuto) {
      EXPECT_NE(batch_kernel(), BatchKernel::kAuto);
    } else {
      EXPECT_EQ(batch_kernel(), *named) << "chose " << batch_kernel_name(batch_kernel());
    }
    return;
  }
  const std::string fragment =
      "transforms: TRANSFORMS_BATCH_KERNEL=" + wanted + ": " +
      (named ? "this CPU cannot run it (it can: " + supported_kernels() + ")"
             : std::string("no such batch kernel (auto, sse2, avx2 or avx512)"));
  expect_invalid_argument([] { batch_kernel(); }, fragment);
  std::vector<Vec3> v(1), out(1);
  expect_invalid_argument([&] { rotate_vectors(Quaternion::identity(), v, out); }, fragment);
  // Forcing a kernel still works, and is what a program that cannot fix its
  // environment does.
  set_batch_kernel(BatchKernel::kSse2);
  EXPECT_EQ(batch_kernel(), BatchKernel::kSse2);
  set_batch_kernel(BatchKernel::kAuto);
}

// --- one rotation, many vectors ---------------------------------------------------

TEST_P(RotateVectorsTest, YawQuarterTurnEveryMethodAndLayout) {
  // +90 degrees about z: x -> y, y -> -x, z fixed. Every method, both layouts.
  const Quaternion q = yaw_quaternion(pi / 2);
  const std::vector<Vec3> in = {Vec3{1, 0, 0}, Vec3{0, 1, 0}, Vec3{0, 0, 2}};
  const std::vector<Vec3> expected = {Vec3{0, 1, 0}, Vec3{-1, 0, 0}, Vec3{0, 0, 2}};
  for (BatchMethod m : kAllMethods) {
    SCOPED_TRACE(method_name(m));
    std::vector<Vec3> out(3);
    rotate_vectors(q, in, out, m);
    const Vec3Arrays in_soa = Vec3Arrays::from_vec3s(in);
    Vec3Arrays out_soa(3);
    rotate_vectors(q, in_soa.view(), out_soa.view(), m);
    for (std::size_t i = 0; i < 3; ++i) {
      expect_near(out[i], expected[i], 2 * kUnitTol);
      expect_near(out_soa.get(i), expected[i], 2 * kUnitTol);
    }
  }
}

// checks: batch.fma_agreement
TEST_P(RotateVectorsTest, AgreesWithTheChaptersSandwich) {
  // The reference is the literal sandwich, two Hamilton products: a formula
  // the batch does not share, so a bug common to both batch methods still shows.
  const Cases c = make_cases(200);
  for (const Quaternion& q : c.rotations) {
    for (BatchMethod m : kAllMethods) {
      SCOPED_TRACE(method_name(m));
      Vec3Arrays out(c.vectors.size());
      rotate_vectors(q, Vec3Arrays::from_vec3s(c.vectors).view(), out.view(), m);
      std::vector<Vec3> out_aos(c.vectors.size());
      rotate_vectors(q, c.vectors, out_aos, m);
      for (std::size_t i = 0; i < c.vectors.size(); ++i) {
        if (HasFailure()) return;  // stop at the first failure (see above)
        const Vec3 expected = literal_sandwich(q, c.vectors[i]);
        const double tol = kAgreementTol * norm(c.vectors[i]);
        expect_near(out.get(i), expected, tol);
        expect_near(out_aos[i], expected, tol);
      }
    }
  }
}

// checks: batch.sse2_bits
TEST_P(RotateVectorsTest, SandwichIsRotateVectorFastMatrixIsRotateByMatrix) {
  const Cases c = make_cases(200);
  const Vec3Arrays in = Vec3Arrays::from_vec3s(c.vectors);
  for (const Quaternion& q : c.rotations) {
    Vec3Arrays sandwich(in.size()), matrix(in.size());
    std::vector<Vec3> sandwich_aos(in.size()), matrix_aos(in.size());
    rotate_vectors(q, in.view(), sandwich.view(), BatchMethod::kSandwich);
    rotate_vectors(q, in.view(), matrix.view(), BatchMethod::kMatrix);
    rotate_vectors(q, c.vectors, sandwich_aos, BatchMethod::kSandwich);
    rotate_vectors(q, c.vectors, matrix_aos, BatchMethod::kMatrix);
    const Mat3 r = quat_to_matrix(q);
    for (std::size_t i = 0; i < in.size(); ++i) {
      if (HasFailure()) return;  // stop at the first failure (see above)
      const double scale = norm(c.vectors[i]);
      expect_same_bits_unless_contracted(sandwich.get(i), rotate_vector_fast(q, c.vectors[i]),
                                         scale);
      expect_same_bits_unless_contracted(sandwich_aos[i], rotate_vector_fast(q, c.vectors[i]),
                                         scale);
      expect_same_bits_unless_contracted(matrix.get(i), rotate_by_matrix(r, c.vectors[i]), scale);
      expect_same_bits_unless_contracted(matrix_aos[i], rotate_by_matrix(r, c.vectors[i]), scale);
    }
  }
}

// checks: batch.auto_crossover
TEST_P(RotateVectorsTest, AutoTakesTheMatrixFromTheCrossoverOn) {
  // kAuto must give exactly the forced method's bits (same kernel) for each n.
  // That can only fail if the two methods differ, so the batch is made of
  // vectors on which they do (about half do, in the last bit).
  const Cases c = make_cases(200);
  const Vec3Arrays all = Vec3Arrays::from_vec3s(c.vectors);
  const Quaternion q = c.rotations.back();
  Vec3Arrays s_all(all.size()), m_all(all.size());
  rotate_vectors(q, all.view(), s_all.view(), BatchMethod::kSandwich);
  rotate_vectors(q, all.view(), m_all.view(), BatchMethod::kMatrix);
  std::vector<Vec3> picked;
  for (std::size_t i = 0; i < all.size() && picked.size() < kMatrixCrossover + 1; ++i) {
    if (!(s_all.get(i) == m_all.get(i))) picked.push_back(all.get(i));
  }
  ASSERT_EQ(picked.size(), kMatrixCrossover + 1) << "need vectors on which the methods differ";

  for (std::size_t n = 1; n <= kMatrixCrossover + 1; ++n) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const Vec3Arrays in = Vec3Arrays::from_vec3s(std::span<const Vec3>(picked.data(), n));
    Vec3Arrays automatic(n), forced(n);
    rotate_vectors(q, in.view(), automatic.view(), BatchMethod::kAuto);
    rotate_vectors(q, in.view(), forced.view(),
                   n >= kMatrixCrossover ? BatchMethod::kMatrix : BatchMethod::kSandwich);
    // The array-of-Vec3 kernels are separate code: compared with their own forced run.
    const std::span<const Vec3> in_aos(picked.data(), n);
    std::vector<Vec3> automatic_aos(n), forced_aos(n);
    rotate_vectors(q, in_aos, automatic_aos, BatchMethod::kAuto);
    rotate_vectors(q, in_aos, forced_aos,
                   n >= kMatrixCrossover ? BatchMethod::kMatrix : BatchMethod::kSandwich);
    for (std::size_t i = 0; i < n; ++i) {
      if (HasFailure()) return;  // stop at the first failure (see above)
      EXPECT_EQ(automatic.get(i), forced.get(i));
      EXPECT_EQ(automatic_aos[i], forced_aos[i]);
    }
  }
}

// checks: batch.rotate_vectors_checks
TEST_P(RotateVectorsTest, InPlaceEqualsOutOfPlace) {
  const Cases c = make_cases(100);
  const Quaternion q = c.rotations.back();
  for (BatchMethod m : kAllMethods) {
    SCOPED_TRACE(method_name(m));
    const Vec3Arrays in = Vec3Arrays::from_vec3s(c.vectors);
    Vec3Arrays out(in.size());
    rotate_vectors(q, in.view(), out.view(), m);
    Vec3Arrays data = in;
    rotate_vectors(q, data.view(), data.view(), m);
    std::vector<Vec3> data_aos = c.vectors;
    rotate_vectors(q, data_aos, data_aos, m);
    for (std::size_t i = 0; i < in.size(); ++i) {
      if (HasFailure()) return;  // stop at the first failure (see above)
      expect_same_bits_unless_contracted(data.get(i), out.get(i), norm(c.vectors[i]));
      expect_same_bits_unless_contracted(data_aos[i], out.get(i), norm(c.vectors[i]));
    }
  }
}

TEST_P(RotateVectorsTest, EmptyBatchIsANoOp) {
  Vec3Arrays none;
  rotate_vectors(Quaternion::identity(), none.view(), none.view());
  std::vector<Vec3> none_aos;
  rotate_vectors(Quaternion::identity(), none_aos, none_aos);
  EXPECT_EQ(none.size(), 0u);
}

// checks: batch.nan
TEST_P(RotateVectorsTest, NanPropagates) {
  const std::vector<Vec3> in = {Vec3{std::nan(""), 0, 0}, Vec3{1, 0, 0}};
  std::vector<Vec3> out(2);
  for (BatchMethod m : kAllMethods) {
    rotate_vectors(yaw_quaternion(0.3), in, out, m);
    EXPECT_TRUE(std::isnan(out[0].x) || std::isnan(out[0].y)) << method_name(m);
    EXPECT_FALSE(std::isnan(out[1].x)) << method_name(m);
  }
}

// checks: batch.bad_input_nothing_written, batch.rotate_vectors_checks
// checks: batch.rotate_vectors_aos_checks
TEST_P(RotateVectorsTest, UnequalLengthsThrowAndWriteNothing) {
  const Vec3 sentinel{7, 7, 7};
  Vec3Arrays in(4);
  std::vector<double> short_y(3, 0.0);
  Vec3Arrays out(4);
  for (std::size_t i = 0; i < 4; ++i) out.set(i, sentinel);
  const Vec3ArraysConstView bad_in{in.view().x, short_y, in.view().z};
  expect_invalid_argument([&] { rotate_vectors(Quaternion::identity(), bad_in, out.view()); },
                          "rotate_vectors: v_b.y has 3 elements but v_b.x has 4");
  Vec3Arrays short_out(3);
  expect_invalid_argument(
      [&] { rotate_vectors(Quaternion::identity(), in.view(), short_out.view()); },
      "v_a.x has 3 elements");
  std::vector<Vec3> in_aos(4), out_aos(5, sentinel);
  expect_invalid_argument([&] { rotate_vectors(Quaternion::identity(), in_aos, out_aos); },
                          "v_a has 5 elements but v_b has 4");
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(out.get(i), sentinel);
  for (const Vec3& v : out_aos) EXPECT_EQ(v, sentinel);
}

// checks: batch.bad_input_nothing_written, batch.rotate_vectors_checks
// checks: batch.rotate_vectors_aos_checks
TEST_P(RotateVectorsTest, PartialOverlapThrows) {
  // One buffer of 8 doubles holding both input and output arrays, staggered.
  std::vector<double> buffer(8, 1.0);
  std::vector<double> y(4, 0.0), z(4, 0.0), oy(4, 0.0), oz(4, 0.0);
  const std::span<double> whole(buffer);
  // Output x starts one element after input x: writing out.x[0] would clobber in.x[1].
  const Vec3ArraysConstView in{whole.subspan(0, 4), y, z};
  const Vec3ArraysView shifted{whole.subspan(1, 4), oy, oz};
  expect_invalid_argument([&] { rotate_vectors(yaw_quaternion(1.0), in, shifted); },
                          "output v_a.x overlaps input v_b.x");
  // In place for x only, y and z elsewhere: not "exactly in place".
  const Vec3ArraysView x_only{whole.subspan(0, 4), oy, oz};
  expect_invalid_argument([&] { rotate_vectors(yaw_quaternion(1.0), in, x_only); },
                          "only exactly in place");
  // Two outputs on one array.
  const Vec3ArraysView twice{oy, oy, oz};
  expect_invalid_argument([&] { rotate_vectors(yaw_quaternion(1.0), in, twice); },
                          "outputs v_a.x and v_a.y overlap");
  // Array of Vec3 shifted by one vector.
  std::vector<Vec3> aos(5);
  const std::span<Vec3> all(aos);
  expect_invalid_argument(
      [&] { rotate_vectors(yaw_quaternion(1.0), all.subspan(0, 4), all.subspan(1, 4)); },
      "output v_a overlaps input v_b");
  for (double b : buffer) EXPECT_EQ(b, 1.0);  // nothing written
}

// Arrays that touch but do not overlap (one buffer, input then output) are
// allowed: an overlap test with <= would reject them.
// checks: batch.rotate_vectors_checks
TEST_P(RotateVectorsTest, AdjacentArraysAreNotAnOverlap) {
  std::vector<double> buffer(8, 0.0);
  const std::span<double> whole(buffer);
  for (std::size_t i = 0; i < 4; ++i) buffer[i] = static_cast<double>(i + 1);
  std::vector<double> y(4, 0.0), z(4, 0.0), oy(4, 0.0), oz(4, 0.0);
  const Vec3ArraysConstView in{whole.subspan(0, 4), y, z};
  const Vec3ArraysView out{whole.subspan(4, 4), oy, oz};
  rotate_vectors(Quaternion::identity(), in, out);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(buffer[4 + i], buffer[i]);
  std::vector<Vec3> aos(8, Vec3{1.0, 2.0, 3.0});
  const std::span<Vec3> all(aos);
  rotate_vectors(yaw_quaternion(0.5), all.subspan(0, 4), all.subspan(4, 4));
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(aos[4 + i], rotate_vector_fast(yaw_quaternion(0.5), aos[i]));
}

// --- many pairs -----------------------------------------------------------------

// Every element is written, the first and the last too: outputs start as NaN
// and must end as each pair's own rotation (rotate_vector_fast, to rounding).
TEST_P(RotatePairsTest, EveryElementIsWritten) {
  constexpr std::size_t kN = 5;
  std::vector<Quaternion> qs;
  std::vector<Vec3> vs;
  for (std::size_t i = 0; i < kN; ++i) {
    qs.push_back(axis_angle_to_quat(normalize3(Vec3{1.0, static_cast<double>(i), 2.0}),
                                    0.3 + static_cast<double>(i)));
    vs.push_back(Vec3{1.0 + static_cast<double>(i), -2.0, 0.5});
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Vec3> out(kN, Vec3{nan, nan, nan});
  rotate_pairs(qs, vs, out);
  const QuaternionArrays q_soa = QuaternionArrays::from_quaternions(qs);
  const Vec3Arrays v_soa = Vec3Arrays::from_vec3s(vs);
  Vec3Arrays out_soa = Vec3Arrays::from_vec3s(out);
  rotate_pairs(q_soa.view(), v_soa.view(), out_soa.view());
  for (std::size_t i = 0; i < kN; ++i) {
    const Vec3 expected = rotate_vector_fast(qs[i], vs[i]);
    testing::expect_near(out[i], expected, kAgreementTol * norm(vs[i]));
    testing::expect_near(out_soa.get(i), expected, kAgreementTol * norm(vs[i]));
  }
}

// rotate_pairs of the cases' pairs with `method`, in both layouts.
struct PairsRotated {
  Vec3Arrays soa;
  std::vector<Vec3> aos;
};

PairsRotated rotate_pairs_both_layouts(const Cases& c, BatchMethod method) {
  const QuaternionArrays q = QuaternionArrays::from_quaternions(c.rotations);
  const Vec3Arrays v = Vec3Arrays::from_vec3s(c.vectors);
  PairsRotated out{Vec3Arrays(v.size()), std::vector<Vec3>(v.size())};
  rotate_pairs(q.view(), v.view(), out.soa.view(), method);
  rotate_pairs(c.rotations, c.vectors, out.aos, method);
  return out;
}

// checks: batch.pairs_auto_sandwich
TEST_P(RotatePairsTest, EachPairIsRotateVectorFast) {
  const Cases c = make_cases(300);
  const auto [out, out_aos] = rotate_pairs_both_layouts(c, BatchMethod::kAuto);
  for (std::size_t i = 0; i < c.vectors.size(); ++i) {
    if (HasFailure()) return;  // stop at the first failure (see above)
    const double scale = norm(c.vectors[i]);
    expect_same_bits_unless_contracted(out.get(i), rotate_vector_fast(c.rotations[i], c.vectors[i]),
                                       scale);
    expect_same_bits_unless_contracted(out_aos[i], rotate_vector_fast(c.rotations[i], c.vectors[i]),
                                       scale);
    // And against the chapter's sandwich, a formula not shared.
    expect_near(out.get(i), literal_sandwich(c.rotations[i], c.vectors[i]), kAgreementTol * scale);
  }
}

TEST_P(RotatePairsTest, MatrixMethodAgreesToRounding) {
  const Cases c = make_cases(300);
  const auto [out, out_aos] = rotate_pairs_both_layouts(c, BatchMethod::kMatrix);
  for (std::size_t i = 0; i < c.vectors.size(); ++i) {
    if (HasFailure()) return;  // stop at the first failure (see above)
    const Vec3 expected = rotate_by_matrix(quat_to_matrix(c.rotations[i]), c.vectors[i]);
    expect_same_bits_unless_contracted(out.get(i), expected, norm(c.vectors[i]));
    expect_same_bits_unless_contracted(out_aos[i], expected, norm(c.vectors[i]));
  }
}

// checks: batch.rotate_pairs_checks, batch.rotate_pairs_aos_checks
TEST_P(RotatePairsTest, InPlaceEqualsOutOfPlace) {
  const Cases c = make_cases(100);
  const QuaternionArrays q = QuaternionArrays::from_quaternions(c.rotations);
  const Vec3Arrays v = Vec3Arrays::from_vec3s(c.vectors);
  Vec3Arrays out(v.size());
  rotate_pairs(q.view(), v.view(), out.view());
  Vec3Arrays data = v;
  rotate_pairs(q.view(), data.view(), data.view());
  std::vector<Vec3> data_aos = c.vectors;
  rotate_pairs(c.rotations, data_aos, data_aos);
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (HasFailure()) return;  // stop at the first failure (see above)
    expect_same_bits_unless_contracted(data.get(i), out.get(i), norm(c.vectors[i]));
    expect_same_bits_unless_contracted(data_aos[i], out.get(i), norm(c.vectors[i]));
  }
}

// checks: batch.rotate_pairs_checks, batch.rotate_pairs_aos_checks
TEST_P(RotatePairsTest, BadArgumentsThrow) {
  QuaternionArrays q(4);
  Vec3Arrays v(4), out(4);
  Vec3Arrays short_out(3);
  expect_invalid_argument([&] { rotate_pairs(q.view(), v.view(), short_out.view()); },
                          "rotate_pairs: out.x has 3 elements but q.w has 4");
  // An output written over the quaternions it reads.
  std::vector<double> qw(4, 1.0), qx(4, 0.0), qy(4, 0.0), qz(4, 0.0);
  const QuaternionArraysConstView qv{qw, qx, qy, qz};
  const Vec3ArraysView onto_q{qx, out.view().y, out.view().z};
  expect_invalid_argument([&] { rotate_pairs(qv, v.view(), onto_q); },
                          "output out.x overlaps input q.x");
  std::vector<Quaternion> qs(4);
  std::vector<Vec3> vs(4), outs(2);
  expect_invalid_argument([&] { rotate_pairs(qs, vs, outs); }, "out has 2 elements but q has 4");
  // Each array by its own name.
  Vec3Arrays short_v(3);
  expect_invalid_argument([&] { rotate_pairs(q.view(), short_v.view(), out.view()); },
                          "rotate_pairs: v.x has 3 elements but q.w has 4");
}

// --- the containers ---------------------------------------------------------------

TEST(Vec3ArraysTest, RoundTripsThroughVec3s) {
  const std::vector<Vec3> vs = {Vec3{1, 2, 3}, Vec3{-4, 5, -6}};
  const Vec3Arrays soa = Vec3Arrays::from_vec3s(vs);
  ASSERT_EQ(soa.size(), 2u);
  EXPECT_EQ(soa.view().y[1], 5.0);
  EXPECT_EQ(soa.to_vec3s(), vs);
}

// checks: batch.arrays_layout
TEST(Vec3ArraysTest, ArraysStartOnCacheLinesNeverAMultipleOf4KiBApart) {
  // 4096 doubles is 32 KiB: packed back to back, x[i], y[i] and z[i] (and a
  // QuaternionArrays' four) would share a cache set; measured, the batch then
  // ran at 0.6x. Includes the sizes where packing lands on 2 KiB and 4 KiB.
  const auto bytes = [](const double* p, const double* q) {
    return static_cast<std::size_t>(reinterpret_cast<std::uintptr_t>(q) -
                                    reinterpret_cast<std::uintptr_t>(p));
  };
  for (std::size_t n : {1, 7, 248, 256, 511, 512, 4088, 4096, 4099, 65536}) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const Vec3Arrays a(n);
    const QuaternionArrays q(n);
    const std::size_t gap = bytes(a.view().x.data(), a.view().y.data());
    EXPECT_EQ(gap, bytes(a.view().y.data(), a.view().z.data()));
    EXPECT_EQ(gap, bytes(q.view().w.data(), q.view().x.data()));
    EXPECT_GE(gap, n * sizeof(double));                                       // no overlap
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(a.view().x.data()) % 64, 0u);  // on a cache line
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(q.view().w.data()) % 64, 0u);
    EXPECT_EQ(gap % 64, 0u);  // and so are the others
    for (std::size_t k = 1; k <= 3; ++k) EXPECT_NE(k * gap % 4096, 0u) << "arrays 0 and " << k;
  }
}

// checks: batch.quaternion_arrays_identity
TEST(QuaternionArraysTest, DefaultsToIdentityAndRoundTrips) {
  const QuaternionArrays ids(2);
  EXPECT_EQ(ids.get(1), Quaternion::identity());
  const std::vector<Quaternion> qs = {Quaternion{0.5, 0.5, 0.5, 0.5}, Quaternion{0, 0, 0, 1}};
  const QuaternionArrays soa = QuaternionArrays::from_quaternions(qs);
  EXPECT_EQ(soa.get(0), qs[0]);
  EXPECT_EQ(soa.view().z[1], 1.0);
}

// --- every array of a call is checked -----------------------------------------------

// Each array of the struct-of-arrays calls made short in turn: the message
// names it and the first array, with both lengths; nothing is written.
// checks: batch.rotate_pairs_checks, batch.rotate_vectors_checks, batch.bad_input_nothing_written
TEST(BatchArgumentsTest, EveryArrayIsLengthChecked) {
  constexpr double kSentinel = 7.0;
  const char* pair_names[] = {"q.w", "q.x", "q.y",   "q.z",   "v.x",
                              "v.y", "v.z", "out.x", "out.y", "out.z"};
  for (std::size_t shorter = 0; shorter < 10; ++shorter) {
    std::vector<std::vector<double>> a(10, std::vector<double>(4, 0.0));
    for (std::size_t k = 7; k < 10; ++k) a[k].assign(4, kSentinel);
    a[shorter].resize(3, shorter < 7 ? 0.0 : kSentinel);
    for (double& w : a[0]) w = 1.0;  // q.w: unit quaternions (a[0] may be the short one)
    const QuaternionArraysConstView q{a[0], a[1], a[2], a[3]};
    const Vec3ArraysConstView v{a[4], a[5], a[6]};
    const Vec3ArraysView out{a[7], a[8], a[9]};
    const std::string message = shorter == 0
                                    ? "transforms::rotate_pairs: q.x has 4 elements but q.w has 3"
                                    : std::string("transforms::rotate_pairs: ") +
                                          pair_names[shorter] + " has 3 elements but q.w has 4";
    expect_invalid_argument([&] { rotate_pairs(q, v, out); }, message);
    for (std::size_t k = 7; k < 10; ++k) {
      for (const double x : a[k]) EXPECT_EQ(x, kSentinel) << pair_names[k];
    }
  }
  const char* vector_names[] = {"v_b.x", "v_b.y", "v_b.z", "v_a.x", "v_a.y", "v_a.z"};
  for (std::size_t shorter = 0; shorter < 6; ++shorter) {
    std::vector<std::vector<double>> a(6, std::vector<double>(4, 1.0));
    a[shorter].resize(3);
    const std::string message =
        shorter == 0 ? "transforms::rotate_vectors: v_b.y has 4 elements but v_b.x has 3"
                     : std::string("transforms::rotate_vectors: ") + vector_names[shorter] +
                           " has 3 elements but v_b.x has 4";
    expect_invalid_argument(
        [&] {
          rotate_vectors(Quaternion::identity(), Vec3ArraysConstView{a[0], a[1], a[2]},
                         Vec3ArraysView{a[3], a[4], a[5]});
        },
        message);
  }
}

// Each output array laid over each input array that is not its own partner
// (or over its partner while the others are elsewhere): refused by name.
// checks: batch.rotate_pairs_checks, batch.rotate_vectors_checks
TEST(BatchArgumentsTest, EveryOutputIsOverlapCheckedAgainstEveryInput) {
  const char* names[] = {"q.w", "q.x", "q.y",   "q.z",   "v.x",
                         "v.y", "v.z", "out.x", "out.y", "out.z"};
  for (std::size_t output = 7; output < 10; ++output) {
    for (std::size_t input = 0; input < 7; ++input) {
      if (input == output - 3) continue;  // its partner: in place only if all three are
      std::vector<std::vector<double>> a(10, std::vector<double>(4, 0.0));
      for (std::size_t k = 0; k < 4; ++k) a[0][k] = 1.0;
      std::vector<double>* arrays[10];
      for (std::size_t k = 0; k < 10; ++k) arrays[k] = &a[k];
      arrays[output] = &a[input];
      const QuaternionArraysConstView q{*arrays[0], *arrays[1], *arrays[2], *arrays[3]};
      const Vec3ArraysConstView v{*arrays[4], *arrays[5], *arrays[6]};
      const Vec3ArraysView out{*arrays[7], *arrays[8], *arrays[9]};
      expect_invalid_argument([&] { rotate_pairs(q, v, out); },
                              std::string("transforms::rotate_pairs: output ") + names[output] +
                                  " overlaps input " + names[input]);
    }
  }
  const char* vector_names[] = {"v_b.x", "v_b.y", "v_b.z", "v_a.x", "v_a.y", "v_a.z"};
  for (std::size_t output = 3; output < 6; ++output) {
    for (std::size_t input = 0; input < 3; ++input) {
      if (input == output - 3) continue;
      std::vector<std::vector<double>> a(6, std::vector<double>(4, 1.0));
      std::vector<double>* arrays[6];
      for (std::size_t k = 0; k < 6; ++k) arrays[k] = &a[k];
      arrays[output] = &a[input];
      expect_invalid_argument(
          [&] {
            rotate_vectors(Quaternion::identity(),
                           Vec3ArraysConstView{*arrays[0], *arrays[1], *arrays[2]},
                           Vec3ArraysView{*arrays[3], *arrays[4], *arrays[5]});
          },
          std::string("transforms::rotate_vectors: output ") + vector_names[output] +
              " overlaps input " + vector_names[input]);
    }
  }
}

// One past the last enumerator (kAvx512 + 1) is no BatchKernel either.
// checks: batch.set_kernel, batch.kernel_name, batch.kernel_supported
TEST(BatchKernelTest, OnePastTheLastIsNotAKernel) {
  constexpr auto kOnePast = static_cast<BatchKernel>(static_cast<int>(BatchKernel::kAvx512) + 1);
  EXPECT_STREQ(batch_kernel_name(kOnePast), "?");
  EXPECT_FALSE(batch_kernel_supported(kOnePast));
  set_batch_kernel(BatchKernel::kSse2);
  expect_invalid_argument([] { set_batch_kernel(kOnePast); },
                          "transforms::set_batch_kernel: 4 is not a BatchKernel");
  EXPECT_EQ(batch_kernel(), BatchKernel::kSse2);
  set_batch_kernel(BatchKernel::kAuto);
}

}  // namespace
}  // namespace transforms
