# The web pages and their tests in a real browser (label browser):
#
#   TRANSFORMS_EMCC                 emscripten's emcc (the live figure's WebAssembly), or NOTFOUND
#   transforms_add_browser_test(<name> SCRIPT <file.py> [ARGS <args>...] [NEEDS <what>...])
#
# A browser test is a python3 script driving Debian's headless chromium through
# chromium-driver and python3-selenium. What it needs is looked for here:
# emcc, chromium, chromedriver and a python3 that can import selenium. When
# something is missing, the test is still registered, prints which tool is
# missing and how to install it, and is reported as skipped (exit 77) -- on a
# developer's machine. Under CI (the environment variable CI=true, as .ci/run
# sets it) a missing tool is a configure error instead: CI must run them.
# NEEDS lists further requirements of one test, so far only "emcc".

find_program(TRANSFORMS_EMCC emcc)
find_program(TRANSFORMS_CHROMIUM NAMES chromium chromium-browser)
find_program(TRANSFORMS_CHROMEDRIVER chromedriver)

# Debian's python3 first: python3-selenium installs for it, and a python3
# earlier on PATH (pyenv, a venv) may not see it.
if(NOT DEFINED TRANSFORMS_BROWSER_PYTHON)
  set(TRANSFORMS_BROWSER_PYTHON "")
  find_program(_transforms_path_python3 python3)
  foreach(candidate IN ITEMS /usr/bin/python3 ${_transforms_path_python3})
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import selenium"
                      RESULT_VARIABLE _status OUTPUT_QUIET ERROR_QUIET)
      if(_status EQUAL 0)
        set(TRANSFORMS_BROWSER_PYTHON "${candidate}")
        break()
      endif()
    endif()
  endforeach()
  # Not kept in the cache: ci/deps-check.sh maps every cached path to a package.
  unset(_transforms_path_python3 CACHE)
  set(TRANSFORMS_BROWSER_PYTHON "${TRANSFORMS_BROWSER_PYTHON}" CACHE FILEPATH
      "python3 that can import selenium, for the browser tests")
endif()

set(_transforms_browser_missing "")
if(NOT TRANSFORMS_CHROMIUM)
  list(APPEND _transforms_browser_missing "chromium (apt-get install chromium)")
endif()
if(NOT TRANSFORMS_CHROMEDRIVER)
  list(APPEND _transforms_browser_missing "chromedriver (apt-get install chromium-driver)")
endif()
if(NOT TRANSFORMS_BROWSER_PYTHON)
  list(APPEND _transforms_browser_missing "a python3 with selenium (apt-get install python3-selenium)")
endif()
set(_transforms_emcc_missing "")
if(NOT TRANSFORMS_EMCC)
  set(_transforms_emcc_missing "emscripten's emcc (apt-get install emscripten)")
endif()

if(_transforms_browser_missing OR _transforms_emcc_missing)
  set(_all ${_transforms_browser_missing} ${_transforms_emcc_missing})
  list(JOIN _all ", " _all)
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "CI=true but the browser tests cannot run: missing ${_all}. "
                        "ci/install-deps.sh installs them.")
  endif()
  message(STATUS "browser tests (label browser) will be SKIPPED: missing ${_all}")
else()
  message(STATUS "browser tests (label browser): emcc ${TRANSFORMS_EMCC}, chromium ${TRANSFORMS_CHROMIUM}")
endif()

set(TRANSFORMS_BROWSER_TIMEOUT 180 CACHE STRING "CTest timeout of one browser test, seconds")

function(transforms_add_browser_test name)
  cmake_parse_arguments(ARG "" "SCRIPT" "ARGS;NEEDS" ${ARGN})
  set(missing ${_transforms_browser_missing})
  if("emcc" IN_LIST ARG_NEEDS AND _transforms_emcc_missing)
    list(APPEND missing ${_transforms_emcc_missing})
  endif()
  if(missing)
    list(JOIN missing ", " missing)
    add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} -E echo
             "SKIPPED ${name}: missing ${missing}; ci/install-deps.sh installs them")
    # The echo succeeds; a regular expression turns it into a skip.
    set_tests_properties(${name} PROPERTIES LABELS browser SKIP_REGULAR_EXPRESSION "^SKIPPED ")
    return()
  endif()
  add_test(NAME ${name}
           COMMAND ${TRANSFORMS_BROWSER_PYTHON} ${ARG_SCRIPT} ${ARG_ARGS}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES
    LABELS browser TIMEOUT ${TRANSFORMS_BROWSER_TIMEOUT} SKIP_RETURN_CODE 77
    # Two chromium instances at once are slow on a small machine; and each
    # test's screenshots go to its own folder.
    RESOURCE_LOCK transforms_browser
    ENVIRONMENT "TRANSFORMS_CHROMIUM=${TRANSFORMS_CHROMIUM};TRANSFORMS_CHROMEDRIVER=${TRANSFORMS_CHROMEDRIVER};PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${PROJECT_SOURCE_DIR}/ci/browser")
endfunction()
