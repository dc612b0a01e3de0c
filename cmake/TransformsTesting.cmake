# One helper per kind of test. Each registers a CTest test with its label, so
# adding a test is one line in the suite's CMakeLists.txt:
#
#   transforms_add_unit_test(<name> <sources>...)          label: unit
#   transforms_add_property_test(<name> <sources>...)      label: property
#   transforms_add_differential_test(<name> <sources>...)  label: differential
#   transforms_add_demo_test(<name> COMMAND <cmd>...)      label: demo
#   transforms_add_bench(<name> <sources>...)              label: bench
#
#   transforms_add_mutation_test(<name> <sources>...)      label: mutation
#   transforms_add_mutant(<id> FILE <src> SOURCE <copy>) (no test; see below)
#
# Keyword arguments shared by the gtest helpers (unit, property, differential):
#   LIBRARY <target>   the toolkit target to link (default transforms::transforms).
#   LINK <targets>...  further libraries.
#   TIMEOUT <seconds>  CTest timeout (default 120).
#   NO_MUTANTS         keep this suite out of the mutation suite.
#
# Built once, relinked per mutant. A gtest suite's sources are compiled once,
# into the OBJECT library <name>_objects; the executable <name> is those
# objects linked with the toolkit. A suite that links the default toolkit is
# also listed in the global property TRANSFORMS_MUTATION_SUITES, and
# transforms_add_mutant (called from mutants/, which is added after every
# suite) links the same objects again against each mutant toolkit. So a mutant
# costs the compile of its one mutated library file, plus relinks; no suite is
# ever recompiled for a mutant. Settings given to <name> after the
# helper call (target_include_directories, target_compile_definitions,
# target_compile_options, target_sources, target_link_libraries) are moved to
# <name>_objects at the end of the calling directory, so they still reach the
# compile and every mutant's link. (Settings made with set_source_files_properties
# apply as usual: the objects are built in the same directory.)

# The packages the helpers link (GTest, rapidcheck, mujoco, benchmark) are
# found once, in the top-level CMakeLists.txt, before this file is included.
include(GoogleTest)

function(_transforms_add_gtest name label)
  cmake_parse_arguments(ARG "NO_MUTANTS" "LIBRARY;TIMEOUT" "LINK" ${ARGN})
  if(NOT ARG_LIBRARY)
    set(ARG_LIBRARY transforms::transforms)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_library(${name}_objects OBJECT ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name}_objects PRIVATE ${ARG_LIBRARY} ${ARG_LINK} GTest::gtest)
  transforms_set_warnings(${name}_objects)
  add_executable(${name} $<TARGET_OBJECTS:${name}_objects>)
  target_link_libraries(${name} PRIVATE ${ARG_LIBRARY} ${ARG_LINK} GTest::gtest GTest::gtest_main)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT ${ARG_TIMEOUT})
  # (EVAL so that ${name} is expanded now, not when the deferred call runs.)
  cmake_language(EVAL CODE "cmake_language(DEFER CALL _transforms_finish_gtest [[${name}]])")
  if(NOT ARG_NO_MUTANTS AND ARG_LIBRARY MATCHES "^(transforms::)?transforms$")
    set_target_properties(${name} PROPERTIES TRANSFORMS_SUITE_LABEL ${label})
    set_property(GLOBAL APPEND PROPERTY TRANSFORMS_MUTATION_SUITES ${name})
  endif()
endfunction()

# Deferred to the end of the directory that created the suite: moves what the
# caller added to the executable onto the objects that are actually compiled.
function(_transforms_finish_gtest name)
  get_target_property(sources ${name} SOURCES)
  set(extra ${sources})
  list(FILTER extra EXCLUDE REGEX "^\\$<TARGET_OBJECTS:")
  if(extra)
    target_sources(${name}_objects PRIVATE ${extra})
    set_property(TARGET ${name} PROPERTY SOURCES "$<TARGET_OBJECTS:${name}_objects>")
  endif()
  foreach(property IN ITEMS INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS)
    get_target_property(values ${name} ${property})
    if(values)
      set_property(TARGET ${name}_objects APPEND PROPERTY ${property} ${values})
    endif()
  endforeach()
  # Usage requirements (include directories, SYSTEM-ness, definitions) of
  # libraries linked after the helper call.
  get_target_property(libraries ${name} LINK_LIBRARIES)
  list(REMOVE_ITEM libraries GTest::gtest_main)
  if(libraries)
    target_link_libraries(${name}_objects PRIVATE ${libraries})
  endif()
  # The mutation suite runs the executable itself, not through CTest: it needs
  # the test's environment (e.g. RC_PARAMS), readable only from this directory.
  get_test_property(${name} ENVIRONMENT environment)
  if(environment)
    set_target_properties(${name} PROPERTIES TRANSFORMS_SUITE_ENVIRONMENT "${environment}")
  endif()
