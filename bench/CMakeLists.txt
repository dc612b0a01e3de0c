# Benchmarks: rotate_vector against the matrix path, every scalar function
# against MuJoCo, Eigen and glm, our batch API and its roofline. Measured by
# ci/bench.sh (JSON, ratio table, SVG plots, peer accuracy);
# CTest runs the benchmark once, briefly, only to prove it runs (label bench).
transforms_add_bench(bench_rotation
  bench_main.cc pairs_bench.cc one_rotation_bench.cc plain_native.cc
  twins_bench.cc twins_eigen_bench.cc twins_glm_bench.cc roofline_bench.cc roofline_kernels.cc
  LINK mujoco::mujoco Eigen3::Eigen glm::glm)
# The reference plain loops' native twins (plain_loops.h): -march=native in
# every build, so the default build's run-time dispatched batch is measured
# against the best loop this machine runs.
set_source_files_properties(plain_native.cc PROPERTIES COMPILE_OPTIONS -march=native)
# What the JSON context reports about this build, so a reader knows which
# numbers came from -march=native.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bench_config)
set(_bench_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bench_config}}")
if(TRANSFORMS_NATIVE)
  set(_bench_build "native")
  string(APPEND _bench_flags " -march=native")
else()
  set(_bench_build "default")
endif()
string(STRIP "${_bench_flags}" _bench_flags)
target_compile_definitions(bench_rotation PRIVATE
  TRANSFORMS_BENCH_BUILD="${_bench_build}" TRANSFORMS_BENCH_FLAGS="${_bench_flags}")

# What a faster peer gives up, measured (bench/results/peer-accuracy.md,
# written by ci/bench.sh): not a test, so no label.
add_executable(bench_peer_accuracy peer_accuracy.cc)
target_link_libraries(bench_peer_accuracy PRIVATE transforms::transforms Eigen3::Eigen glm::glm)
transforms_set_warnings(bench_peer_accuracy)

# The report: benchmark JSON in, ratio table and SVG plot out (no python). The
# plot is written with the demo's SVG writer (differential/demo/svg).
add_library(transforms_bench_report STATIC report/report.cc report/svg_plot.cc)
target_include_directories(transforms_bench_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/report)
target_link_libraries(transforms_bench_report PUBLIC transforms::transforms nlohmann_json::nlohmann_json)
target_link_libraries(transforms_bench_report PRIVATE transforms::svg)
transforms_set_warnings(transforms_bench_report)

add_executable(bench_report report/bench_report.cc)
target_link_libraries(bench_report PRIVATE transforms_bench_report)
transforms_set_warnings(bench_report)

# The report's arithmetic (crossover, medians, goals) is tested like any unit;
# it is not the toolkit, so the mutation suite leaves it out.
transforms_add_unit_test(bench_report_test report/report_test.cc LINK transforms_bench_report NO_MUTANTS)
