# The toolkit: depends on nothing but the C++ standard library.
set(TRANSFORMS_LIB_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/assert.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/average.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/batch.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/batch_avx2.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/batch_avx512.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/batch_sse2.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/euler.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/format.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/frame.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/kinematics.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/lie.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/nearest_rotation.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/quaternion.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/result.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/rotation.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/se3.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/symmetric_eigen.cc
  ${CMAKE_CURRENT_SOURCE_DIR}/src/vector.cc
  CACHE INTERNAL "The library's sources, also compiled into each mutant variant")

# Before the target: CMAKE_INSTALL_INCLUDEDIR must be set when the
# INSTALL_INTERFACE below is read, in every build (with or without the
# harness, which includes GNUInstallDirs earlier), or the exported
# transformsTargets.cmake differs between a Release and a Debug build, and
# installing the second into the same prefix deletes the first's
# transformsTargets-<config>.cmake (seen by ci/consumer.sh).
include(GNUInstallDirs)
add_library(transforms ${TRANSFORMS_LIB_SOURCES})
add_library(transforms::transforms ALIAS transforms)
target_include_directories(transforms PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(transforms PUBLIC cxx_std_20)
# DEBUG_POSTFIX: a Debug build is libtransformsd.a, so that a Release and a
# Debug build install side by side into one prefix, each with its own
# transformsTargets-<config>.cmake, and find_package picks the one matching
# the consumer's build type (see cmake/transformsConfig.cmake.in).
set_target_properties(transforms PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME transforms
  DEBUG_POSTFIX d)
transforms_set_warnings(transforms)

# --- install, with an exported package: find_package(transforms) ----------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS transforms EXPORT transformsTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/transforms DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(TRANSFORMS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/transforms)
install(EXPORT transformsTargets NAMESPACE transforms:: DESTINATION ${TRANSFORMS_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/transformsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/transformsConfig.cmake INSTALL_DESTINATION ${TRANSFORMS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/transformsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/transformsConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/transformsConfigVersion.cmake ${PROJECT_SOURCE_DIR}/cmake/TransformsCheck.cmake
  DESTINATION ${TRANSFORMS_CMAKE_DIR})

# --- first tests of every function (label unit) ----------------------------------
if(TRANSFORMS_BUILD_HARNESS)
  foreach(unit IN ITEMS vector quaternion rotation kinematics lie frame tagged_frame random batch
                    euler nearest_rotation se3 average symmetric_eigen full_range debug_abort
                    messages boundary batch_env batch_env_empty public_api alloc_failure)
    transforms_add_unit_test(unit_${unit}_test test/${unit}_test.cc)
  endforeach()
  # TRANSFORMS_BATCH_KERNEL chooses the batch kernel; a value naming none (or
  # one the CPU cannot run) is an error naming it. unit_batch_test itself
  # forces each kernel in turn.
  foreach(kernel IN ITEMS auto sse2 avx2 avx512 no-such-kernel)
    add_test(NAME unit_batch_kernel_env_${kernel}
      COMMAND unit_batch_test --gtest_filter=BatchKernelEnvTest.*)
    set_tests_properties(unit_batch_kernel_env_${kernel} PROPERTIES
      LABELS unit TIMEOUT 60 ENVIRONMENT TRANSFORMS_BATCH_KERNEL=${kernel})
  endforeach()
  # The same code on a CPU without AVX-512: valgrind's (its x86-64 CPU has AVX2
  # and FMA but reports no AVX-512, whatever the host). There the refusals,
  # their lists of what the CPU can run and the fallback of the default choice
  # run, which on this AVX-512 host skip. Each entry fails if what it is for
  # did not happen (the output the host prints). Not under the sanitizers
  # (valgrind cannot run an ASan binary). The launcher is also the generated
  # mutants' (global property TRANSFORMS_NARROW_CPU_LAUNCHER; mutants/).
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT TRANSFORMS_SANITIZE)
    find_program(TRANSFORMS_VALGRIND valgrind REQUIRED)
    set(narrower_cpu ${TRANSFORMS_VALGRIND} --tool=none --quiet)
    set_property(GLOBAL PROPERTY TRANSFORMS_NARROW_CPU_LAUNCHER ${narrower_cpu})
    add_test(NAME unit_batch_test_without_avx512 COMMAND ${narrower_cpu} $<TARGET_FILE:unit_batch_test>)
    add_test(NAME unit_alloc_failure_test_without_avx512
      COMMAND ${narrower_cpu} $<TARGET_FILE:unit_alloc_failure_test>)
    add_test(NAME unit_batch_kernel_env_avx512_without_avx512
      COMMAND ${narrower_cpu} $<TARGET_FILE:unit_batch_test> --gtest_filter=BatchKernelEnvTest.*)
    set_tests_properties(unit_batch_test_without_avx512 unit_alloc_failure_test_without_avx512
      unit_batch_kernel_env_avx512_without_avx512 PROPERTIES LABELS unit TIMEOUT 300
      FAIL_REGULAR_EXPRESSION "this CPU runs every kernel|the variable's kernel runs here")
    set_tests_properties(unit_batch_kernel_env_avx512_without_avx512 PROPERTIES
      ENVIRONMENT TRANSFORMS_BATCH_KERNEL=avx512)
  endif()

  # --- the promise inventory (lib/tools/promises.py) -------------------------------
  # Every promise of the public headers' docs has a test that names it, no test
  # names a promise that is gone, and lib/results/promises.md is the table the
  # tags make; the selftest deletes one test's tags and adds a stale one, and
  # the check must report both.
  find_program(TRANSFORMS_PYTHON3 python3 REQUIRED)
  add_test(NAME unit_promises COMMAND ${TRANSFORMS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/promises.py)
  add_test(NAME unit_promises_selftest
    COMMAND ${TRANSFORMS_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tools/promises.py --selftest)
  set_tests_properties(unit_promises unit_promises_selftest PROPERTIES LABELS unit TIMEOUT 60)

  # --- what must not compile (fmt-style) -------------------------------------------
  # unit_<prefix>_compile_<case>_<expect> for each NAME:<fails|compiles>:<regex>
  # case of test/compile_fail/<source>, compiled with -DCASE_<NAME>; a failing
  # case must fail with an error matching <regex> (empty: any error).
  set(check ${CMAKE_CURRENT_SOURCE_DIR}/test/compile_fail/check_compile.cmake)
  set(compile_args -DCOMPILER=${CMAKE_CXX_COMPILER} -DINCLUDE=${CMAKE_CURRENT_SOURCE_DIR}/include
    "-DFLAGS=-Wall -Wextra -Wpedantic -Wshadow -Werror")
  function(transforms_add_compile_cases prefix source)
    foreach(case IN LISTS ARGN)
      string(REPLACE ":" ";" case "${case}")
      list(GET case 0 name)
      list(GET case 1 expect)
      list(GET case 2 regex)
      string(TOLOWER ${name} lower)
      set(args -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/test/compile_fail/${source} -DCASE=${name}
        -DEXPECT=${expect})
      if(regex)
        list(APPEND args -DERROR_REGEX=${regex})
      endif()
      set(test unit_${prefix}_compile_${lower}_${expect})
      add_test(NAME ${test} COMMAND ${CMAKE_COMMAND} ${compile_args} ${args} -P ${check})
      set_tests_properties(${test} PROPERTIES LABELS unit TIMEOUT 60)
    endforeach()
  endfunction()
  # TaggedFrame: the two direction bugs must not compile.
  # checks: tagged.direction_bugs_do_not_compile
  transforms_add_compile_cases(tagged_frame tagged_frame_names.cc
    COMPOSE_REVERSED:fails:compose COMPOSE_IN_ORDER:compiles:
    POINT_FORWARD:fails:Point POINT_THROUGH_INVERSE:compiles:)
  # An EulerSequence literal is checked at compile time (euler.h): a bad one is
  # a compile error raised in checked_literal, a good one compiles.
  # checks: euler.literal_compile_time
  transforms_add_compile_cases(euler_literal euler_literal.cc
    GOOD_LITERAL:compiles: NEIGHBOURS_EQUAL:fails:checked_literal MIXED_CASE:fails:checked_literal)
  set(snippet_args ${compile_args}
    -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/test/compile_fail/tagged_frame_names.cc)
  # Sanity pair: the checker, given the wrong expectation, must fail -- and say why.
  add_test(NAME unit_tagged_frame_compile_checker_rejects_a_compiling_case
    COMMAND ${CMAKE_COMMAND} ${snippet_args} -DCASE=COMPOSE_IN_ORDER -DEXPECT=fails -DERROR_REGEX=compose -P ${check})
  set_tests_properties(unit_tagged_frame_compile_checker_rejects_a_compiling_case PROPERTIES
    LABELS unit TIMEOUT 60 PASS_REGULAR_EXPRESSION "case COMPOSE_IN_ORDER must NOT compile but does")
  add_test(NAME unit_tagged_frame_compile_checker_rejects_a_broken_case
    COMMAND ${CMAKE_COMMAND} ${snippet_args} -DCASE=COMPOSE_REVERSED -DEXPECT=compiles -P ${check})
  set_tests_properties(unit_tagged_frame_compile_checker_rejects_a_broken_case PROPERTIES
    LABELS unit TIMEOUT 60 PASS_REGULAR_EXPRESSION "case COMPOSE_REVERSED must compile but does not")
endif()

# --- libFuzzer targets (TRANSFORMS_FUZZ, clang; ci/fuzz.sh) ----------------------
if(TRANSFORMS_FUZZ)
  add_subdirectory(test/fuzz)
endif()
