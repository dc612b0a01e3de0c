#include "transforms_reference/hard_cases.h"

namespace transforms::reference {

std::string_view to_string(HardCase hard_case) {
  switch (hard_case) {
    case HardCase::kUniform: return "uniform";
    case HardCase::kIdentity: return "identity";
    case HardCase::kNegativeIdentity: return "negative_identity";
    case HardCase::kHalfTurnAxis: return "half_turn_axis";
    case HardCase::kHalfTurnSkew: return "half_turn_skew";
    case HardCase::kQuarterTurn: return "quarter_turn";
    case HardCase::kTinyAngle: return "tiny_angle";
    case HardCase::kNearPi: return "near_pi";
    case HardCase::kAntipodal: return "antipodal";
    case HardCase::kAxisAligned: return "axis_aligned";
    case HardCase::kSmallComponent: return "small_component";
    case HardCase::kLogUniformAngle: return "log_uniform_angle";
    case HardCase::kTinyMagnitude: return "tiny_magnitude";
    case HardCase::kLargeMagnitude: return "large_magnitude";
    case HardCase::kFixed: return "fixed";
    case HardCase::kGimbalLock: return "gimbal_lock";
  }
  return "unknown";
}

}  // namespace transforms::reference
