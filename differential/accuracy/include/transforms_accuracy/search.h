// The search for an operation's worst input, and the uniform sample beside it.
//
// Both spend the same budget of evaluations (one evaluation: the candidate
// and the exact reference on one input, measured). The sample draws every
// input from the slots' uniform distributions (Haar-uniform rotations,
// unit-scale vectors, ...). The search spends a quarter of its budget on
// seeds, half from the hard families of the reference layer (hard_cases.h:
// tiny angles, near pi, antipodal, tiny and huge magnitudes, small
// components ...) and half uniform, keeps the worst eight, and spends the
// rest hill climbing from them: perturb one slot (flip a mantissa bit, step a
// few ulps, move an exponent, turn a rotation by a tiny angle), keep the
// change if the error does not drop. A climber that has not improved for
// kPatience steps restarts from a fresh seed. Every draw comes from
// diff::Rng(seed, stream of the op's name, phase): a run replays from its
// seed and budget.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "transforms_accuracy/op.h"

namespace transforms::accuracy {

struct Worst {
  Error error;                 ///< at the witness
  std::vector<double> input;   ///< the witness
  double max_ulps = 0.0;       ///< the largest ulps seen over the whole run
  std::vector<double> ulps_input;  ///< where
  long evaluations = 0;
};

struct Outcome {
  Worst search;
  Worst sample;
};

/// Runs the search and the sample on `candidate` (budget evaluations each).
Outcome run(const Op& op, const Candidate& candidate, long budget, std::uint64_t seed);

/// A candidate answering many inputs at once (a child process behind a
/// protocol): `in` holds count * input_size numbers, `out` receives count *
/// output_size; false if it could not answer (then the batch is skipped).
using BatchCandidate =
    std::function<bool(const std::vector<double>& in, int count, std::vector<double>& out)>;

/// The search in rounds of `batch` inputs: the seeds (a quarter of the
/// budget) in batches, then each round every climber tries batch / 8
/// perturbations at once and keeps the worst if it is no better than before.
/// The same draws and perturbations as search_worst, batched.
Worst search_batched(const Op& op, const BatchCandidate& candidate, long budget, std::uint64_t seed,
                     int batch = 256);

/// The sample alone.
Worst sample_uniform(const Op& op, const Candidate& candidate, long budget, std::uint64_t seed);
/// The search alone.
Worst search_worst(const Op& op, const Candidate& candidate, long budget, std::uint64_t seed);

}  // namespace transforms::accuracy
