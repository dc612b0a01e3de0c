# The mutation suite (label mutation): the classic bugs compiled into copies of
# the toolkit, every suite relinked against each, and the results checked
# against each mutant's documented signature. See README.md.
#
# The mutants are data: mutants/catalog/*.json. Each entry names one library
# file, an exact text in it and its replacement; catalog.cmake writes the
# mutated copy into this build folder (lib/src is never touched). Every file of
# the catalog is checked at configure time; the entries of the set "mutation"
# (catalog/mutation.json, which also holds their signatures) are built here,
# the others are the seen-failing tools' (their copies are written for them).
# Everything built here is EXCLUDE_FROM_ALL: the test mutation_build (a fixture
# of the others) builds it, so `ctest -L mutation` is self-contained and a
# normal build pays nothing. (Switched off with TRANSFORMS_BUILD_MUTANTS, which
# the top-level CMakeLists.txt declares.)
set(TRANSFORMS_MUTATION_JOBS 2 CACHE STRING "Parallel jobs for building and running the mutation suite")

# The packages are found once, at the top level (their imported targets are
# visible here, where the mutant executables are linked).
include(${CMAKE_CURRENT_SOURCE_DIR}/catalog.cmake)

# --- built once, relinked per mutant ----------------------------------------------
# A run relinks every suite once per mutant (hundreds of small links); gold does
# each in well under half the time of the default linker. Only the mutant
# executables use it; the shipped library and the suites are untouched.
include(CheckLinkerFlag)
# (Not under the sanitizers: gold warns about every ASan-local symbol of a
# shared mutant, thousands of lines, and that build links only a few dozen.)
check_linker_flag(CXX "-fuse-ld=gold" TRANSFORMS_LINKER_HAS_GOLD)
if(TRANSFORMS_LINKER_HAS_GOLD AND NOT TRANSFORMS_SANITIZE)
  set(TRANSFORMS_MUTANT_LINK_OPTIONS -fuse-ld=gold)
endif()
transforms_add_mutation_test(mutation_signature_test signature_test.cc
  LINK transforms::mujoco_adapter transforms::reference)
transforms_add_mutation_program(mutation_scene scene.cc
  LINK transforms::mujoco_adapter transforms::reference nlohmann_json::nlohmann_json)

# --- the catalog: every entry checked and its copy written; the sets built ------
# "mutation" (catalog/mutation.json, with signatures) is built for the label
# mutation; "generated" (catalog/generated.json, written by generate.py) for the
# label mutation-generated: its CI sample (the catalog's "ci_sample" ids) by
# default, all of it with -DTRANSFORMS_MUTATION_GENERATED=all, none with OFF.
set(TRANSFORMS_MUTATION_GENERATED sample CACHE STRING
  "Generated mutants built for the label mutation-generated: sample (the CI sample), all, realistic (the r- entries), or OFF")
set_property(CACHE TRANSFORMS_MUTATION_GENERATED PROPERTY STRINGS sample all realistic OFF)
set(TRANSFORMS_MUTATION_GENERATED_IDS "" CACHE STRING
  "If set, exactly these generated mutants are built (ci/sanitize.sh's Debug + ASan pass)")
