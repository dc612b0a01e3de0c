# transforms_demo: the chapter's transforms.py demo as a command (issue 7).
# See README.md in this folder.
include(GNUInstallDirs)

# The SVG writer: the picture's, shared with the benchmark plot (bench/report).
# It lives here because the picture is its main user and differential/ is
# configured before bench/; it needs nothing but the standard library.
add_library(transforms_svg STATIC svg/svg.cc)
add_library(transforms::svg ALIAS transforms_svg)
target_include_directories(transforms_svg PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/svg/include)
target_compile_features(transforms_svg PUBLIC cxx_std_20)
transforms_set_warnings(transforms_svg)
transforms_add_unit_test(demo_svg_test svg/svg_test.cc LINK transforms::svg NO_MUTANTS)

# --break's bugs are the mutant catalog's chapter entries: chapter_bugs.h is
# generated from mutants/catalog/mutation.json (names, summaries, magnitudes).
set(catalog ${PROJECT_SOURCE_DIR}/mutants/catalog/mutation.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${catalog})
file(READ ${catalog} document)
string(JSON count LENGTH "${document}" mutants)
math(EXPR last "${count} - 1")
set(enumerators)
set(DEMO_BREAK_ENTRIES)
foreach(i RANGE ${last})
  string(JSON entry GET "${document}" mutants ${i})
  string(JSON kind GET "${entry}" kind)
  if(NOT kind STREQUAL "chapter")
    continue()
  endif()
  string(JSON id GET "${entry}" id)
  string(JSON summary GET "${entry}" chapter_bug)
  string(JSON magnitude GET "${entry}" magnitude value)
  # quat-convention -> kQuatConvention
  string(REPLACE "-" ";" words ${id})
  set(enumerator k)
  foreach(word IN LISTS words)
    string(SUBSTRING ${word} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${word} 1 -1 rest)
    string(APPEND enumerator ${first}${rest})
  endforeach()
  list(APPEND enumerators ${enumerator})
  string(APPEND DEMO_BREAK_ENTRIES
    "    {BreakMode::${enumerator}, \"${id}\", R\"(${summary})\", ${magnitude}},\n")
endforeach()
list(LENGTH enumerators DEMO_BREAK_COUNT)
list(JOIN enumerators ", " DEMO_BREAK_ENUMERATORS)
configure_file(src/chapter_bugs.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/chapter_bugs.h @ONLY)

# Staged, atomic writes of a run's files (standard library and POSIX only):
# the demo's outputs and transforms_check's report.
add_library(transforms_output_files STATIC src/output_files.cc)
target_include_directories(transforms_output_files PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(transforms_output_files PUBLIC cxx_std_20)
transforms_set_warnings(transforms_output_files)

# Everything but the command line, so that tests can call it directly.
add_library(transforms_demo_core STATIC
  src/metrics.cc src/picture.cc src/scene.cc src/scene_toolkit.cc)
target_include_directories(transforms_demo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(transforms_demo_core PUBLIC transforms_output_files
  transforms::transforms transforms::mujoco_adapter nlohmann_json::nlohmann_json)
target_link_libraries(transforms_demo_core PRIVATE transforms::svg transforms::reference)
transforms_set_warnings(transforms_demo_core)

add_executable(transforms_demo src/main.cc src/options.cc)
target_link_libraries(transforms_demo PRIVATE transforms_demo_core CLI11::CLI11)
target_compile_definitions(transforms_demo PRIVATE
  TRANSFORMS_DEMO_BUILD_TYPE="$<IF:$<CONFIG:>,none,$<CONFIG>>")
transforms_set_warnings(transforms_demo)
install(TARGETS transforms_demo RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# --- tests (label demo) --------------------------------------------------------
# demo_cli_test runs the installed-to-be binary as a user would; demo_core_test
# checks the pieces that cannot be seen from outside. Each CTest entry runs one
# group of gtest cases, so a failure names what broke.
add_library(transforms_demo_test_support STATIC test/run_command.cc)
target_include_directories(transforms_demo_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/test)
transforms_set_warnings(transforms_demo_test_support)

# A test that runs the binary (TRANSFORMS_DEMO_EXE) as a user would.
function(demo_add_command_test name)
  add_executable(${name} test/${name}.cc)
  target_link_libraries(${name} PRIVATE
    transforms_demo_test_support nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE TRANSFORMS_DEMO_EXE="$<TARGET_FILE:transforms_demo>")
  add_dependencies(${name} transforms_demo)
  transforms_set_warnings(${name})
endfunction()
demo_add_command_test(demo_cli_test)
demo_add_command_test(demo_output_test)

add_executable(demo_core_test test/demo_core_test.cc)
target_link_libraries(demo_core_test PRIVATE
  transforms_demo_core transforms_demo_test_support GTest::gtest GTest::gtest_main)
transforms_set_warnings(demo_core_test)

foreach(group IN ITEMS SmokeRun Metrics Stdout Breaks Chapter/BreakMode Picture Flags/BadInputTest
                       BadInputDefaults)
  string(REPLACE "/" "_" name "${group}")
  transforms_add_demo_test(demo_${name} COMMAND demo_cli_test --gtest_filter=${group}.*)
endforeach()
transforms_add_demo_test(demo_core COMMAND demo_core_test)
# Output failures (issue 15): full disk, file size limit, unwritable names,
# stdout errors, concurrent runs. Prints which full-disk variant ran.
transforms_add_demo_test(demo_Output COMMAND demo_output_test)

# The option parser as a libFuzzer target (TRANSFORMS_FUZZ, clang; ci/fuzz.sh).
if(TRANSFORMS_FUZZ)
  add_executable(fuzz_options test/fuzz/fuzz_options.cc src/options.cc)
  target_link_libraries(fuzz_options PRIVATE transforms_demo_core CLI11::CLI11)
  target_link_options(fuzz_options PRIVATE -fsanitize=fuzzer)
endif()
add_subdirectory(web)
