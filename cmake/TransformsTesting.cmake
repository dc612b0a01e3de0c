# One helper per kind of test. Each registers a CTest test with its label, so
# adding a test is one line in the suite's CMakeLists.txt:
#
#   transforms_add_unit_test(<name> <sources>...)          label: unit
#   transforms_add_property_test(<name> <sources>...)      label: property
#   transforms_add_differential_test(<name> <sources>...)  label: differential
#   transforms_add_demo_test(<name> COMMAND <cmd>...)      label: demo
#   transforms_add_bench(<name> <sources>...)              label: bench
#
# (The mutation suite registers its own tests, labelled mutation, in
# mutants/CMakeLists.txt: a mutant is a library variant, not a test file.)
#
# Keyword arguments shared by the source-based helpers:
#   LIBRARY <target>   the toolkit target to link (default transforms::transforms);
#                      the mutation suite links the same tests against a mutant.
#   LINK <targets>...  further libraries.
#   TIMEOUT <seconds>  CTest timeout (default 120).

find_package(GTest REQUIRED)
include(GoogleTest)

function(_transforms_add_gtest name label)
  cmake_parse_arguments(ARG "" "LIBRARY;TIMEOUT" "LINK" ${ARGN})
  if(NOT ARG_LIBRARY)
    set(ARG_LIBRARY transforms::transforms)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARY} ${ARG_LINK} GTest::gtest GTest::gtest_main)
  transforms_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${ARG_TIMEOUT})
endfunction()

function(transforms_add_unit_test name)
  _transforms_add_gtest(${name} unit ${ARGN})
endfunction()

function(transforms_add_property_test name)
  find_package(rapidcheck REQUIRED)
  _transforms_add_gtest(${name} property ${ARGN} LINK rapidcheck rapidcheck_gtest)
endfunction()

function(transforms_add_differential_test name)
  find_package(mujoco REQUIRED)
  _transforms_add_gtest(${name} differential ${ARGN} LINK mujoco::mujoco)
endfunction()

function(transforms_add_demo_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT;WORKING_DIRECTORY" "COMMAND" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 60)
  endif()
  if(NOT ARG_WORKING_DIRECTORY)
    set(ARG_WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endif()
  add_test(NAME ${name} COMMAND ${ARG_COMMAND} WORKING_DIRECTORY ${ARG_WORKING_DIRECTORY})
  set_tests_properties(${name} PROPERTIES LABELS demo TIMEOUT ${ARG_TIMEOUT})
endfunction()

# A Google Benchmark executable, registered as a test that runs it once,
# briefly, only to prove it runs (label bench). Timing is never asserted.
function(transforms_add_bench name)
  cmake_parse_arguments(ARG "" "" "LINK" ${ARGN})
  find_package(benchmark REQUIRED)
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE transforms::transforms ${ARG_LINK} benchmark::benchmark)
  transforms_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name} --benchmark_min_time=0.001)
  set_tests_properties(${name} PROPERTIES LABELS bench TIMEOUT 300)
endfunction()
