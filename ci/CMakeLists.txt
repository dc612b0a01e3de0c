# ci/ holds the scripts the README and .ci/run call, and the main job's
# summary tools. The installed-package consumer (ci/consumer/) is built by
# ci/consumer.sh against `cmake --install`, not as part of this build.
add_library(transforms_harness_results STATIC summary/results.cc)
target_include_directories(transforms_harness_results PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/summary)
target_link_libraries(transforms_harness_results PUBLIC nlohmann_json::nlohmann_json PRIVATE CLI11::CLI11)
transforms_set_warnings(transforms_harness_results)

add_executable(transforms_harness_summary summary/summary.cc)
target_link_libraries(transforms_harness_summary PRIVATE transforms_harness_results CLI11::CLI11)
transforms_set_warnings(transforms_harness_summary)

# The same results as one HTML page (issue 14), beside summary.txt.
add_executable(transforms_harness_report report/report.cc)
target_link_libraries(transforms_harness_report PRIVATE transforms_harness_results transforms::svg
  CLI11::CLI11)
transforms_set_warnings(transforms_harness_report)

include(TransformsBrowser)
transforms_add_browser_test(browser_report_page
  SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/report/test_report_page.py
  ARGS --report $<TARGET_FILE:transforms_harness_report>
       --summary $<TARGET_FILE:transforms_harness_summary>
       --demo $<TARGET_FILE:transforms_demo>
       --differential-run $<TARGET_FILE:differential_run>
       --bench-plot ${PROJECT_SOURCE_DIR}/bench/results/throughput-default.svg
       --work ${CMAKE_CURRENT_BINARY_DIR}/report-test
       --screenshots ${CMAKE_CURRENT_BINARY_DIR}/report-test/screenshots)
