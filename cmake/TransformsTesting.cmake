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

# The accuracy tool's own tests (label accuracy; not relinked against mutants:
# the tool measures whatever toolkit it links, see differential/accuracy/).
function(transforms_add_accuracy_test name)
  _transforms_add_gtest(${name} accuracy ${ARGN} NO_MUTANTS)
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
# transforms_add_mutant(<id> FILE <library file> SOURCE <its mutated copy>
#                       [SET <set>] [NO_PROGRAMS])
#
# A mutant is the toolkit with one library file replaced by a mutated copy
# (mutants/ writes the copies from its catalog, mutants/catalog/*.json, to
# <root>/<FILE relative to the project>). Creates (all EXCLUDE_FROM_ALL):
#   transforms_mutant_<id>   the mutant toolkit: the copy, compiled exactly as
#                            the shipped library compiles FILE, plus the shipped
#                            library's own objects for every other file;
#   <suite>__<id>            per suite in TRANSFORMS_MUTATION_SUITES: the suite's
#                            objects linked against the mutant toolkit;
#   <program>__<id>          per program in TRANSFORMS_MUTATION_PROGRAMS (see
#                            transforms_add_mutation_program), likewise, unless
#                            NO_PROGRAMS.
# So a source mutant costs one compile plus relinks; no suite is recompiled.
# A header mutant (FILE a header of lib/src or lib/include) costs more: every
# library source that includes it (directly or not) is compiled again against
# the copy, and so is every suite whose sources include it; the rest is reused.
# How the copy wins: a public header's copy lives in <root>/lib/include, put
# first on the include path (a quoted "transforms/x.h" is looked up there
# before lib/include); a private header is found next to the file that
# includes it, so the affected sources and every lib/src header are copied
# next to the mutated one. Libraries other than the toolkit and the suites
# (adapters, oracles) keep the real header.
# The mutant toolkit is linked whole-archive, so every toolkit symbol resolves
# to it even if another library on the link line drags in the real toolkit.
# The variable TRANSFORMS_MUTANT_LINK_OPTIONS, if set by the caller, is added
# to every mutant executable's link (mutants/ uses it to pick a faster linker).
# Sets, on target transforms_mutant_<id>: TRANSFORMS_MUTANT_SOURCES (FILE),
# TRANSFORMS_MUTANT_RECOMPILED (what was compiled again) and
# TRANSFORMS_MUTANT_EXECUTABLES (suite=target pairs), and appends <id> to the
# global property TRANSFORMS_MUTANTS (SET mutation, the default) or
# TRANSFORMS_MUTANTS_<SET>.
function(transforms_add_mutant id)
  cmake_parse_arguments(ARG "NO_PROGRAMS;SHARED" "FILE;SOURCE;SET" "" ${ARGN})
  if(NOT ARG_SOURCE)
    message(FATAL_ERROR "transforms_add_mutant(${id}): SOURCE <the mutated copy> is required")
  endif()
  string(MAKE_C_IDENTIFIER ${id} tag)
  set(library transforms_mutant_${tag})
  file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR} ${ARG_FILE})
  set(header_include)
  set(recompiled)
  if(ARG_FILE IN_LIST TRANSFORMS_LIB_SOURCES)
    set(compile ${ARG_SOURCE})
    set(replaced ${ARG_FILE})
  elseif(relative MATCHES "^lib/(src|include)/.*\\.(h|inc)$")
    string(LENGTH "${ARG_SOURCE}" length)
    string(LENGTH "${relative}" rel_length)
    math(EXPR root_length "${length} - ${rel_length} - 1")
    string(SUBSTRING "${ARG_SOURCE}" 0 ${root_length} root)
    set(replaced)
    foreach(source IN LISTS TRANSFORMS_LIB_SOURCES)
      _transforms_includes(hit ${source} ${ARG_FILE})
      if(hit)
        list(APPEND replaced ${source})
      endif()
    endforeach()
    if(relative MATCHES "^lib/src/")
      # Private: the affected sources and every other private header next to the copy.
      set(compile)
      file(GLOB private_headers ${PROJECT_SOURCE_DIR}/lib/src/*.h ${PROJECT_SOURCE_DIR}/lib/src/*.inc)
      foreach(file IN LISTS private_headers replaced)
        if(NOT file STREQUAL ARG_FILE)
          get_filename_component(name ${file} NAME)
          file(COPY_FILE ${file} ${root}/lib/src/${name} ONLY_IF_DIFFERENT)
          if(file IN_LIST replaced)
            list(APPEND compile ${root}/lib/src/${name})
          endif()
        endif()
      endforeach()
    else()
      set(compile ${replaced})
      set(header_include ${root}/lib/include)
    endif()
  else()
    message(FATAL_ERROR "transforms_add_mutant(${id}): FILE ${ARG_FILE} is neither one of "
                        "TRANSFORMS_LIB_SOURCES nor a header of lib/")
  endif()
  set(excluded)
  foreach(file IN LISTS replaced)
    get_filename_component(name ${file} NAME)
    string(REPLACE "." "\\." name ${name})
    list(APPEND excluded ${name})
    file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${file})
    list(APPEND recompiled ${rel})
  endforeach()
  if(excluded)
    list(JOIN excluded "|" excluded)
    set(shipped "$<FILTER:$<TARGET_OBJECTS:transforms>,EXCLUDE,/(${excluded})\\.o$>")
  else()
    set(shipped "$<TARGET_OBJECTS:transforms>")
  endif()
  # SHARED (not for a public header, whose inline code lives in the suites):
  # the mutant toolkit is libtransforms_mutable.so in its own folder, and the
  # suites are the ones transforms_add_shared_suites linked once against that
  # name; LD_LIBRARY_PATH picks the mutant at run time. A mutant then costs
  # one compile and one small link, not one link per suite.
  set(shared FALSE)
  if(ARG_SHARED AND NOT header_include)
    set(shared TRUE)
  endif()
  if(shared)
    add_library(${library} SHARED EXCLUDE_FROM_ALL ${compile} "${shipped}")
    set_target_properties(${library} PROPERTIES OUTPUT_NAME transforms_mutable
      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${id}
      TRANSFORMS_MUTANT_LIBRARY_DIR ${CMAKE_CURRENT_BINARY_DIR}/${id})
  else()
    add_library(${library} STATIC EXCLUDE_FROM_ALL ${compile} "${shipped}")
  endif()
  # Compiled exactly as the shipped library; the copy's own folder holds no
  # private header, so FILE's folder (lib/src) is searched for them.
  if(header_include)
    target_include_directories(${library} BEFORE PRIVATE ${header_include})
  endif()
  target_include_directories(${library}
    PUBLIC $<TARGET_PROPERTY:transforms,INTERFACE_INCLUDE_DIRECTORIES>
    PRIVATE ${PROJECT_SOURCE_DIR}/lib/src $<TARGET_PROPERTY:transforms,INCLUDE_DIRECTORIES>)
  target_compile_definitions(${library} PRIVATE $<TARGET_PROPERTY:transforms,COMPILE_DEFINITIONS>)
  target_compile_options(${library} PRIVATE $<TARGET_PROPERTY:transforms,COMPILE_OPTIONS>)
  # A generated mutant is broken on purpose: what the compiler warns about
  # (e.g. a removed assignment leaving a variable maybe-uninitialized, which
  # only the optimizer sees) is part of the bug, not a reason not to build it.
  if(ARG_SET STREQUAL "generated")
    target_compile_options(${library} PRIVATE -Wno-error)
  endif()
  target_compile_features(${library} PUBLIC cxx_std_20)
  target_link_libraries(${library} PUBLIC $<TARGET_PROPERTY:transforms,INTERFACE_LINK_LIBRARIES>)
  get_target_property(pic transforms POSITION_INDEPENDENT_CODE)
  set_target_properties(${library} PROPERTIES
    POSITION_INDEPENDENT_CODE "${pic}"
    ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${id}
    TRANSFORMS_MUTANT_SOURCES "${ARG_FILE}")

  get_property(suites GLOBAL PROPERTY TRANSFORMS_MUTATION_SUITES)
  set(programs)
  if(NOT ARG_NO_PROGRAMS)
    get_property(programs GLOBAL PROPERTY TRANSFORMS_MUTATION_PROGRAMS)
  endif()
  if(shared)
    foreach(base IN LISTS suites)
      set_property(TARGET ${library} APPEND PROPERTY TRANSFORMS_MUTANT_EXECUTABLES
        "${base}=${base}__shared")
    endforeach()
    set(suites)
    set(programs)
  endif()
  foreach(base IN LISTS suites programs)
    set(objects ${base}_objects)
    if(header_include)
      _transforms_mutant_objects(objects ${base} ${tag} ${ARG_FILE} ${header_include})
      if(ARG_SET STREQUAL "generated" AND TARGET ${objects} AND NOT objects STREQUAL "${base}_objects")
        target_compile_options(${objects} PRIVATE -Wno-error)
      endif()
      if(NOT objects STREQUAL "${base}_objects")
        list(APPEND recompiled ${base})
      endif()
    endif()
    _transforms_link_mutant_executable(${id} ${base} ${library} ${objects})
  endforeach()
  set_property(TARGET ${library} PROPERTY TRANSFORMS_MUTANT_RECOMPILED "${recompiled}")
  if(NOT ARG_SET OR ARG_SET STREQUAL "mutation")
    set_property(GLOBAL APPEND PROPERTY TRANSFORMS_MUTANTS ${id})
  else()
    set_property(GLOBAL APPEND PROPERTY TRANSFORMS_MUTANTS_${ARG_SET} ${id})
  endif()
endfunction()

# transforms_add_shared_suites(<dir>): the shipped toolkit's objects as the
# shared library <dir>/libtransforms_mutable.so (target
# transforms_mutable_baseline), and every suite of TRANSFORMS_MUTATION_SUITES
# linked once against it as <suite>__shared (in <dir>, no RPATH: run it with
# LD_LIBRARY_PATH=<dir>, or a mutant's folder; see transforms_add_mutant's
# SHARED). The shared library comes first on the link line, so the static
# toolkit that other libraries (adapters, oracles) depend on is never pulled in.
function(transforms_add_shared_suites dir)
  add_library(transforms_mutable_baseline SHARED EXCLUDE_FROM_ALL $<TARGET_OBJECTS:transforms>)
  set_target_properties(transforms_mutable_baseline PROPERTIES OUTPUT_NAME transforms_mutable
    LIBRARY_OUTPUT_DIRECTORY ${dir})
  get_property(suites GLOBAL PROPERTY TRANSFORMS_MUTATION_SUITES)
  foreach(base IN LISTS suites)
    set(exe ${base}__shared)
    add_executable(${exe} EXCLUDE_FROM_ALL $<TARGET_OBJECTS:${base}_objects>)
    get_target_property(libraries ${base} LINK_LIBRARIES)
    list(REMOVE_ITEM libraries transforms::transforms transforms)
    target_link_libraries(${exe} PRIVATE transforms_mutable_baseline ${libraries})
    if(TRANSFORMS_MUTANT_LINK_OPTIONS)
      target_link_options(${exe} PRIVATE ${TRANSFORMS_MUTANT_LINK_OPTIONS})
    endif()
    set_target_properties(${exe} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${dir} OUTPUT_NAME ${base}
      SKIP_BUILD_RPATH TRUE)
  endforeach()
endfunction()

# The project folders a quoted or angled include is looked up in, besides the
# including file's own folder (an over-approximation is harmless: it only
# recompiles more).
function(_transforms_include_roots out)
  file(GLOB roots LIST_DIRECTORIES true ${PROJECT_SOURCE_DIR}/*/include ${PROJECT_SOURCE_DIR}/*/*/include
       ${PROJECT_SOURCE_DIR}/properties ${PROJECT_SOURCE_DIR}/differential)
  set(${out} ${roots} PARENT_SCOPE)
