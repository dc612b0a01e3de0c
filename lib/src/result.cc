#include "transforms/result.h"

namespace transforms {

std::string_view to_string(ErrorCode code) {
  switch (code) {
    case ErrorCode::kZeroNorm: return "zero_norm";
    case ErrorCode::kNonFinite: return "non_finite";
    case ErrorCode::kNotUnit: return "not_unit";
  }
  return "unknown";
}

}  // namespace transforms
