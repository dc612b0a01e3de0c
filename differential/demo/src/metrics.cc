#include "metrics.h"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

#include <nlohmann/json.hpp>

namespace transforms::demo {

double round_to_6_decimals(double x) {
  if (!std::isfinite(x)) return x;
  // to_chars with fixed precision prints the exactly rounded decimal of the
  // binary value (like printf's %.6f, but independent of the C locale);
  // from_chars reads it back as the nearest double.
  std::array<char, 400> text{};  // |x| <= 1.8e308: 309 digits, sign, point, 6 decimals
  const auto printed =
      std::to_chars(text.data(), text.data() + text.size(), x, std::chars_format::fixed, 6);
  if (printed.ec != std::errc{}) return x;  // cannot happen with this buffer size
  double rounded = 0.0;
  std::from_chars(text.data(), printed.ptr, rounded);
  return rounded + 0.0;  // -0.0 + 0.0 == +0.0
}

namespace {

nlohmann::json rounded_xyz(const Vec3& v) {
  return nlohmann::json::array(
      {round_to_6_decimals(v.x), round_to_6_decimals(v.y), round_to_6_decimals(v.z)});
}

}  // namespace

std::string metrics_json(const Metrics& metrics) {
  // nlohmann::json's default object is a std::map, so keys come out sorted.
  nlohmann::json json;
  json["seed"] = metrics.seed;
  json["samples"] = metrics.samples;
  json["break_mode"] = std::string(to_string(metrics.break_mode));
  json["quat_multiply_max_err"] = round_to_6_decimals(metrics.agreement.quat_multiply);
  json["quat_to_matrix_max_err"] = round_to_6_decimals(metrics.agreement.quat_to_matrix);
  json["rotate_vector_max_err"] = round_to_6_decimals(metrics.agreement.rotate_vector);
  json["frame_roundtrip_max_err"] = round_to_6_decimals(metrics.agreement.frame_roundtrip);
  json["break_max_err"] = round_to_6_decimals(metrics.break_max_err);
  json["pusher_in_tee"] = rounded_xyz(metrics.pusher_in_tee);
  json["pusher_recovered"] = rounded_xyz(metrics.pusher_recovered);
  return json.dump(2) + "\n";
}

}  // namespace transforms::demo
