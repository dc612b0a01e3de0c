# The conventions atlas (README.md here): one adapter per library, each the
# C ABI (../include/transforms_check/abi.h) or the batch protocol written with
# that library's own types, run through transforms_check (label atlas).

# transforms_atlas_adapter(<name> SOURCES <file>... [LIBRARIES <lib>...]
#                          [INCLUDES <dir>...] [DEFINITIONS <def>...] [MISTAKES <id>...])
# builds the correct glue as the shared library transforms_atlas_<name>, and
# each plausible glue mistake <id> as transforms_atlas_<name>__<id> (the same
# sources compiled with TC_MISTAKE_<id> defined). The test atlas_<name> runs
# the default check on the correct glue and keeps its JSON report.
set(TRANSFORMS_ATLAS_REPORTS ${CMAKE_CURRENT_BINARY_DIR}/reports CACHE INTERNAL "")
file(MAKE_DIRECTORY ${TRANSFORMS_ATLAS_REPORTS})
set_property(GLOBAL PROPERTY TRANSFORMS_ATLAS_ADAPTERS "")
function(transforms_atlas_adapter name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;INCLUDES;DEFINITIONS;MISTAKES" ${ARGN})
  foreach(variant IN ITEMS "" ${ARG_MISTAKES})
    if(variant STREQUAL "")
      set(target transforms_atlas_${name})
    else()
      set(target transforms_atlas_${name}__${variant})
    endif()
    add_library(${target} SHARED ${ARG_SOURCES})
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/differential/check/include ${ARG_INCLUDES})
    target_link_libraries(${target} PRIVATE ${ARG_LIBRARIES})
    target_compile_definitions(${target} PRIVATE ${ARG_DEFINITIONS})
    if(NOT variant STREQUAL "")
      target_compile_definitions(${target} PRIVATE TC_MISTAKE_${variant})
    endif()
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${name})
  endforeach()
  # Exit 0 (correct) or 1 (a weakness of the library, stated in its
  # library.json and confirmed by its weakness test) both write the report;
  # 2 (not loadable, bad invocation) or a crash of the checker fails.
  add_test(NAME atlas_${name} COMMAND sh -c "\"$0\" \"$@\"; test $? -le 1"
    $<TARGET_FILE:transforms_check> --lib $<TARGET_FILE:transforms_atlas_${name}>
    --json ${TRANSFORMS_ATLAS_REPORTS}/${name}.json)
  # The table (atlas_table, at the end) is made from every report.
  set_tests_properties(atlas_${name} PROPERTIES LABELS atlas TIMEOUT 300 FIXTURES_SETUP atlas_reports)
  set_property(GLOBAL APPEND PROPERTY TRANSFORMS_ATLAS_ADAPTERS ${name})
endfunction()

# transforms_atlas_protocol_adapter(<name> COMMAND <command>...): a library
# reached through the batch protocol (PROTOCOL.md), e.g. a Python module.
function(transforms_atlas_protocol_adapter name)
  cmake_parse_arguments(ARG "" "" "COMMAND" ${ARGN})
  add_test(NAME atlas_${name} COMMAND sh -c "\"$0\" \"$@\"; test $? -le 1"
    $<TARGET_FILE:transforms_check> --json ${TRANSFORMS_ATLAS_REPORTS}/${name}.json
    -- ${ARG_COMMAND})
  set_tests_properties(atlas_${name} PROPERTIES LABELS atlas TIMEOUT 600 FIXTURES_SETUP atlas_reports)
  set_property(GLOBAL APPEND PROPERTY TRANSFORMS_ATLAS_ADAPTERS ${name})
endfunction()

file(GLOB _atlas_libraries LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS _atlas_libraries)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# The table (README.md, "The table"): the checker on every plausible glue
# mistake of every library.json (two at a time), then
# differential/check/results/atlas.md and atlas.json regenerated from the
# fresh reports into this build folder; the test fails, showing a diff, when
# they differ from the committed copies (make_atlas.py --results-file
# rewrites them).
add_test(NAME atlas_mistakes
  COMMAND ${TRANSFORMS_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/run_mistakes.py
    --checker $<TARGET_FILE:transforms_check> --build ${CMAKE_CURRENT_BINARY_DIR}
    --python ${TRANSFORMS_SCIPY_PYTHON} --out ${TRANSFORMS_ATLAS_REPORTS}/mistakes --jobs 2)
set_tests_properties(atlas_mistakes PROPERTIES LABELS atlas TIMEOUT 1200 PROCESSORS 2
  FIXTURES_SETUP atlas_reports)
add_test(NAME atlas_table
  COMMAND ${TRANSFORMS_SCIPY_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/make_atlas.py
    --reports ${TRANSFORMS_ATLAS_REPORTS} --mistake-reports ${TRANSFORMS_ATLAS_REPORTS}/mistakes
    --out ${CMAKE_CURRENT_BINARY_DIR}/results --check)
set_tests_properties(atlas_table PROPERTIES LABELS atlas FIXTURES_REQUIRED atlas_reports)