endfunction()

function(transforms_add_unit_test name)
  _transforms_add_gtest(${name} unit ${ARGN})
endfunction()

function(transforms_add_property_test name)
  _transforms_add_gtest(${name} property ${ARGN} LINK rapidcheck rapidcheck_gtest)
endfunction()

function(transforms_add_differential_test name)
  _transforms_add_gtest(${name} differential ${ARGN} LINK mujoco::mujoco)
endfunction()

# A check owned by the mutation suite itself (label mutation), e.g. the
# invariants the chapter's signatures say must survive; run like any suite and
# against every mutant.
function(transforms_add_mutation_test name)
  _transforms_add_gtest(${name} mutation ${ARGN})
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
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE transforms::transforms ${ARG_LINK} benchmark::benchmark)
  transforms_set_warnings(${name})
  add_test(NAME ${name} COMMAND ${name} --benchmark_min_time=0.001)
  set_tests_properties(${name} PROPERTIES LABELS bench TIMEOUT 300)
endfunction()

# --- mutants -------------------------------------------------------------------
# transforms_add_mutant(<id> FILE <library source> SOURCE <its mutated copy>)
#
# A mutant is the toolkit with one library source replaced by a mutated copy
# (mutants/ writes the copies from its catalog, mutants/catalog/*.json).
# Creates (all EXCLUDE_FROM_ALL):
#   transforms_mutant_<id>   the mutant toolkit: the copy, compiled exactly as
#                            the shipped library compiles FILE, plus the shipped
#                            library's own objects for every other file;
#   <suite>__<id>            per suite in TRANSFORMS_MUTATION_SUITES: the suite's
#                            objects linked against the mutant toolkit;
#   <program>__<id>          per program in TRANSFORMS_MUTATION_PROGRAMS (see
#                            transforms_add_mutation_program), likewise.
# So a mutant costs one compile plus relinks; no suite is ever recompiled.
# The mutant toolkit is linked whole-archive, so every toolkit symbol resolves
# to it even if another library on the link line drags in the real toolkit.
# FILE must be one of TRANSFORMS_LIB_SOURCES (a header would need every suite
# recompiled; see mutants/README.md).
# The variable TRANSFORMS_MUTANT_LINK_OPTIONS, if set by the caller, is added
# to every mutant executable's link (mutants/ uses it to pick a faster linker).
# Sets, on target transforms_mutant_<id>: TRANSFORMS_MUTANT_SOURCES (FILE) and
# TRANSFORMS_MUTANT_EXECUTABLES (suite=target pairs), and appends <id> to the
# global property TRANSFORMS_MUTANTS.
function(transforms_add_mutant id)
  cmake_parse_arguments(ARG "" "FILE;SOURCE" "" ${ARGN})
  if(NOT ARG_FILE IN_LIST TRANSFORMS_LIB_SOURCES)
    message(FATAL_ERROR "transforms_add_mutant(${id}): FILE ${ARG_FILE} is not one of "
                        "TRANSFORMS_LIB_SOURCES")
  endif()
  if(NOT ARG_SOURCE)
    message(FATAL_ERROR "transforms_add_mutant(${id}): SOURCE <the mutated copy> is required")
  endif()
  get_filename_component(stem ${ARG_FILE} NAME)
  string(REPLACE "." "\\." stem ${stem})
  get_filename_component(file_dir ${ARG_FILE} DIRECTORY)
  string(MAKE_C_IDENTIFIER ${id} tag)
  set(library transforms_mutant_${tag})
  add_library(${library} STATIC EXCLUDE_FROM_ALL ${ARG_SOURCE}
    "$<FILTER:$<TARGET_OBJECTS:transforms>,EXCLUDE,/${stem}\\.o$>")
  # Compiled exactly as the shipped library; the copy's own folder holds no
  # private header, so FILE's folder is searched for them.
  target_include_directories(${library}
    PUBLIC $<TARGET_PROPERTY:transforms,INTERFACE_INCLUDE_DIRECTORIES>
    PRIVATE ${file_dir} $<TARGET_PROPERTY:transforms,INCLUDE_DIRECTORIES>)
  target_compile_definitions(${library} PRIVATE $<TARGET_PROPERTY:transforms,COMPILE_DEFINITIONS>)
  target_compile_options(${library} PRIVATE $<TARGET_PROPERTY:transforms,COMPILE_OPTIONS>)
  target_compile_features(${library} PUBLIC cxx_std_20)
  target_link_libraries(${library} PUBLIC $<TARGET_PROPERTY:transforms,INTERFACE_LINK_LIBRARIES>)
  get_target_property(pic transforms POSITION_INDEPENDENT_CODE)
  set_target_properties(${library} PROPERTIES
    POSITION_INDEPENDENT_CODE "${pic}"
    ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${id}
    TRANSFORMS_MUTANT_SOURCES "${ARG_FILE}")

  get_property(suites GLOBAL PROPERTY TRANSFORMS_MUTATION_SUITES)
  get_property(programs GLOBAL PROPERTY TRANSFORMS_MUTATION_PROGRAMS)
  foreach(base IN LISTS suites programs)
    _transforms_link_mutant_executable(${id} ${base} ${library})
  endforeach()
  set_property(GLOBAL APPEND PROPERTY TRANSFORMS_MUTANTS ${id})
