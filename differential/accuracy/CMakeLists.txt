# The accuracy certificate: every public operation of lib/ against an MPFR
# reference, its worst input searched (README.md). MPFR (libmpfr-dev) is
# found here, not by lib/, which depends on nothing.
find_path(TRANSFORMS_MPFR_INCLUDE_DIR mpfr.h REQUIRED DOC "MPFR's header (libmpfr-dev)")
find_library(TRANSFORMS_MPFR_LIBRARY mpfr REQUIRED DOC "MPFR (libmpfr-dev)")
find_library(TRANSFORMS_GMP_LIBRARY gmp REQUIRED DOC "GMP, MPFR's base (libgmp-dev)")

set(_acc ${CMAKE_CURRENT_SOURCE_DIR})
add_library(transforms_accuracy STATIC
  src/mp.cc src/exact.cc src/measure.cc src/search.cc src/certificate.cc src/registry.cc
  src/ops_algebra.cc src/ops_rotation.cc src/ops_lie.cc src/ops_frame.cc src/ops_euler.cc
  src/ops_nearest.cc src/twins.cc)
add_library(transforms::accuracy ALIAS transforms_accuracy)
target_include_directories(transforms_accuracy PUBLIC ${_acc}/include)
target_include_directories(transforms_accuracy SYSTEM PUBLIC ${TRANSFORMS_MPFR_INCLUDE_DIR})
target_link_libraries(transforms_accuracy PUBLIC transforms::transforms transforms::reference
  transforms::mujoco_adapter transforms::eigen_adapter nlohmann_json::nlohmann_json
  ${TRANSFORMS_MPFR_LIBRARY} ${TRANSFORMS_GMP_LIBRARY})
# Header-only from the support library: the seeded generator (rng.h).
target_include_directories(transforms_accuracy PUBLIC ${PROJECT_SOURCE_DIR}/differential/support/include)
transforms_set_warnings(transforms_accuracy)
# The reference mixes double inputs into long double and MPFR arithmetic on
# purpose; clang's -Wdouble-promotion flags each such promotion (GCC's does
# not flag these), so clang builds it without that one warning.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(transforms_accuracy PRIVATE -Wno-double-promotion)
endif()

# The same reference without the toolkit (every op's `ours` empty, no twins):
# what transforms_check links, since the checker never links the toolkit.
# accuracy_reference_link_check enforces it, as reference_link_check does.
add_library(transforms_accuracy_reference STATIC
  src/mp.cc src/exact.cc src/measure.cc src/search.cc src/certificate.cc src/registry.cc
  src/ops_algebra.cc src/ops_rotation.cc src/ops_lie.cc src/ops_frame.cc src/ops_euler.cc
  src/ops_nearest.cc)
add_library(transforms::accuracy_reference ALIAS transforms_accuracy_reference)
target_compile_definitions(transforms_accuracy_reference PRIVATE TRANSFORMS_ACCURACY_REFERENCE_ONLY)
target_include_directories(transforms_accuracy_reference PUBLIC ${_acc}/include
  ${PROJECT_SOURCE_DIR}/differential/support/include ${PROJECT_SOURCE_DIR}/lib/include)
target_include_directories(transforms_accuracy_reference SYSTEM PUBLIC ${TRANSFORMS_MPFR_INCLUDE_DIR})
target_link_libraries(transforms_accuracy_reference PUBLIC transforms::reference
  nlohmann_json::nlohmann_json ${TRANSFORMS_MPFR_LIBRARY} ${TRANSFORMS_GMP_LIBRARY})
transforms_set_warnings(transforms_accuracy_reference)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(transforms_accuracy_reference PRIVATE -Wno-double-promotion)
endif()
add_test(NAME accuracy_reference_link_check
  COMMAND ${CMAKE_COMMAND} -DARCHIVE=$<TARGET_FILE:transforms_accuracy_reference> -DNM=${CMAKE_NM}
          -DALLOWED=transforms::accuracy::,transforms::reference::,transforms::diff::
          -P ${PROJECT_SOURCE_DIR}/differential/reference/link_check.cmake)
set_tests_properties(accuracy_reference_link_check PROPERTIES LABELS accuracy)

add_executable(accuracy_run tools/accuracy_run.cc)
target_link_libraries(accuracy_run PRIVATE transforms::accuracy CLI11::CLI11 Threads::Threads)
transforms_set_warnings(accuracy_run)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  target_compile_options(accuracy_run PRIVATE -Wno-double-promotion)
endif()

set(_certificate ${PROJECT_SOURCE_DIR}/lib/results/accuracy.json)
# Label accuracy: (1) accuracy_tool_test: every witness of the committed
# certificate re-evaluated against its bound (AccuracyCertificate), the
# reference checked against itself, the measure seen to fail on deliberately
# worse formulas; (2) accuracy_search: the search itself at the CI budget, a
# fresh look with seed 1 (it fails above a bound and prints its seed).
if(NOT DEFINED TRANSFORMS_ACCURACY_CI_BUDGET)
  set(TRANSFORMS_ACCURACY_CI_BUDGET 20000)
endif()
add_test(NAME accuracy_search COMMAND accuracy_run --budget ${TRANSFORMS_ACCURACY_CI_BUDGET} --jobs 2 --seed 1)
set_tests_properties(accuracy_search PROPERTIES LABELS accuracy TIMEOUT 300 PROCESSORS 2)
transforms_add_accuracy_test(accuracy_tool_test test/accuracy_tool_test.cc LINK transforms::accuracy)
target_include_directories(accuracy_tool_test_objects PRIVATE ${_acc}/src)
target_compile_definitions(accuracy_tool_test_objects PRIVATE
  TRANSFORMS_ACCURACY_CERTIFICATE="${_certificate}")
