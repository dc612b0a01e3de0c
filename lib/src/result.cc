#include "transforms/result.h"

namespace transforms {

BadResultAccess::BadResultAccess(const Error& error)
    : std::logic_error("transforms: value() of a failed Result: " + error.message),
      code_(error.code) {}

std::string_view to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::kZeroNorm: return "zero_norm";
    case ErrorCode::kNonFinite: return "non_finite";
    case ErrorCode::kNotUnit: return "not_unit";
    case ErrorCode::kNotOrthonormal: return "not_orthonormal";
    case ErrorCode::kReflection: return "reflection";
    case ErrorCode::kBadSequence: return "bad_sequence";
    case ErrorCode::kEmpty: return "empty";
    case ErrorCode::kBadWeight: return "bad_weight";
    case ErrorCode::kSizeMismatch: return "size_mismatch";
    case ErrorCode::kNotUnique: return "not_unique";
  }
  return "unknown";
}

}  // namespace transforms