endfunction()

# <out> = the project files <file> includes directly (memoized).
function(_transforms_direct_includes out file)
  string(MD5 key "${file}")
  get_property(known GLOBAL PROPERTY _TRANSFORMS_INCLUDES_${key} SET)
  if(NOT known)
    get_property(roots GLOBAL PROPERTY _TRANSFORMS_INCLUDE_ROOTS)
    if(NOT roots)
      _transforms_include_roots(roots)
      set_property(GLOBAL PROPERTY _TRANSFORMS_INCLUDE_ROOTS "${roots}")
    endif()
    get_filename_component(dir ${file} DIRECTORY)
    file(STRINGS ${file} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[\"<]")
    set(result)
    foreach(line IN LISTS lines)
      if(line MATCHES "include[ \t]*[\"<]([^\">]+)[\">]")
        set(name ${CMAKE_MATCH_1})
        foreach(root IN ITEMS ${dir} ${roots})
          if(EXISTS ${root}/${name} AND NOT IS_DIRECTORY ${root}/${name})
            get_filename_component(path ${root}/${name} ABSOLUTE)
            list(APPEND result ${path})
            break()
          endif()
        endforeach()
      endif()
    endforeach()
    set_property(GLOBAL PROPERTY _TRANSFORMS_INCLUDES_${key} "${result}")
  endif()
  get_property(result GLOBAL PROPERTY _TRANSFORMS_INCLUDES_${key})
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

# <out> = TRUE if <file> includes <header>, directly or through other headers.
function(_transforms_includes out file header)
  set(seen)
  set(work ${file})
  while(work)
    list(POP_FRONT work current)
    if(current IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${current})
    if(current STREQUAL header)
      set(${out} TRUE PARENT_SCOPE)
      return()
    endif()
    _transforms_direct_includes(direct ${current})
    list(APPEND work ${direct})
  endwhile()
  set(${out} FALSE PARENT_SCOPE)
endfunction()

# <out> = the object library to link suite or program <base> from, for a
# mutant of the public header <header> whose copy's include folder is
# <include_dir>: <base>_objects if no source of <base> includes the header,
# else <base>__<tag>_objects, the same sources compiled again with the same
# settings and <include_dir> first on the include path.
function(_transforms_mutant_objects out base tag header include_dir)
  get_target_property(sources ${base}_objects SOURCES)
  get_target_property(source_dir ${base}_objects SOURCE_DIR)
  set(absolute)
  set(hit FALSE)
  foreach(source IN LISTS sources)
    get_filename_component(path ${source} ABSOLUTE BASE_DIR ${source_dir})
    list(APPEND absolute ${path})
    if(NOT hit)
      _transforms_includes(hit ${path} ${header})
    endif()
  endforeach()
  if(NOT hit)
    set(${out} ${base}_objects PARENT_SCOPE)
    return()
  endif()
  set(objects ${base}__${tag}_objects)
  add_library(${objects} OBJECT EXCLUDE_FROM_ALL ${absolute})
  foreach(property IN ITEMS INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS COMPILE_FEATURES)
    get_target_property(values ${base}_objects ${property})
    if(values)
      set_property(TARGET ${objects} PROPERTY ${property} ${values})
    endif()
  endforeach()
  get_target_property(libraries ${base}_objects LINK_LIBRARIES)
  if(libraries)
    target_link_libraries(${objects} PRIVATE ${libraries})
  endif()
  target_include_directories(${objects} BEFORE PRIVATE ${include_dir})
  set(${out} ${objects} PARENT_SCOPE)
endfunction()

# <base>__<id>: the objects <objects> of suite or program <base> linked with
# the mutant toolkit <library> in place of the real one.
function(_transforms_link_mutant_executable id base library objects)
  string(MAKE_C_IDENTIFIER ${id} tag)
  set(exe ${base}__${tag})
  add_executable(${exe} EXCLUDE_FROM_ALL $<TARGET_OBJECTS:${objects}>)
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