endfunction()

# <base>__<id>: the objects of suite or program <base> linked with the mutant
# toolkit <library> in place of the real one.
function(_transforms_link_mutant_executable id base library)
  string(MAKE_C_IDENTIFIER ${id} tag)
  set(exe ${base}__${tag})
  add_executable(${exe} EXCLUDE_FROM_ALL $<TARGET_OBJECTS:${base}_objects>)
  get_target_property(libraries ${base} LINK_LIBRARIES)
  list(REMOVE_ITEM libraries transforms::transforms transforms)
  foreach(item IN LISTS libraries)
    if(item MATCHES "::" AND NOT TARGET ${item})
      message(FATAL_ERROR "transforms_add_mutant(${id}): ${base} links ${item}, an imported target not "
                          "visible here; find_package() its package in ${CMAKE_CURRENT_LIST_FILE}")
    endif()
  endforeach()
  target_link_libraries(${exe} PRIVATE $<LINK_LIBRARY:WHOLE_ARCHIVE,${library}> ${libraries})
  if(TRANSFORMS_MUTANT_LINK_OPTIONS)
    target_link_options(${exe} PRIVATE ${TRANSFORMS_MUTANT_LINK_OPTIONS})
  endif()
  set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${id}
    OUTPUT_NAME ${base})
  set_property(TARGET ${library} APPEND PROPERTY TRANSFORMS_MUTANT_EXECUTABLES "${base}=${exe}")
endfunction()

# transforms_add_mutation_program(<name> <sources>... [LINK <targets>...])
#
# A program (not a test) built like a suite: compiled once, linked with the
# toolkit as <name> and with every mutant as <name>__<id>. The mutation suite
# uses one to measure each mutant on the chapter's scene. Call it before the
# transforms_add_mutant calls.
function(transforms_add_mutation_program name)
  cmake_parse_arguments(ARG "" "" "LINK" ${ARGN})
  add_library(${name}_objects OBJECT ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name}_objects PRIVATE transforms::transforms ${ARG_LINK})
  transforms_set_warnings(${name}_objects)
  add_executable(${name} $<TARGET_OBJECTS:${name}_objects>)
  target_link_libraries(${name} PRIVATE transforms::transforms ${ARG_LINK})
  set_property(GLOBAL APPEND PROPERTY TRANSFORMS_MUTATION_PROGRAMS ${name})
endfunction()
