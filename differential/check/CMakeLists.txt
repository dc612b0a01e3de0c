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
add_executable(transforms_check src/main.cc src/child.cc src/implementation.cc src/checks.cc src/oracle.cc
  src/scene.cc src/diagnosis.cc src/report.cc)
target_link_libraries(transforms_check PRIVATE transforms_check_protocol transforms::differential_support
  transforms::reference mujoco::mujoco nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(transforms_check PRIVATE
  TRANSFORMS_CHECK_SOURCE_CATALOG="${PROJECT_SOURCE_DIR}/mutants/catalog/mutation.json")
transforms_set_warnings(transforms_check)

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
  list(JOIN ARG_COMMAND "\;" command)
  list(JOIN ARG_REGEX "\;" regex)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DCOMMAND=$<TARGET_FILE:transforms_check>\;${command}"
    -DSTATUS=${ARG_STATUS} "-DREGEX=${regex}" "-DNOT_REGEX=${ARG_NOT_REGEX}" -P ${TRANSFORMS_CHECK_EXPECT})
  set_tests_properties(${name} PROPERTIES LABELS check TIMEOUT ${ARG_TIMEOUT})
endfunction()

# Every catalog mutant as a C ABI library, each diagnosed as itself. Called
# from mutants/CMakeLists.txt once the mutant toolkits exist.
function(transforms_check_add_mutant_shims)
  get_property(mutants GLOBAL PROPERTY TRANSFORMS_MUTANTS)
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
  add_test(NAME check_mutant_shims_build
    COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target transforms_check_mutant_shims
            --parallel ${TRANSFORMS_MUTATION_JOBS})
  set_tests_properties(check_mutant_shims_build PROPERTIES LABELS check
    FIXTURES_SETUP transforms_check_mutant_shims RUN_SERIAL TRUE TIMEOUT 1800)
endfunction()

# --- the checker on known implementations (label check) ---------------------------
transforms_check_expect(check_toolkit STATUS 0 REGEX "diagnosis: correct" "result: CORRECT"
  COMMAND --lib $<TARGET_FILE:transforms_check_toolkit>)