set(mutation_catalog ${CMAKE_CURRENT_SOURCE_DIR}/catalog/mutation.json)
set(generated_catalog ${CMAKE_CURRENT_SOURCE_DIR}/catalog/generated.json)
# The generated set's suites, linked once against the toolkit as a shared
# library; its source mutants swap that library (see transforms_add_mutant).
set(shared_dir ${CMAKE_CURRENT_BINARY_DIR}/shared)
transforms_add_shared_suites(${shared_dir})
set(generated_stale)
file(GLOB catalogs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/catalog/*.json)
foreach(catalog IN LISTS catalogs)
  if(catalog STREQUAL generated_catalog)
    transforms_apply_mutant_catalog(${catalog} entries generated_stale)
  else()
    transforms_apply_mutant_catalog(${catalog} entries)
  endif()
  if(catalog STREQUAL generated_catalog AND TRANSFORMS_MUTATION_GENERATED)
    set(wanted ${TRANSFORMS_MUTATION_GENERATED_IDS})
    if(NOT wanted AND TRANSFORMS_MUTATION_GENERATED STREQUAL "sample")
      file(READ ${catalog} document)
      string(JSON count LENGTH "${document}" ci_sample)
      math(EXPR last "${count} - 1")
      foreach(i RANGE ${last})
        string(JSON id GET "${document}" ci_sample ${i})
        list(APPEND wanted ${id})
      endforeach()
    endif()
    foreach(entry IN LISTS entries)
      string(REPLACE "|" ";" entry "${entry}")
      list(GET entry 0 id)
      list(GET entry 1 file)
      list(GET entry 2 copy)
      # "realistic": the entries of generate.py --add-realistic (ids r-...).
      string(FIND "${id}" "r-" realistic_at)
      set(build_it FALSE)
      if(NOT TRANSFORMS_MUTATION_GENERATED_IDS AND TRANSFORMS_MUTATION_GENERATED STREQUAL "realistic")
        if(realistic_at EQUAL 0)
          set(build_it TRUE)
        endif()
      elseif(NOT wanted OR id IN_LIST wanted)
        set(build_it TRUE)
      endif()
      if(build_it)
        transforms_add_mutant(${id} FILE ${file} SOURCE ${copy} SET generated NO_PROGRAMS SHARED)
      endif()
    endforeach()
  elseif(catalog STREQUAL mutation_catalog)
    foreach(entry IN LISTS entries)
      string(REPLACE "|" ";" entry "${entry}")
      list(GET entry 0 id)
      list(GET entry 1 file)
      list(GET entry 2 copy)
      transforms_add_mutant(${id} FILE ${file} SOURCE ${copy})
    endforeach()
  endif()
endforeach()
# ... and each as a C ABI library for transforms_check, which must name it
# (label check; differential/check/CMakeLists.txt).
transforms_check_add_mutant_shims()

# --- the driver -------------------------------------------------------------------
add_executable(mutation_driver EXCLUDE_FROM_ALL
  driver/main.cc driver/process.cc driver/report.cc driver/signatures.cc driver/suite_run.cc)
target_link_libraries(mutation_driver PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_features(mutation_driver PRIVATE cxx_std_20)
transforms_set_warnings(mutation_driver)

# --- the manifest: what was built, for the driver ------------------------------
# Built as JSON with string(JSON), never by pasting text; file(GENERATE) then
# fills in the executables' paths.
# <out> = <value> as a JSON string literal.
function(_mutation_json_string out value)
  string(REPLACE "\\" "\\\\" value "${value}")
  string(REPLACE "\"" "\\\"" value "${value}")
  set(${out} "\"${value}\"" PARENT_SCOPE)
endfunction()

# <out> = the JSON array of the strings in the list <items>.
function(_mutation_json_array out)
  set(array "[]")
  set(i 0)
  foreach(item IN LISTS ARGN)
    _mutation_json_string(quoted "${item}")
    string(JSON array SET "${array}" ${i} "${quoted}")
    math(EXPR i "${i} + 1")
  endforeach()
  set(${out} "${array}" PARENT_SCOPE)
endfunction()

# <out> = the object {"name", "label", "executable", "environment"} of a suite;
# with a 3rd argument <dir>, of its shared-library twin (<suite>__shared, run
# with LD_LIBRARY_PATH=<dir>).
function(_mutation_suite_json out suite)
  get_target_property(label ${suite} TRANSFORMS_SUITE_LABEL)
  get_target_property(environment ${suite} TRANSFORMS_SUITE_ENVIRONMENT)
  if(NOT environment)
    set(environment)
  endif()
  set(exe ${suite})
  if(ARGN)
    set(exe ${suite}__shared)
    list(APPEND environment "LD_LIBRARY_PATH=${ARGN}")
  endif()
  set(object "{}")
  foreach(pair IN ITEMS "name=${suite}" "label=${label}" "executable=$<TARGET_FILE:${exe}>")
    string(FIND "${pair}" "=" equals)
    string(SUBSTRING "${pair}" 0 ${equals} key)
    math(EXPR equals "${equals} + 1")
    string(SUBSTRING "${pair}" ${equals} -1 value)
    _mutation_json_string(quoted "${value}")
    string(JSON object SET "${object}" ${key} "${quoted}")
  endforeach()
  _mutation_json_array(environment_json ${environment})
  string(JSON object SET "${object}" environment "${environment_json}")
  set(${out} "${object}" PARENT_SCOPE)
endfunction()

# The suites the generated set also runs on valgrind's CPU, which reports AVX2
# and FMA but no AVX-512 (as lib/CMakeLists.txt's unit_*_without_avx512): there
# the batch code takes the ways an AVX-512 host never does, so a mutant of its
# CPU-dependent choices is killed instead of surviving as host-dependent. Run
# as <suite>_without_avx512 with lib/'s launcher (none under the sanitizers).
set(narrow_cpu_suites)
get_property(launcher GLOBAL PROPERTY TRANSFORMS_NARROW_CPU_LAUNCHER)
if(launcher)
  set(narrow_cpu_suites unit_batch_test)
  _mutation_json_array(narrow_cpu_launcher ${launcher})
endif()

# <out> = the object {"id", "sources", "scene", "suites": {suite: executable}}
# of a built mutant; appends its executables to the variable all_mutant_targets.
function(_mutation_mutant_json out id suites)
  string(MAKE_C_IDENTIFIER ${id} tag)
  get_target_property(sources transforms_mutant_${tag} TRANSFORMS_MUTANT_SOURCES)
  get_target_property(executables transforms_mutant_${tag} TRANSFORMS_MUTANT_EXECUTABLES)
  set(relative_sources)
  foreach(source IN LISTS sources)
    file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${source})
    list(APPEND relative_sources ${relative})
  endforeach()
  _mutation_json_string(quoted_id "${id}")
  set(targets ${all_mutant_targets})
  get_target_property(recompiled transforms_mutant_${tag} TRANSFORMS_MUTANT_RECOMPILED)
  if(NOT recompiled)
    set(recompiled)
  endif()
  _mutation_json_array(sources_json ${relative_sources})
  _mutation_json_array(recompiled_json ${recompiled})
  set(object "{}")
  string(JSON object SET "${object}" id "${quoted_id}")
  string(JSON object SET "${object}" sources "${sources_json}")
  string(JSON object SET "${object}" recompiled "${recompiled_json}")
  get_target_property(library_dir transforms_mutant_${tag} TRANSFORMS_MUTANT_LIBRARY_DIR)
  if(library_dir)
    # A shared-library mutant: its suites are the shared twins, run with it first.
    _mutation_json_array(environment_json "LD_LIBRARY_PATH=${library_dir}")
    string(JSON object SET "${object}" environment "${environment_json}")
    set(targets ${targets} transforms_mutant_${tag})
  endif()
  set(suite_map "{}")
  foreach(pair IN LISTS executables)
    string(REPLACE "=" ";" pair "${pair}")
    list(GET pair 0 base)
    list(GET pair 1 exe)
    list(APPEND targets ${exe})
    _mutation_json_string(path "$<TARGET_FILE:${exe}>")
    if(base STREQUAL "mutation_scene")
      string(JSON object SET "${object}" scene "${path}")
    elseif(base IN_LIST suites)
      string(JSON suite_map SET "${suite_map}" ${base} "${path}")
      if(base IN_LIST narrow_cpu_suites)
        string(JSON suite_map SET "${suite_map}" ${base}_without_avx512 "${path}")
      endif()
    endif()
  endforeach()
  string(JSON object SET "${object}" suites "${suite_map}")
  set(all_mutant_targets ${targets} PARENT_SCOPE)
  set(${out} "${object}" PARENT_SCOPE)
endfunction()

get_property(suites GLOBAL PROPERTY TRANSFORMS_MUTATION_SUITES)
set(suite_objects)
foreach(suite IN LISTS suites)
  _mutation_suite_json(object ${suite})
  list(APPEND suite_objects "${object}")
endforeach()
# (An array of n objects set one by one would re-parse the growing document n
# times; joined once, it is parsed once.)
list(JOIN suite_objects "," suite_objects)
set(shared_suite_objects)
set(shared_suite_targets transforms_mutable_baseline)
foreach(suite IN LISTS suites)
  _mutation_suite_json(object ${suite} ${shared_dir})
  list(APPEND shared_suite_objects "${object}")
  list(APPEND shared_suite_targets ${suite}__shared)
  if(suite IN_LIST narrow_cpu_suites)
    _mutation_json_string(name "${suite}_without_avx512")
    string(JSON object SET "${object}" name "${name}")
    string(JSON object SET "${object}" launcher "${narrow_cpu_launcher}")
    list(APPEND shared_suite_objects "${object}")
  endif()
endforeach()
list(JOIN shared_suite_objects "," shared_suite_objects)

# Writes <manifest> for the driver: the catalog, the suites, the built mutants
# IDS (their executables appended to <targets_var>), results in <output_dir>;
# STALE: the "<id>|<problem>" entries left out (listed in the report).
function(_mutation_write_manifest manifest catalog output_dir targets_var)
  cmake_parse_arguments(ARG "SHARED_SUITES;NO_SCENE" "" "IDS;STALE" ${ARGN})
  if(ARG_SHARED_SUITES)
    set(suite_objects "${shared_suite_objects}")
  endif()
  set(all_mutant_targets)
  set(mutant_objects)
  foreach(id IN LISTS ARG_IDS)
    _mutation_mutant_json(object ${id} "${suites}")
    list(APPEND mutant_objects "${object}")
  endforeach()
  list(JOIN mutant_objects "," mutant_objects)
  set(stale_objects)
  foreach(item IN LISTS ARG_STALE)
    string(FIND "${item}" "|" bar)
    string(SUBSTRING "${item}" 0 ${bar} id)
    math(EXPR bar "${bar} + 1")
    string(SUBSTRING "${item}" ${bar} -1 problem)
    _mutation_json_string(id_json "${id}")
    _mutation_json_string(problem_json "${problem}")
    list(APPEND stale_objects "{\"id\": ${id_json}, \"problem\": ${problem_json}}")
  endforeach()
  list(JOIN stale_objects "," stale_objects)
  _mutation_json_string(catalog_json "${catalog}")
  _mutation_json_string(output_json "${output_dir}")
  _mutation_json_string(scene_json "$<TARGET_FILE:mutation_scene>")
  if(ARG_NO_SCENE)
    set(scene_json "\"\"")
  endif()
  _mutation_json_array(measurements_json quat_convention compose_order point_vs_frame)
  set(manifest_json "{}")
  string(JSON manifest_json SET "${manifest_json}" catalog "${catalog_json}")
  string(JSON manifest_json SET "${manifest_json}" output_dir "${output_json}")
  string(JSON manifest_json SET "${manifest_json}" scene "${scene_json}")
  string(JSON manifest_json SET "${manifest_json}" scene_measurements "${measurements_json}")
  string(JSON manifest_json SET "${manifest_json}" suites "[${suite_objects}]")
  string(JSON manifest_json SET "${manifest_json}" mutants "[${mutant_objects}]")
  string(JSON manifest_json SET "${manifest_json}" stale "[${stale_objects}]")
  # Whether the toolkit keeps its Debug checks (no NDEBUG): Debug-only
  # generated mutants run only then.
  string(TOUPPER "${CMAKE_BUILD_TYPE}" config)
  if("${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${config}}" MATCHES "-DNDEBUG")
    set(debug_checks false)
  else()
    set(debug_checks true)
  endif()
  string(JSON manifest_json SET "${manifest_json}" debug_checks ${debug_checks})
  if(TRANSFORMS_SANITIZE MATCHES "address")
    string(JSON manifest_json SET "${manifest_json}" sanitized true)
  else()
    string(JSON manifest_json SET "${manifest_json}" sanitized false)
  endif()
  file(GENERATE OUTPUT ${manifest} CONTENT "${manifest_json}\n")
  set(${targets_var} ${all_mutant_targets} PARENT_SCOPE)
endfunction()

get_property(mutants GLOBAL PROPERTY TRANSFORMS_MUTANTS)
set(manifest ${CMAKE_CURRENT_BINARY_DIR}/manifest.json)
_mutation_write_manifest(${manifest} ${mutation_catalog} ${CMAKE_CURRENT_BINARY_DIR}/results
  all_mutant_targets IDS ${mutants})
get_property(generated_mutants GLOBAL PROPERTY TRANSFORMS_MUTANTS_generated)
set(generated_manifest ${CMAKE_CURRENT_BINARY_DIR}/manifest-generated.json)
_mutation_write_manifest(${generated_manifest} ${generated_catalog}
  ${CMAKE_CURRENT_BINARY_DIR}/results-generated generated_mutant_targets SHARED_SUITES NO_SCENE
  IDS ${generated_mutants} STALE ${generated_stale})

# --- the driver's self-test: fake suites that fail, crash and hang on purpose ---
add_executable(mutation_fake_suite EXCLUDE_FROM_ALL selftest/fake_suite.cc)
target_link_libraries(mutation_fake_suite PRIVATE GTest::gtest)
transforms_set_warnings(mutation_fake_suite)
set(fake_dir ${CMAKE_CURRENT_BINARY_DIR}/selftest)
set(fake_copies)
set(copy_commands)
foreach(mode IN ITEMS pass fail crash hang flood slow interact scene)
  set(copy ${fake_dir}/mutation_fake_suite_${mode})
  list(APPEND fake_copies ${copy})
  list(APPEND copy_commands COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:mutation_fake_suite> ${copy})
endforeach()
add_custom_command(OUTPUT ${fake_copies}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${fake_dir}
  ${copy_commands}
  DEPENDS mutation_fake_suite VERBATIM)
add_custom_target(mutation_fake_suites DEPENDS ${fake_copies})
# Two manifests from one template: the baseline suite passes (green) or fails (red).
set(FAKE_DIR ${fake_dir})
set(FAKE_CATALOG ${CMAKE_CURRENT_SOURCE_DIR}/selftest/catalog.json)
foreach(colour_mode IN ITEMS green:pass red:fail)
  string(REPLACE ":" ";" colour_mode ${colour_mode})
  list(GET colour_mode 0 colour)
  list(GET colour_mode 1 FAKE_BASELINE)
  configure_file(selftest/manifest.json.in ${fake_dir}/${colour}_manifest.json @ONLY)
endforeach()

# --- everything the label needs, built by its fixture ---------------------------
add_custom_target(transforms_mutation_all)
add_dependencies(transforms_mutation_all mutation_driver mutation_scene mutation_fake_suites ${suites}
  ${all_mutant_targets})

add_test(NAME mutation_build
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target transforms_mutation_all
          --parallel ${TRANSFORMS_MUTATION_JOBS})
set_tests_properties(mutation_build PROPERTIES LABELS mutation FIXTURES_SETUP transforms_mutation_build
  RUN_SERIAL TRUE TIMEOUT 1800)
# The signature test is one of the set's suites: the fixture builds it too
# (so `ctest -L mutation` on a build of other targets does not find it missing).
set_tests_properties(mutation_signature_test PROPERTIES FIXTURES_REQUIRED transforms_mutation_build)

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

# --- the generated set (label mutation-generated) ---------------------------------
# No signatures: each mutant is killed (a check fails, or a suite crashes or
# hangs) or survives; the driver fails if a mutant survives that the catalog
# does not mark "equivalent" (with its reason), and reports which labels and
# suites killed each.
add_custom_target(transforms_mutation_generated_all)
add_dependencies(transforms_mutation_generated_all mutation_driver ${shared_suite_targets}
  ${generated_mutant_targets})
add_test(NAME mutation_generated_build
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target transforms_mutation_generated_all
          --parallel ${TRANSFORMS_MUTATION_JOBS})
set_tests_properties(mutation_generated_build PROPERTIES LABELS mutation-generated
  FIXTURES_SETUP transforms_mutation_generated_build RUN_SERIAL TRUE TIMEOUT 3600)
add_test(NAME mutation_generated_suite
  COMMAND mutation_driver --manifest ${generated_manifest} --jobs ${TRANSFORMS_MUTATION_JOBS})
set_tests_properties(mutation_generated_suite PROPERTIES LABELS mutation-generated
  FIXTURES_REQUIRED transforms_mutation_generated_build RUN_SERIAL TRUE TIMEOUT 3600)

# --- the demo's --break against the catalog (mutant data, so tested here) ------
add_executable(mutation_demo_break_test demo_break_test.cc)
target_link_libraries(mutation_demo_break_test PRIVATE
  transforms_demo_test_support nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(mutation_demo_break_test PRIVATE
  TRANSFORMS_DEMO_EXE="$<TARGET_FILE:transforms_demo>" TRANSFORMS_MUTATION_CATALOG="${mutation_catalog}")
add_dependencies(mutation_demo_break_test transforms_demo)
transforms_set_warnings(mutation_demo_break_test)
add_test(NAME mutation_demo_break COMMAND mutation_demo_break_test)
set_tests_properties(mutation_demo_break PROPERTIES LABELS mutation TIMEOUT 120)
