# The differential harness: every toolkit function with a twin, against MuJoCo
# 2.2 (and Eigen as a second oracle). See differential/README.md.
# ceres' rotation.h is used header-only (glog, which it includes, is found at
# the top level with the other packages).
find_path(TRANSFORMS_CERES_INCLUDE_DIR ceres/rotation.h REQUIRED DOC "ceres-solver's headers (libceres-dev)")

# The harness's own arithmetic, sampler, hard cases and scene (also used by
# properties/, mutants/ and the demo); see reference/README.md.
add_subdirectory(reference)

# The adapters, one per oracle, each its conventions stated once (header-only).
# None links the toolkit itself: each test links the toolkit target it checks
# (the real one, or a mutant from mutants/), and only the headers are shared.
#   mujoco_adapter  MuJoCo's (adapter/)
#   eigen_adapter   the [x, y, z, w]-storage seam crossed by named functions
#   ceres_adapter   ceres' rotation.h, header-only (glog, which it includes)
function(differential_add_adapter name folder)
  add_library(transforms_${name} INTERFACE)
  add_library(transforms::${name} ALIAS transforms_${name})
  target_include_directories(transforms_${name} INTERFACE
    ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/include ${PROJECT_SOURCE_DIR}/lib/include)
  target_link_libraries(transforms_${name} INTERFACE ${ARGN})
endfunction()
differential_add_adapter(mujoco_adapter adapter mujoco::mujoco)
differential_add_adapter(eigen_adapter eigen_adapter Eigen3::Eigen)
differential_add_adapter(ceres_adapter ceres_adapter glog::glog)
target_include_directories(transforms_ceres_adapter SYSTEM INTERFACE ${TRANSFORMS_CERES_INCLUDE_DIR})

# The harness's own code: input generation, error metrics, bounds, reports.
# It uses the toolkit's types but calls none of its functions (so a mutant
# toolkit cannot bend the inputs); differential_support_link_check enforces it.
add_library(transforms_differential_support STATIC
  support/src/metrics.cc
  support/src/options.cc
  support/src/report.cc
  support/src/samples.cc)
add_library(transforms::differential_support ALIAS transforms_differential_support)
target_include_directories(transforms_differential_support PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/support/include ${PROJECT_SOURCE_DIR}/lib/include)
target_compile_features(transforms_differential_support PUBLIC cxx_std_20)
target_link_libraries(transforms_differential_support PUBLIC
  transforms::reference fmt::fmt nlohmann_json::nlohmann_json)
transforms_set_warnings(transforms_differential_support)

# --- the suites ---------------------------------------------------------------------
# Each suite is its comparison file, its test file and the shared main, linked
# against the toolkit under test (so the mutation suite relinks it against each
# mutant toolkit).
set(_diff ${CMAKE_CURRENT_SOURCE_DIR})
set(_diff_link transforms::mujoco_adapter transforms::eigen_adapter transforms::ceres_adapter
  transforms::differential_support)
set(_diff_suites mujoco_quaternion mujoco_rotation mujoco_kinematics mujoco_frame eigen_oracle
  ceres_oracle)

foreach(suite IN LISTS _diff_suites)
  transforms_add_differential_test(differential_${suite}_test
    comparisons/${suite}.cc test/${suite}_test.cc test/differential_main.cc LINK ${_diff_link})
  target_include_directories(differential_${suite}_test PRIVATE ${_diff}/comparisons ${_diff}/test)
endforeach()

# The scipy oracle: its reference values are generated at test time, by the
# fixture differential_scipy_reference, from a fixed seed into the build folder
# (never checked in), and read by differential_scipy_oracle_test. Debian's
# python3 (/usr/bin) is the one with python3-scipy; set TRANSFORMS_SCIPY_PYTHON
# to use another. Kept out of the mutation suite (NO_MUTANTS): its input is a
# file that only the fixture writes.
find_program(TRANSFORMS_SCIPY_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED
  DOC "a python3 with scipy 1.10 and numpy (Debian: python3-scipy python3-numpy)")
set(TRANSFORMS_SCIPY_SEED 16 CACHE STRING "seed of the scipy reference values")
set(_scipy_reference ${CMAKE_CURRENT_BINARY_DIR}/scipy/scipy_reference.json)
add_test(NAME differential_scipy_reference
  COMMAND ${TRANSFORMS_SCIPY_PYTHON} ${_diff}/scipy/scipy_reference.py
          --seed ${TRANSFORMS_SCIPY_SEED} --out ${_scipy_reference})
set_tests_properties(differential_scipy_reference PROPERTIES
  LABELS differential FIXTURES_SETUP scipy_reference TIMEOUT 600)
transforms_add_differential_test(differential_scipy_oracle_test
  comparisons/scipy_oracle.cc test/scipy_oracle_test.cc test/differential_main.cc
  LINK ${_diff_link} NO_MUTANTS TIMEOUT 300)
target_include_directories(differential_scipy_oracle_test PRIVATE ${_diff}/comparisons ${_diff}/test)
set_tests_properties(differential_scipy_oracle_test PROPERTIES
  FIXTURES_REQUIRED scipy_reference ENVIRONMENT TRANSFORMS_SCIPY_REFERENCE=${_scipy_reference})

# The seams and the harness itself (not comparisons: nothing to relink against
# mutants).
transforms_add_differential_test(differential_eigen_adapter_test test/eigen_adapter_test.cc
  LINK transforms::eigen_adapter NO_MUTANTS)
transforms_add_differential_test(differential_support_test test/support_test.cc
  LINK transforms::differential_support NO_MUTANTS)

# The support library must not call the toolkit (a mutant would bend the
# inputs it is tested on): no undefined transforms:: symbol outside
# transforms::diff:: or transforms::reference:: in its archive.
add_test(NAME differential_support_link_check
  COMMAND ${CMAKE_COMMAND} -DARCHIVE=$<TARGET_FILE:transforms_differential_support> -DNM=${CMAKE_NM}
          -DALLOWED=transforms::diff::,transforms::reference:: -P ${_diff}/reference/link_check.cmake)
set_tests_properties(differential_support_link_check PROPERTIES LABELS differential)

# The whole set in one process, timed: the million-sample measurement (a tool,
# not a timed test) and the one report covering every comparison. The smoke
# test only proves it runs and agrees, on few samples.
list(TRANSFORM _diff_suites PREPEND comparisons/ OUTPUT_VARIABLE _diff_comparisons)
list(TRANSFORM _diff_comparisons APPEND .cc)
add_executable(differential_run tools/differential_run.cc ${_diff_comparisons})
target_include_directories(differential_run PRIVATE ${_diff}/comparisons)
target_link_libraries(differential_run PRIVATE transforms::transforms ${_diff_link} CLI11::CLI11 Threads::Threads)
target_compile_definitions(differential_run PRIVATE
  TRANSFORMS_DIFF_BUILD_TYPE="$<IF:$<CONFIG:>,none,$<CONFIG>>")
transforms_set_warnings(differential_run)
add_test(NAME differential_run_smoke
  COMMAND differential_run --samples 2000 --jobs 2 --report ${CMAKE_CURRENT_BINARY_DIR}/reports/differential_run_smoke.json)
set_tests_properties(differential_run_smoke PROPERTIES LABELS differential TIMEOUT 60)

# The chapter demo (its own issue and owner).
add_subdirectory(demo)

# The accuracy certificate: every operation against MPFR, its worst input
# searched (accuracy/README.md); before check/, which links its reference.
add_subdirectory(accuracy)

# transforms_check: the harness pointed at anyone's implementation (check/README.md).
add_subdirectory(check)
