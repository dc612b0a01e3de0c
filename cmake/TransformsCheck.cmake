# transforms_add_check(<name> TARGET <shared library target> [ARGS <option>...] [TIMEOUT <s>])
#
# Adds the CTest test <name>: transforms_check on the shared library built by
# <target>, which exports the tc_* functions of <transforms_check/abi.h>.
# The test passes when the checker calls the library correct (exit 0); its
# output names the failed checks and the diagnosis otherwise. ARGS go to
# transforms_check (e.g. --only rotate_vector, --samples 20000, --seed 3).
# Provided by find_package(transforms) when the package was installed with
# its harness (the command transforms::check); used in-tree by the exercises.
function(transforms_add_check name)
  cmake_parse_arguments(ARG "" "TARGET;TIMEOUT" "ARGS" ${ARGN})
  if(NOT ARG_TARGET)
    message(FATAL_ERROR "transforms_add_check(${name}): TARGET <your shared library target> is required")
  endif()
  if(NOT TARGET transforms::check)
    message(FATAL_ERROR "transforms_add_check(${name}): the transforms package has no transforms_check "
                        "(it was installed with -DTRANSFORMS_BUILD_HARNESS=OFF)")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_test(NAME ${name} COMMAND transforms::check --lib $<TARGET_FILE:${ARG_TARGET}> ${ARG_ARGS})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT})
endfunction()
