# transforms_check: point the harness at anyone's implementation and name the
# bug it has (README.md). The command and its C ABI runner are installed with
# the package; the tests are label `check`.

# The ABI's function table and the batch protocol: shared by the checker and
# the runner (and any C++ child that wants to serve the protocol).
add_library(transforms_check_protocol STATIC src/functions.cc src/protocol.cc)
target_include_directories(transforms_check_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(transforms_check_protocol PUBLIC cxx_std_20)
transforms_set_warnings(transforms_check_protocol)

# The checker never links the toolkit (the implementation under test is
# whatever the child runs): only the reference layer, the differential's
# sampler and MuJoCo. A toolkit call here would not link.
add_executable(transforms_check src/main.cc src/child.cc src/implementation.cc src/checks.cc src/laws.cc src/oracle.cc
  src/probes.cc src/scene.cc src/diagnosis.cc src/report.cc src/output.cc src/accuracy.cc)
# (transforms_output_files: the demo's staged, atomic file writes.)
target_link_libraries(transforms_check PRIVATE transforms_check_protocol transforms_output_files
  transforms::differential_support
  transforms::reference transforms::accuracy_reference mujoco::mujoco nlohmann_json::nlohmann_json
  CLI11::CLI11)
target_compile_definitions(transforms_check PRIVATE
  TRANSFORMS_CHECK_SOURCE_CATALOG="${PROJECT_SOURCE_DIR}/mutants/catalog/mutation.json")
transforms_set_warnings(transforms_check)

add_executable(transforms::check ALIAS transforms_check)
include(TransformsCheck)

# The child that dlopens a C ABI library and serves the protocol for it.
add_executable(transforms_check_runner src/runner.cc)
target_link_libraries(transforms_check_runner PRIVATE transforms_check_protocol ${CMAKE_DL_LIBS})
transforms_set_warnings(transforms_check_runner)

# The C ABI over our own toolkit: compiled once, linked as a shared library
# with the real toolkit here and with each mutant toolkit (mutants/).
add_library(transforms_check_shim_objects OBJECT shim/toolkit_shim.cc)
target_include_directories(transforms_check_shim_objects PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(transforms_check_shim_objects PRIVATE transforms::transforms)
set_target_properties(transforms_check_shim_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
transforms_set_warnings(transforms_check_shim_objects)

# transforms_check_add_shim(<target> <toolkit library>): the shim linked with
# that toolkit, whole-archive (every symbol from it), as a shared library.
function(transforms_check_add_shim target toolkit)
  add_library(${target} SHARED ${ARGN} $<TARGET_OBJECTS:transforms_check_shim_objects>)
  target_link_libraries(${target} PRIVATE $<LINK_LIBRARY:WHOLE_ARCHIVE,${toolkit}>)
endfunction()
transforms_check_add_shim(transforms_check_toolkit transforms)

set(TRANSFORMS_CHECK_EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/test/expect.cmake CACHE INTERNAL "")

# transforms_check_expect(<test> STATUS <n> [REGEX <re>...] [NOT_REGEX <re>] COMMAND <args>...)
# runs transforms_check with <args> and requires exit status <n> and every
# REGEX in its output (label check).
function(transforms_check_expect name)
  cmake_parse_arguments(ARG "" "STATUS;NOT_REGEX;TIMEOUT" "REGEX;COMMAND" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  set(regex_args)
  set(i 0)
  foreach(re IN LISTS ARG_REGEX)
    list(APPEND regex_args "-DREGEX_${i}=${re}")
    math(EXPR i "${i} + 1")
  endforeach()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -DSTATUS=${ARG_STATUS} ${regex_args}
    "-DNOT_REGEX=${ARG_NOT_REGEX}" -P ${TRANSFORMS_CHECK_EXPECT} -- $<TARGET_FILE:transforms_check> ${ARG_COMMAND})
  set_tests_properties(${name} PROPERTIES LABELS check TIMEOUT ${ARG_TIMEOUT})
endfunction()

# Every catalog mutant as a C ABI library, each diagnosed as itself. Called
# from mutants/CMakeLists.txt once the mutant toolkits exist.
function(transforms_check_add_mutant_shims)
  get_property(built GLOBAL PROPERTY TRANSFORMS_MUTANTS)
  # The entries of the mutation set that state a check_signature (generated
  # mutants without one are the mutation suite's only).
  file(READ ${PROJECT_SOURCE_DIR}/mutants/catalog/mutation.json document)
  string(JSON count LENGTH "${document}" mutants)
  math(EXPR last "${count} - 1")
  set(mutants)
  foreach(i RANGE ${last})
    string(JSON id GET "${document}" mutants ${i} id)
    string(JSON signature ERROR_VARIABLE missing GET "${document}" mutants ${i} check_signature)
    if(NOT missing AND id IN_LIST built)
      list(APPEND mutants ${id})
    endif()
  endforeach()
  set(shims)
  foreach(id IN LISTS mutants)
    string(MAKE_C_IDENTIFIER ${id} tag)
    set(shim transforms_check_shim__${tag})
    transforms_check_add_shim(${shim} transforms_mutant_${tag})
    set_target_properties(${shim} PROPERTIES EXCLUDE_FROM_ALL ON
      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${id} OUTPUT_NAME transforms_check_shim)
    list(APPEND shims ${shim})
    transforms_check_expect(check_mutant_${id} STATUS 1 REGEX "diagnosis: ${id}( |\n|$)"
      COMMAND --lib $<TARGET_FILE:${shim}>)
    set_tests_properties(check_mutant_${id} PROPERTIES FIXTURES_REQUIRED transforms_check_mutant_shims)
  endforeach()
  add_custom_target(transforms_check_mutant_shims DEPENDS ${shims})
  # The chapter's three bugs injected into the Python example (the catalog's
  # set "check", whose copies catalog.cmake wrote): each diagnosed as its entry.
  set(catalog ${PROJECT_SOURCE_DIR}/mutants/catalog/check.json)
  file(READ ${catalog} document)
  string(JSON count LENGTH "${document}" mutants)
  math(EXPR last "${count} - 1")
  foreach(i RANGE ${last})
    string(JSON id GET "${document}" mutants ${i} id)
    string(JSON file GET "${document}" mutants ${i} file)
    string(JSON diagnosed_as GET "${document}" mutants ${i} diagnosed_as)
    # (500 samples: a diagnosis needs the pattern, not the default run's depth.)
    transforms_check_expect(check_${id} STATUS 1 REGEX "diagnosis: ${diagnosed_as}( |\n|$)"
      COMMAND --samples 500 -- ${TRANSFORMS_CHECK_PYTHON_ADAPTER} ${CMAKE_CURRENT_BINARY_DIR}/${id}/${file})
  endforeach()
  add_test(NAME check_mutant_shims_build
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target transforms_check_mutant_shims
            --parallel ${TRANSFORMS_MUTATION_JOBS})
  set_tests_properties(check_mutant_shims_build PROPERTIES LABELS check
    FIXTURES_SETUP transforms_check_mutant_shims RUN_SERIAL TRUE TIMEOUT 1800)
endfunction()

# --- the checker on known implementations (label check) ---------------------------
transforms_check_expect(check_toolkit STATUS 0 REGEX "diagnosis: correct" "result: CORRECT"
  COMMAND --lib $<TARGET_FILE:transforms_check_toolkit>)
# laws.md names every law of the property suite and only checks the checker runs.
add_test(NAME check_laws_table
  COMMAND ${TRANSFORMS_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test/laws_table.py ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:transforms_check> $<TARGET_FILE:transforms_check_toolkit>)
set_tests_properties(check_laws_table PROPERTIES LABELS check)

# Implementations that are not our toolkit.
function(transforms_check_add_test_library name)
  add_library(${name} SHARED ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  transforms_set_warnings(${name})
endfunction()
# Eigen's coeffs() order is [x, y, z, w]: crossed correctly, it is right.
transforms_check_add_test_library(transforms_check_eigen_impl test/eigen_impl.cc)
target_link_libraries(transforms_check_eigen_impl PRIVATE Eigen3::Eigen)
transforms_check_expect(check_eigen_implementation STATUS 0 REGEX "diagnosis: correct"
  COMMAND --lib $<TARGET_FILE:transforms_check_eigen_impl>)
# [x, y, z, w] stored consistently everywhere: quat-convention.
transforms_check_add_test_library(transforms_check_xyzw_impl test/xyzw_impl.cc)
transforms_check_expect(check_xyzw_implementation STATUS 1
  REGEX "diagnosis: quat-convention \\(.*once fed its quaternions as \\[x, y, z, w\\]"
  COMMAND --lib $<TARGET_FILE:transforms_check_xyzw_impl>)
# No false alarm: our toolkit, Eigen (the coeffs() seam) and the numpy example
# are correct at seeds 1 to 9 too (seed 0 is the tests above and below).
foreach(seed RANGE 1 9)
  transforms_check_expect(check_toolkit_seed_${seed} STATUS 0 REGEX "result: CORRECT"
    COMMAND --lib $<TARGET_FILE:transforms_check_toolkit> --seed ${seed})
  transforms_check_expect(check_eigen_seed_${seed} STATUS 0 REGEX "result: CORRECT"
    COMMAND --lib $<TARGET_FILE:transforms_check_eigen_impl> --seed ${seed})
  transforms_check_expect(check_python_seed_${seed} STATUS 0 REGEX "result: CORRECT"
    COMMAND --seed ${seed} -- ${TRANSFORMS_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/transforms_check_adapter.py
            ${CMAKE_CURRENT_SOURCE_DIR}/python/chapter_transforms.py)
endforeach()

# The ABI as a contract both ways: every input the checker sends, fixed or
# drawn, for every function and law, meets abi.h's preconditions.
transforms_check_expect(check_inputs_meet_preconditions STATUS 0 REGEX "result: CORRECT"
  COMMAND --lib $<TARGET_FILE:transforms_check_toolkit>)
set_tests_properties(check_inputs_meet_preconditions PROPERTIES ENVIRONMENT TRANSFORMS_CHECK_ASSERT_PRECONDITIONS=1)
# A one-quaternion function is fed tiny rotations: a quat_log that answers 0
# below 1e-7 rad fails with a tiny-angle witness.
transforms_check_add_test_library(transforms_check_tiny_log_impl test/tiny_log_impl.cc)
target_link_libraries(transforms_check_tiny_log_impl PRIVATE transforms::transforms)
transforms_check_expect(check_sampler_reaches_tiny_angles STATUS 1
  REGEX "FAIL quat_log.mju " "first .simplest.: sample [0-9]+ .tiny_angle."
  COMMAND --lib $<TARGET_FILE:transforms_check_tiny_log_impl> --only quat_log)
# The accuracy column sees the same bug as an error against the MPFR
# reference (the toolkit's own quat_log: at most error_bound::kQuatLog).
transforms_check_expect(check_accuracy_column STATUS 1
  REGEX "accuracy: worst quat_log [0-9.]+e\\+(0[89]|1[0-9]) eps .the toolkit's bound 4. at q="
  COMMAND --lib $<TARGET_FILE:transforms_check_tiny_log_impl> --only quat_log)
transforms_check_expect(check_accuracy_column_toolkit STATUS 0
  REGEX "accuracy: worst [a-z0-9_]+ [0-9.]+ eps .the toolkit's bound"
  COMMAND --lib $<TARGET_FILE:transforms_check_toolkit>)
# ... and directions a tiny angle from +z, for quat_z_to_vec.
transforms_check_add_test_library(transforms_check_z_snap_impl test/z_snap_impl.cc)
target_link_libraries(transforms_check_z_snap_impl PRIVATE transforms::transforms)
transforms_check_expect(check_sampler_reaches_near_z STATUS 1
  REGEX "FAIL quat_z_to_vec.mju" "first .simplest.: sample [0-9]+ .tiny_angle."
  COMMAND --lib $<TARGET_FILE:transforms_check_z_snap_impl> --only quat_z_to_vec)
# An answer by the other branch of a half turn: wrong by the contract, and said
# to be the same rotation.
transforms_check_add_test_library(transforms_check_far_branch_impl test/far_branch_impl.cc)
target_link_libraries(transforms_check_far_branch_impl PRIVATE transforms::transforms)
transforms_check_expect(check_far_branch_is_named STATUS 1
  REGEX "FAIL quat_log.mju " "error 6.28 .allowed 1e-12.: the other branch: [0-9.e-]+ from the same rotation"
  COMMAND --lib $<TARGET_FILE:transforms_check_far_branch_impl> --only quat_log)
# Crashing, hanging, NaN-returning: reported, exit 1, the checker survives.
foreach(mode IN ITEMS crash:MISBEHAVE_CRASH:crashed hang:MISBEHAVE_HANG:timed\ out nan:MISBEHAVE_NAN:non-finite)
  string(REPLACE ":" ";" mode "${mode}")
  list(GET mode 0 name)
  list(GET mode 1 define)
  list(GET mode 2 outcome)
  transforms_check_add_test_library(transforms_check_${name}_impl test/misbehaving_impl.cc)
  target_compile_definitions(transforms_check_${name}_impl PRIVATE MISBEHAVE=${define})
  target_link_libraries(transforms_check_${name}_impl PRIVATE transforms::transforms)
  transforms_check_expect(check_misbehaving_${name} STATUS 1
    REGEX "FAIL rotate_vector.mju .*-- ${outcome}" "result: WRONG"
    COMMAND --lib $<TARGET_FILE:transforms_check_${name}_impl> --only rotate_vector --timeout-ms 2000)
endforeach()

# The Python example: our numpy implementation of the chapter's API behind
# the adapter; the protocol's misbehaviours through a wrapped adapter.
set(_check_python ${CMAKE_CURRENT_SOURCE_DIR}/python)
set(TRANSFORMS_CHECK_PYTHON_ADAPTER ${TRANSFORMS_SCIPY_PYTHON} ${_check_python}/transforms_check_adapter.py
  CACHE INTERNAL "the adapter's command, before the module")
transforms_check_expect(check_python_implementation STATUS 0 REGEX "diagnosis: correct"
  COMMAND -- ${TRANSFORMS_CHECK_PYTHON_ADAPTER} ${_check_python}/chapter_transforms.py)
foreach(mode IN ITEMS short:malformed\ answer garbage:malformed\ answer exit:crashed)
  string(REPLACE ":" ";" mode "${mode}")
  list(GET mode 0 name)
  list(GET mode 1 outcome)
  transforms_check_expect(check_misbehaving_python_${name} STATUS 1
    REGEX "FAIL rotate_vector.mju .*-- ${outcome}" "result: WRONG"
    COMMAND --only rotate_vector -- ${TRANSFORMS_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test/misbehaving_child.py
            ${name} ${_check_python} ${_check_python}/chapter_transforms.py)
endforeach()

# The hostile suite (test/hostile_suite.py): a child or library misbehaving
# in one way each (crash, hang, fork, setsid, floods, extra lines, invalid
# UTF-8, NUL, printing at load...) and outputs that cannot be written; each
# case asserts the verdict, the exit status, the time (its stated bound) and
# that no process is left behind.
transforms_check_add_test_library(transforms_check_hostile_impl test/hostile_impl.cc)
target_link_libraries(transforms_check_hostile_impl PRIVATE transforms::transforms)
execute_process(COMMAND ${TRANSFORMS_SCIPY_PYTHON} -c
  "import sys; sys.path.insert(0, sys.argv[1]); import hostile_suite; print(';'.join(sorted(hostile_suite.CASES)))"
  ${CMAKE_CURRENT_SOURCE_DIR}/test OUTPUT_VARIABLE _hostile_cases OUTPUT_STRIP_TRAILING_WHITESPACE
  COMMAND_ERROR_IS_FATAL ANY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test/hostile_suite.py)
foreach(hostile IN LISTS _hostile_cases)
  add_test(NAME check_hostile_${hostile}
    COMMAND ${TRANSFORMS_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test/hostile_suite.py
      --checker $<TARGET_FILE:transforms_check> --python ${TRANSFORMS_SCIPY_PYTHON}
      --child ${CMAKE_CURRENT_SOURCE_DIR}/test/hostile_child.py
      --lib $<TARGET_FILE:transforms_check_hostile_impl> ${hostile})
  # (The suite enforces each case's own bound; this is CTest's backstop.)
  set_tests_properties(check_hostile_${hostile} PROPERTIES LABELS check TIMEOUT 300)
endforeach()

# Bad invocations and implementations that cannot run: exit 2, saying why.
transforms_check_expect(check_rejects_missing_library STATUS 2 REGEX "no such file" COMMAND --lib /nonexistent.so)
transforms_check_expect(check_rejects_missing_core STATUS 2 REGEX "does not provide the core function.*tc_quat_multiply"
  COMMAND --lib $<TARGET_FILE:transforms_check_nan_impl>)
transforms_check_expect(check_rejects_a_non_protocol_child STATUS 2 REGEX "not \"provides"
  COMMAND -- ${CMAKE_COMMAND} -E echo hello)
transforms_check_expect(check_rejects_two_implementations STATUS 2 REGEX "exactly one implementation"
  COMMAND --lib x.so -- true)

# The corpus that grades the checker (corpus/): two independent bases turned
# into every convention value, pairs of them and the catalog's bugs.
add_subdirectory(corpus)

# The conventions atlas (atlas/): adapters over sixteen other libraries, label
# atlas (their packages are in ci/install-deps.sh; -DTRANSFORMS_ATLAS=OFF
# builds without them).
option(TRANSFORMS_ATLAS "build the conventions atlas's adapters (atlas/)" ON)
if(TRANSFORMS_ATLAS)
  add_subdirectory(atlas)
endif()

# --- installed with the package ----------------------------------------------------
# The command and its runner (side by side: the checker starts the runner
# next to itself, and reads the catalog from ../share/transforms/check), the
# ABI header, and, as examples and data: the catalog, our toolkit's shim, the
# protocol, the Python adapter and implementation. find_package(transforms)
# then provides transforms::check and transforms_add_check().
include(GNUInstallDirs)
set_target_properties(transforms_check PROPERTIES EXPORT_NAME check)
set_target_properties(transforms_check_runner PROPERTIES EXPORT_NAME check_runner)
install(TARGETS transforms_check transforms_check_runner EXPORT transformsCheckTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT transformsCheckTargets NAMESPACE transforms:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/transforms)
install(FILES include/transforms_check/abi.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/transforms_check)
# The atlas's adapters, as starting points for a user's own glue
# (atlas/README.md, "checking code built on X"; ci/consumer/ builds one).
install(DIRECTORY atlas/ DESTINATION ${CMAKE_INSTALL_DATADIR}/transforms/check/atlas
  FILES_MATCHING PATTERN "adapter.*" PATTERN "library.json" PATTERN "README.md")
install(FILES ${PROJECT_SOURCE_DIR}/mutants/catalog/mutation.json shim/toolkit_shim.cc PROTOCOL.md
  python/transforms_check_adapter.py python/chapter_transforms.py
  DESTINATION ${CMAKE_INSTALL_DATADIR}/transforms/check)

# --- the chapter's exercises (exercises/): the starters as the learner gets
# them, each checked by the command its file names; the answer in test/ ------
set(_exercises ${CMAKE_CURRENT_SOURCE_DIR}/exercises)
function(transforms_check_add_exercise name)
  transforms_check_add_test_library(${name} ${_exercises}/chapter_abi.cc ${ARGN})
  target_include_directories(${name} PRIVATE ${_exercises})
  set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/exercises)
endfunction()
# 1. predict-then-run: the program prints what it measured and which answer that is.
add_executable(ex1_predict_compose_order exercises/ex1_predict_compose_order.cc)
target_link_libraries(ex1_predict_compose_order PRIVATE transforms::transforms)
set_target_properties(ex1_predict_compose_order PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/exercises)
transforms_set_warnings(ex1_predict_compose_order)
# Its gap must be the catalog's compose-order figure (the chapter's 0.091).
file(READ ${PROJECT_SOURCE_DIR}/mutants/catalog/mutation.json _catalog)
string(JSON _entries LENGTH "${_catalog}" mutants)
math(EXPR _last "${_entries} - 1")
foreach(i RANGE ${_last})
  string(JSON _id GET "${_catalog}" mutants ${i} id)
  if(_id STREQUAL "compose-order")
    string(JSON _compose_gap GET "${_catalog}" mutants ${i} magnitude value)
  endif()
endforeach()
# string(JSON) gives the double's 17 digits (0.091200000000000003); the
# catalog states 4 decimals, as the program prints them.
string(REGEX MATCH "^[0-9]+\\.[0-9][0-9][0-9][0-9]" _compose_gap "${_compose_gap}")
string(REPLACE "." "\\." _compose_gap_re "${_compose_gap}")
add_test(NAME check_exercise1_predict COMMAND ${CMAKE_COMMAND} -DSTATUS=0
  "-DREGEX_0=same final rotation: yes" "-DREGEX_1=same place: no \\(${_compose_gap_re} m apart" "-DREGEX_2=answer: B"
  -P ${TRANSFORMS_CHECK_EXPECT} -- $<TARGET_FILE:ex1_predict_compose_order>)
set_tests_properties(check_exercise1_predict PROPERTIES LABELS check TIMEOUT 60)
add_test(NAME check_exercise1_predict_python COMMAND ${CMAKE_COMMAND} -DSTATUS=0
  "-DREGEX_0=same final rotation: yes" "-DREGEX_1=same place: no \\(${_compose_gap_re} m apart" "-DREGEX_2=answer: B"
  -P ${TRANSFORMS_CHECK_EXPECT} -- ${TRANSFORMS_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/exercises/ex1_predict_compose_order.py)
set_tests_properties(check_exercise1_predict_python PROPERTIES LABELS check TIMEOUT 60)
# 2. bug-hunt: quat-convention until fixed.
transforms_check_add_exercise(ex2_bughunt ${_exercises}/ex2_bughunt_quat_convention.cc)
transforms_check_expect(check_exercise2_starter STATUS 1 REGEX "diagnosis: quat-convention \\("
  COMMAND --lib $<TARGET_FILE:ex2_bughunt>)
# 3. code-completion: rotate_vector against mju_rotVecQuat.
transforms_check_add_exercise(ex3_rotate_vector ${_exercises}/ex3_complete_rotate_vector.cc)
transforms_check_expect(check_exercise3_starter STATUS 1 REGEX "FAIL rotate_vector.mju \\[mju_rotVecQuat\\]"
  COMMAND --lib $<TARGET_FILE:ex3_rotate_vector> --only rotate_vector)
# The answer to both, checked through the user-facing transforms_add_check().
transforms_check_add_exercise(exercise_answer ${CMAKE_CURRENT_SOURCE_DIR}/test/rotate_vector_answer.cc)
transforms_add_check(check_exercise_answer TARGET exercise_answer)
set_tests_properties(check_exercise_answer PROPERTIES LABELS check)
# The two exercises in Python too (the protocol makes it one command each);
# their answer is chapter_transforms.py's rotate_vector (check_python_implementation).
transforms_check_expect(check_exercise2_python_starter STATUS 1 REGEX "diagnosis: quat-convention \\("
  COMMAND --only rotate_vector -- ${TRANSFORMS_CHECK_PYTHON_ADAPTER} ${_exercises}/ex2_bughunt_quat_convention.py)
transforms_check_expect(check_exercise3_python_starter STATUS 1 REGEX "FAIL rotate_vector.mju \\[mju_rotVecQuat\\]"
  COMMAND --only rotate_vector -- ${TRANSFORMS_CHECK_PYTHON_ADAPTER} ${_exercises}/ex3_complete_rotate_vector.py)
