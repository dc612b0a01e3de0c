// The certificate: every op's measured worst cases (ours, and MuJoCo's and
// Eigen's where they have the op) as JSON (schema transforms.accuracy/1) and
// as the Markdown table lib/results/accuracy.md; and the replay of a
// certificate's witnesses against the bounds.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "transforms_accuracy/op.h"
#include "transforms_accuracy/search.h"

namespace transforms::accuracy {

inline constexpr const char* kCertificateSchema = "transforms.accuracy/1";

struct Verified {
  long bits = 0;        ///< reference_bits at the witness
  bool agrees = false;  ///< the error at 2 * bits agrees (Ziv): the reference is settled
};

struct OpResult {
  const Op* op = nullptr;
  Outcome ours;
  std::optional<Outcome> mujoco, eigen;
  Verified verified;  ///< of ours' search witness
  double seconds = 0.0;
};

/// Re-measures a witness at twice its precision (Ziv's check).
Verified verify(const Op& op, const Candidate& candidate, const std::vector<double>& input);

nlohmann::json to_json(const std::vector<OpResult>& results, long budget, std::uint64_t seed,
                       const std::string& command);
std::string to_markdown(const nlohmann::json& certificate);

/// One witness replayed: the op, which run it came from, its error now and the bound.
struct Replay {
  std::string op, which, input;
  Error error;
  double bound = 0.0;
  bool ok = false;
};
/// Re-evaluates ours' witnesses in the certificate (search, sample and max-ulps
/// inputs). Throws std::runtime_error naming the problem for a malformed
/// certificate or an op it lacks (every op of all_ops() must be there).
std::vector<Replay> replay(const nlohmann::json& certificate);

}  // namespace transforms::accuracy
