# The mutation suite (label mutation): the classic bugs compiled into copies of
# the toolkit, every suite relinked against each, and the results checked
# against each mutant's documented signature. See README.md.
#
# The mutants themselves are listed once, in signatures.json; each one's
# definition guards a block in lib/src/*.cc. Everything built here is
# EXCLUDE_FROM_ALL: the test mutation_build (a fixture of the others) builds it,
# so `ctest -L mutation` is self-contained and a normal build pays nothing.
option(TRANSFORMS_BUILD_MUTANTS "Build and register the mutation suite (label mutation)" ON)
if(NOT TRANSFORMS_BUILD_MUTANTS)
  return()
endif()
set(TRANSFORMS_MUTATION_JOBS 2 CACHE STRING "Parallel jobs for building and running the mutation suite")

find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(mujoco REQUIRED)
# Packages the suites may link: their imported targets must be visible here too,
# where the mutant executables are linked.
find_package(rapidcheck QUIET)
find_package(Eigen3 QUIET NO_MODULE)
find_package(fmt QUIET)
find_package(Threads QUIET)

# --- the registry ---------------------------------------------------------------
set(signatures_file ${CMAKE_CURRENT_SOURCE_DIR}/signatures.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${signatures_file})
file(READ ${signatures_file} signatures)
string(JSON mutant_count LENGTH "${signatures}" mutants)
math(EXPR last_mutant "${mutant_count} - 1")

