#include "accuracy.h"

#include <algorithm>
#include <cstdio>

#include "functions.h"
#include "transforms_accuracy/op.h"
#include "transforms_accuracy/search.h"

namespace transforms::check {
namespace {

// A run of `size` numbers at `abi` in the ABI's layout and at `op` in the op's.
struct Span {
  int abi, op, size;
};
struct Mapping {
  const char* function;
  const char* op;
  std::vector<Span> in, out;
};

// The ABI orders a pose (translation, rotation), the toolkit (rotation, translation).
const std::vector<Mapping>& mappings() {
  static const std::vector<Mapping> m = {
      {"quat_multiply", "quat_multiply", {{0, 0, 8}}, {{0, 0, 4}}},
      {"quat_conjugate", "quat_conjugate", {{0, 0, 4}}, {{0, 0, 4}}},
      {"quat_to_matrix", "quat_to_matrix", {{0, 0, 4}}, {{0, 0, 9}}},
      {"rotate_vector", "rotate_vector", {{0, 0, 7}}, {{0, 0, 3}}},
      {"frame_compose", "Frame::compose", {{3, 0, 4}, {0, 4, 3}, {10, 7, 4}, {7, 11, 3}},
       {{3, 0, 4}, {0, 4, 3}}},
      {"frame_inverse", "Frame::inverse", {{3, 0, 4}, {0, 4, 3}}, {{3, 0, 4}, {0, 4, 3}}},
      {"frame_transform_point", "Frame::transform_point", {{3, 0, 4}, {0, 4, 3}, {7, 7, 3}},
       {{0, 0, 3}}},
      {"frame_inverse_transform_point", "Frame::inverse_transform_point",
       {{3, 0, 4}, {0, 4, 3}, {7, 7, 3}}, {{0, 0, 3}}},
      {"quat_normalize", "normalize", {{0, 0, 4}}, {{0, 0, 4}}},
      {"normalize3_checked", "normalize3", {{0, 0, 3}}, {{1, 0, 3}}},
      {"mat3_product", "Mat3 operator*", {{0, 0, 18}}, {{0, 0, 9}}},
      {"rotate_by_matrix_transpose", "rotate_by_matrix_transpose", {{0, 0, 12}}, {{0, 0, 3}}},
      {"matrix_to_quat", "matrix_to_quat", {{0, 0, 9}}, {{0, 0, 4}}},
      {"axis_angle_to_quat", "axis_angle_to_quat", {{0, 0, 4}}, {{0, 0, 4}}},
      {"quat_z_to_vec", "quat_z_to_vec", {{0, 0, 3}}, {{0, 0, 4}}},
      {"quat_to_vel", "quat_to_vel", {{0, 0, 5}}, {{0, 0, 3}}},
      {"sub_quat", "sub_quat", {{0, 0, 8}}, {{0, 0, 3}}},
      {"deriv_quat", "deriv_quat", {{0, 0, 7}}, {{0, 0, 4}}},
      {"quat_log", "quat_log", {{0, 0, 4}}, {{0, 0, 3}}},
      {"angular_distance", "angular_distance", {{0, 0, 8}}, {{0, 0, 1}}},
  };
  return m;
}

}  // namespace

std::vector<AccuracyResult> measure_accuracy(Implementation& impl, std::uint64_t seed,
                                             const std::vector<std::string>& only, long budget) {
  std::vector<AccuracyResult> results;
  for (const Mapping& m : mappings()) {
    if (!only.empty() && std::find(only.begin(), only.end(), m.function) == only.end()) continue;
    const FunctionSpec* f = find_function(m.function);
    const accuracy::Op* op = accuracy::find_op(m.op);
    if (f == nullptr || op == nullptr || !impl.provides(m.function)) continue;
    AccuracyResult r;
    r.function = m.function;
    r.op = m.op;
    r.ours_bound = op->bound;
    const int abi_in = f->input_size(), abi_out = f->output_size();
    const int op_in = op->input_size(), op_out = op->output_size();
    std::string failure;
    const accuracy::BatchCandidate candidate = [&](const std::vector<double>& in, int count,
                                                   std::vector<double>& out) {
      std::vector<double> abi(static_cast<std::size_t>(count * abi_in), 0.0);
      for (int s = 0; s < count; ++s)
        for (const Span& span : m.in)
          for (int i = 0; i < span.size; ++i)
            abi[static_cast<std::size_t>(s * abi_in + span.abi + i)] =
                in[static_cast<std::size_t>(s * op_in + span.op + i)];
      // The accuracy domains (huge and subnormal magnitudes, ...) may lie
      // outside what abi.h promises to send: outside the contract, on purpose.
      const CallResult answer = impl.call_outside_contract(*f, abi, count);
      if (answer.kind != CallResult::Kind::kOk) {
        failure = answer.message.empty() ? "no answer" : answer.message;
        return false;
      }
      out.assign(static_cast<std::size_t>(count * op_out), 0.0);
      for (int s = 0; s < count; ++s)
        for (const Span& span : m.out)
          for (int i = 0; i < span.size; ++i)
            out[static_cast<std::size_t>(s * op_out + span.op + i)] =
                answer.values[static_cast<std::size_t>(s * abi_out + span.abi + i)];
      return true;
    };
    const accuracy::Worst w = accuracy::search_batched(*op, candidate, budget, seed);
    r.evaluations = w.evaluations;
    r.measured = !w.input.empty();
    r.note = r.measured ? "" : (failure.empty() ? "no answer" : failure);
    if (r.measured) {
      r.rel_eps = w.error.rel_eps;
      r.ulps = w.error.ulps;
      // The witness in the ABI's order, as the implementation received it.
      std::vector<double> abi(static_cast<std::size_t>(abi_in), 0.0);
      for (const Span& span : m.in)
        for (int i = 0; i < span.size; ++i)
          abi[static_cast<std::size_t>(span.abi + i)] = w.input[static_cast<std::size_t>(span.op + i)];
      int k = 0;
      for (const Argument& a : f->input_args()) {
        if (!r.witness.empty()) r.witness += ' ';
        r.witness += std::string(a.name) + "=[";
        for (int i = 0; i < size_of(a.shape); ++i)
          r.witness += (i ? ", " : "") + accuracy::hex(abi[static_cast<std::size_t>(k + i)]);
        r.witness += ']';
        k += size_of(a.shape);
      }
    }
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace transforms::check
