# Reading the mutant catalog (mutants/catalog/*.json, schema
# transforms.mutant_catalog/1, described in README.md) and applying its
# entries to build-tree copies of the library's files.
#
#   transforms_apply_mutant_catalog(<catalog.json> <out-var> [<stale-var>])
#
# checks every entry of the file (an id used once in the whole catalog, a file
# of the project, a `find` text that occurs in it exactly once; anything else
# is a configure error naming the entry), writes each entry's mutated copy to
# <binary dir>/<id>/<file> (rewritten only when its text changes, so a
# reconfigure rebuilds nothing), and sets <out-var> to the list of
# "<id>|<file>|<copy>" triples, one per entry. The catalog file and every file
# an entry names become configure dependencies: editing one re-checks them all.
# With <stale-var> (the generated set: `python3 mutants/generate.py` rewrites
# it, so an edit of lib/ by anyone must not stop the configure), an entry whose
# text is not found exactly once is left out with a warning and listed in
# <stale-var> as "<id>|<problem>" instead.

# <out> = the string member <key> of the JSON object <entry>; an error naming
# <where> if it is missing or not a string.
function(_mutant_catalog_string out entry key where)
  string(JSON type ERROR_VARIABLE error TYPE "${entry}" ${key})
  if(error OR NOT type STREQUAL "STRING")
    message(FATAL_ERROR "${where}: \"${key}\" (a string) is required")
  endif()
  string(JSON value GET "${entry}" ${key})
  set(${out} "${value}" PARENT_SCOPE)
endfunction()

# Writes <copy>: <original> with its one occurrence of <find> replaced. If
# <stale_out> is given, a text not found exactly once sets it to the problem
# (and writes nothing) instead of stopping the configure.
function(_mutant_catalog_write_copy where original find replace copy)
  set(stale_out ${ARGN})
  file(READ ${original} text)
  string(FIND "${text}" "${find}" first)
  string(FIND "${text}" "${find}" last REVERSE)
  set(problem)
  if(first EQUAL -1)
    set(problem "its \"find\" text does not occur in ${original} (was the code changed? update "
                "the entry in the same commit)")
  elseif(NOT first EQUAL last)
    set(problem "its \"find\" text occurs more than once in ${original}; make it longer so that "
                "it names one place")
  endif()
  if(problem)
    string(JOIN "" problem ${problem})
    if(stale_out)
      set(${stale_out} "${problem}" PARENT_SCOPE)
      return()
    endif()
    message(FATAL_ERROR "${where}: ${problem}:\n${find}")
  endif()
  string(LENGTH "${find}" length)
  math(EXPR rest "${first} + ${length}")
  string(SUBSTRING "${text}" 0 ${first} head)
  string(SUBSTRING "${text}" ${rest} -1 tail)
  file(WRITE ${copy}.new "${head}${replace}${tail}")
  file(COPY_FILE ${copy}.new ${copy} ONLY_IF_DIFFERENT)
  file(REMOVE ${copy}.new)
endfunction()

function(transforms_apply_mutant_catalog catalog out)
  set(stale_var ${ARGN})
  set(stale)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${catalog})
  file(READ ${catalog} document)
  get_filename_component(name ${catalog} NAME)
  string(JSON schema ERROR_VARIABLE error GET "${document}" schema)
  if(error OR NOT schema STREQUAL "transforms.mutant_catalog/1")
    message(FATAL_ERROR "${catalog}: not a catalog (\"schema\": \"transforms.mutant_catalog/1\")")
  endif()
  string(JSON count LENGTH "${document}" mutants)
  set(triples)
  get_property(seen GLOBAL PROPERTY TRANSFORMS_MUTANT_CATALOG_IDS)
  if(count GREATER 0)
    math(EXPR last "${count} - 1")
    foreach(i RANGE ${last})
      # One small object per entry: every further lookup parses only it.
      string(JSON entry GET "${document}" mutants ${i})
      _mutant_catalog_string(id "${entry}" id "${name}: mutant #${i}")
      set(where "${name}: mutant ${id}")
      if(NOT id MATCHES "^[a-z0-9][a-z0-9-]*$")
        message(FATAL_ERROR "${where}: an id is lower-case letters, digits and '-'")
      endif()
      if(id IN_LIST seen)
        message(FATAL_ERROR "${where}: the id is used twice in mutants/catalog/")
      endif()
      list(APPEND seen ${id})
      _mutant_catalog_string(file "${entry}" file "${where}")
      _mutant_catalog_string(find "${entry}" find "${where}")
      _mutant_catalog_string(replace "${entry}" replace "${where}")
      _mutant_catalog_string(bug "${entry}" bug "${where}")
      if(find STREQUAL "")
        message(FATAL_ERROR "${where}: \"find\" is empty")
      endif()
      set(original ${PROJECT_SOURCE_DIR}/${file})
      if(NOT EXISTS ${original})
        message(FATAL_ERROR "${where}: file ${file} does not exist")
      endif()
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${original})
      set(copy ${CMAKE_CURRENT_BINARY_DIR}/${id}/${file})
      if(stale_var)
        set(problem)
        _mutant_catalog_write_copy("${where}" ${original} "${find}" "${replace}" ${copy} problem)
        if(problem)
          message(WARNING "${where} is stale, left out (regenerate: python3 mutants/generate.py): "
                          "${problem}")
          list(APPEND stale "${id}|${problem}")
          continue()
        endif()
      else()
        _mutant_catalog_write_copy("${where}" ${original} "${find}" "${replace}" ${copy})
      endif()
      list(APPEND triples "${id}|${original}|${copy}")
    endforeach()
  endif()
  set_property(GLOBAL PROPERTY TRANSFORMS_MUTANT_CATALOG_IDS "${seen}")
  set(${out} "${triples}" PARENT_SCOPE)
  if(stale_var)
    set(${stale_var} "${stale}" PARENT_SCOPE)
  endif()
endfunction()
