// What the implementation gets wrong on the chapter's PushT scene (the
// reference layer's chapter_scene()), measured the way the chapter measures
// its three bugs, against MuJoCo: the figures the catalog's chapter entries
// state (mutants/catalog/mutation.json, magnitude.measurement).
#pragma once

#include <functional>
#include <map>
#include <string>

#include "implementation.h"

namespace transforms::check {

/// "quat_convention": the tee's long bar rotated into the world, max-abs error;
/// "compose_order": world_from_pusher's translation from compose, max-abs error;
/// "point_vs_frame": the pusher expressed in the tee frame, max-abs error
/// (inverse_transform_point if provided, else inverse then transform_point).
/// A measurement the implementation could not answer is absent.
/// Only the functions `selected` admits are called.
std::map<std::string, double> measure_scene(Implementation& impl,
                                            const std::function<bool(std::string_view)>& selected);

/// Component-order probe: the functions that disagree with MuJoCo as given
/// but agree once their quaternion arguments are fed cyclically shifted (and
/// their quaternion answers read back shifted), with the order that makes
/// them agree, e.g. {"rotate_vector", "[x, y, z, w]"}.
std::map<std::string, std::string> probe_component_order(
    Implementation& impl, std::uint64_t seed,
    const std::function<bool(std::string_view)>& selected);

}  // namespace transforms::check
