# ci/ holds the scripts the README and .ci/run call, and the main job's
# summary tool. The installed-package consumer (ci/consumer/) is built by
# ci/consumer.sh against `cmake --install`, not as part of this build.
add_executable(transforms_harness_summary summary/summary.cc)
target_link_libraries(transforms_harness_summary PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json)
transforms_set_warnings(transforms_harness_summary)