# A guard belongs in a compiled library source: in a header it would be compiled
# into every suite, which then could not be built once.
file(GLOB_RECURSE headers ${PROJECT_SOURCE_DIR}/lib/include/*.h ${PROJECT_SOURCE_DIR}/lib/src/*.h)
foreach(header IN LISTS headers)
  file(STRINGS ${header} hits REGEX "TRANSFORMS_MUTANT_")
  if(hits)
    message(FATAL_ERROR "${header} mentions TRANSFORMS_MUTANT_: mutant blocks go in lib/src/*.cc only")
  endif()
endforeach()

# --- built once, relinked per mutant ----------------------------------------------
# A run relinks every suite once per mutant (hundreds of small links); gold does
# each in well under half the time of the default linker. Only the mutant
# executables use it; the shipped library and the suites are untouched.
include(CheckLinkerFlag)
check_linker_flag(CXX "-fuse-ld=gold" TRANSFORMS_LINKER_HAS_GOLD)
if(TRANSFORMS_LINKER_HAS_GOLD)
  set(TRANSFORMS_MUTANT_LINK_OPTIONS -fuse-ld=gold)
endif()
transforms_add_mutation_test(mutation_signature_test signature_test.cc
  LINK transforms::mujoco_adapter transforms::reference)
transforms_add_mutation_program(mutation_scene scene.cc
  LINK transforms::mujoco_adapter transforms::reference nlohmann_json::nlohmann_json)

set(defines)
foreach(i RANGE ${last_mutant})
  string(JSON id GET "${signatures}" mutants ${i} id)
  string(JSON define GET "${signatures}" mutants ${i} define)
  transforms_add_mutant(${id} DEFINE ${define})
  list(APPEND defines ${define})
endforeach()

# Every guard in the library is a registered mutant (a typo would be a block
# no build ever switches on).
foreach(source IN LISTS TRANSFORMS_LIB_SOURCES)
  file(STRINGS ${source} lines REGEX "TRANSFORMS_MUTANT_")
  string(REGEX MATCHALL "TRANSFORMS_MUTANT_[A-Z0-9_]+" used "${lines}")
  foreach(define IN LISTS used)
    if(NOT define IN_LIST defines)
      message(FATAL_ERROR "${source} guards a block with ${define}, which is not in mutants/signatures.json")
    endif()
  endforeach()
endforeach()

# --- the driver -------------------------------------------------------------------
add_executable(mutation_driver EXCLUDE_FROM_ALL
  driver/main.cc driver/process.cc driver/report.cc driver/signatures.cc driver/suite_run.cc)
target_link_libraries(mutation_driver PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_features(mutation_driver PRIVATE cxx_std_20)
transforms_set_warnings(mutation_driver)

# --- the manifest: what was built, for the driver ------------------------------
function(_mutation_json_string out value)
  string(REPLACE "\\" "\\\\" value "${value}")
  string(REPLACE "\"" "\\\"" value "${value}")
  set(${out} "\"${value}\"" PARENT_SCOPE)
endfunction()

get_property(suites GLOBAL PROPERTY TRANSFORMS_MUTATION_SUITES)
set(suite_entries)
foreach(suite IN LISTS suites)
  get_target_property(label ${suite} TRANSFORMS_SUITE_LABEL)
  get_target_property(environment ${suite} TRANSFORMS_SUITE_ENVIRONMENT)
  set(environment_entries)
  if(environment)
    foreach(assignment IN LISTS environment)
      _mutation_json_string(quoted "${assignment}")
      list(APPEND environment_entries "${quoted}")
    endforeach()
  endif()
  list(JOIN environment_entries ", " environment_entries)
  list(APPEND suite_entries
    "    {\"name\": \"${suite}\", \"label\": \"${label}\", \"executable\": \"$<TARGET_FILE:${suite}>\", \"environment\": [${environment_entries}]}")
endforeach()
list(JOIN suite_entries ",\n" suite_entries)

set(mutant_entries)
set(all_mutant_targets)
get_property(mutants GLOBAL PROPERTY TRANSFORMS_MUTANTS)
foreach(id IN LISTS mutants)
  string(MAKE_C_IDENTIFIER ${id} tag)
  get_target_property(define transforms_mutant_${tag} TRANSFORMS_MUTANT_DEFINE)
  get_target_property(sources transforms_mutant_${tag} TRANSFORMS_MUTANT_SOURCES)
  get_target_property(executables transforms_mutant_${tag} TRANSFORMS_MUTANT_EXECUTABLES)
  set(source_entries)
  foreach(source IN LISTS sources)
    file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${source})
    list(APPEND source_entries "\"${relative}\"")
  endforeach()
  list(JOIN source_entries ", " source_entries)
  set(executable_entries)
  set(scene_path)
  foreach(pair IN LISTS executables)
    string(REPLACE "=" ";" pair "${pair}")
    list(GET pair 0 base)
    list(GET pair 1 exe)
    list(APPEND all_mutant_targets ${exe})
    if(base STREQUAL "mutation_scene")
      set(scene_path "$<TARGET_FILE:${exe}>")
    elseif(base IN_LIST suites)
      list(APPEND executable_entries "\"${base}\": \"$<TARGET_FILE:${exe}>\"")
    endif()
  endforeach()
  list(JOIN executable_entries ",\n        " executable_entries)
  list(APPEND mutant_entries "    {\"id\": \"${id}\", \"define\": \"${define}\", \"sources\": [${source_entries}],
      \"scene\": \"${scene_path}\",
      \"suites\": {
        ${executable_entries}}}")
endforeach()
list(JOIN mutant_entries ",\n" mutant_entries)

set(manifest ${CMAKE_CURRENT_BINARY_DIR}/manifest.json)
file(GENERATE OUTPUT ${manifest} CONTENT "{
  \"signatures\": \"${signatures_file}\",
  \"output_dir\": \"${CMAKE_CURRENT_BINARY_DIR}/results\",
  \"scene\": \"$<TARGET_FILE:mutation_scene>\",
  \"scene_measurements\": [\"quat_convention\", \"compose_order\", \"point_vs_frame\"],
  \"suites\": [
${suite_entries}
  ],
  \"mutants\": [
${mutant_entries}
  ]
}
")

# --- the driver's self-test: fake suites that fail, crash and hang on purpose ---
add_executable(mutation_fake_suite EXCLUDE_FROM_ALL selftest/fake_suite.cc)
target_link_libraries(mutation_fake_suite PRIVATE GTest::gtest)
transforms_set_warnings(mutation_fake_suite)
set(fake_dir ${CMAKE_CURRENT_BINARY_DIR}/selftest)
set(fake_copies)
foreach(mode IN ITEMS pass fail crash hang flood slow interact scene)
  list(APPEND fake_copies ${fake_dir}/mutation_fake_suite_${mode})
endforeach()
add_custom_command(OUTPUT ${fake_copies}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fake_dir}
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:mutation_fake_suite> ${fake_dir}/mutation_fake_suite_pass
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:mutation_fake_suite> ${fake_dir}/mutation_fake_suite_fail
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:mutation_fake_suite> ${fake_dir}/mutation_fake_suite_crash
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:mutation_fake_suite> ${fake_dir}/mutation_fake_suite_hang
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:mutation_fake_suite> ${fake_dir}/mutation_fake_suite_flood
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:mutation_fake_suite> ${fake_dir}/mutation_fake_suite_slow
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:mutation_fake_suite> ${fake_dir}/mutation_fake_suite_interact
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:mutation_fake_suite> ${fake_dir}/mutation_fake_suite_scene
  DEPENDS mutation_fake_suite VERBATIM)
add_custom_target(mutation_fake_suites DEPENDS ${fake_copies})
function(_mutation_fake_manifest path baseline)
  set(entries)
  foreach(pair IN ITEMS as-documented:FAKE_AS_DOCUMENTED:fail documented-survivor:FAKE_DOCUMENTED_SURVIVOR:pass
                        crash:FAKE_CRASH:crash hang:FAKE_HANG:hang wrong-signature:FAKE_WRONG_SIGNATURE:fail
                        wrong-magnitude:FAKE_WRONG_MAGNITUDE:fail false-equivalent:FAKE_FALSE_EQUIVALENT:fail
                        misspelt-pattern:FAKE_MISSPELT_PATTERN:fail flood:FAKE_FLOOD:flood
                        slow:FAKE_SLOW:slow interact:FAKE_INTERACT:interact)
    string(REPLACE ":" ";" pair "${pair}")
    list(GET pair 0 id)
    list(GET pair 1 define)
    list(GET pair 2 mode)
    list(APPEND entries "    {\"id\": \"${id}\", \"define\": \"${define}\", \"sources\": [], \"scene\": \"${fake_dir}/mutation_fake_suite_scene\", \"suites\": {\"fake\": \"${fake_dir}/mutation_fake_suite_${mode}\"}}")
  endforeach()
  list(JOIN entries ",\n" entries)
  file(WRITE ${path} "{
  \"signatures\": \"${CMAKE_CURRENT_SOURCE_DIR}/selftest/signatures.json\",
  \"output_dir\": \"${fake_dir}/results\",
  \"scene\": \"${fake_dir}/mutation_fake_suite_scene\",
  \"scene_measurements\": [\"quat_convention\"],
  \"suites\": [{\"name\": \"fake\", \"label\": \"unit\", \"executable\": \"${fake_dir}/mutation_fake_suite_${baseline}\"}],
  \"mutants\": [
${entries}
  ]
}
")
endfunction()
_mutation_fake_manifest(${fake_dir}/green_manifest.json pass)
_mutation_fake_manifest(${fake_dir}/red_manifest.json fail)

# --- everything the label needs, built by its fixture ---------------------------
add_custom_target(transforms_mutation_all)
add_dependencies(transforms_mutation_all mutation_driver mutation_scene mutation_fake_suites ${suites}
  ${all_mutant_targets})

add_test(NAME mutation_build
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target transforms_mutation_all
          --parallel ${TRANSFORMS_MUTATION_JOBS})
set_tests_properties(mutation_build PROPERTIES LABELS mutation FIXTURES_SETUP transforms_mutation_build
  RUN_SERIAL TRUE TIMEOUT 1800)

add_test(NAME mutation_suite
  COMMAND mutation_driver --manifest ${manifest} --jobs ${TRANSFORMS_MUTATION_JOBS})
set_tests_properties(mutation_suite PROPERTIES LABELS mutation FIXTURES_REQUIRED transforms_mutation_build
  RUN_SERIAL TRUE TIMEOUT 1800)

add_test(NAME mutation_driver_selftest
  COMMAND ${CMAKE_COMMAND} -DDRIVER=$<TARGET_FILE:mutation_driver> -DGREEN=${fake_dir}/green_manifest.json
          -DRED=${fake_dir}/red_manifest.json -DOUT=${fake_dir}/results
          -P ${CMAKE_CURRENT_SOURCE_DIR}/selftest/check_selftest.cmake)
set_tests_properties(mutation_driver_selftest PROPERTIES LABELS mutation
  FIXTURES_REQUIRED transforms_mutation_build TIMEOUT 120)

# --- TaggedFrame: the two direction bugs must not compile (fmt-style) ------------
set(check ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/check_compile.cmake)
set(snippet_args -DCOMPILER=${CMAKE_CXX_COMPILER}
  -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/tagged_frame_names.cc
  -DINCLUDE=${PROJECT_SOURCE_DIR}/lib/include "-DFLAGS=-Wall -Wextra -Wpedantic -Wshadow -Werror")
foreach(case IN ITEMS COMPOSE_REVERSED:fails:compose COMPOSE_IN_ORDER:compiles:
                      POINT_FORWARD:fails:Point POINT_THROUGH_INVERSE:compiles:)
  string(REPLACE ":" ";" case "${case}")
  list(GET case 0 name)
  list(GET case 1 expect)
  list(GET case 2 regex)
  string(TOLOWER ${name} lower)
  set(args -DCASE=${name} -DEXPECT=${expect})
  if(regex)
    list(APPEND args -DERROR_REGEX=${regex})
  endif()
  add_test(NAME mutation_tagged_frame_${lower}_${expect} COMMAND ${CMAKE_COMMAND} ${snippet_args} ${args} -P ${check})
  set_tests_properties(mutation_tagged_frame_${lower}_${expect} PROPERTIES LABELS mutation TIMEOUT 60)
endforeach()
# Sanity pair: the checker, given the wrong expectation, must fail -- and say why.
add_test(NAME mutation_tagged_frame_checker_rejects_a_compiling_case
  COMMAND ${CMAKE_COMMAND} ${snippet_args} -DCASE=COMPOSE_IN_ORDER -DEXPECT=fails -DERROR_REGEX=compose -P ${check})
set_tests_properties(mutation_tagged_frame_checker_rejects_a_compiling_case PROPERTIES LABELS mutation TIMEOUT 60
  PASS_REGULAR_EXPRESSION "case COMPOSE_IN_ORDER must NOT compile but does")
add_test(NAME mutation_tagged_frame_checker_rejects_a_broken_case
  COMMAND ${CMAKE_COMMAND} ${snippet_args} -DCASE=COMPOSE_REVERSED -DEXPECT=compiles -P ${check})
set_tests_properties(mutation_tagged_frame_checker_rejects_a_broken_case PROPERTIES LABELS mutation TIMEOUT 60
  PASS_REGULAR_EXPRESSION "case COMPOSE_REVERSED must compile but does not")
