# cmake -DCOMPILER=<c++> -DSOURCE=<file> -DCASE=<NAME> -DEXPECT=<fails|compiles>
#       -DINCLUDE=<dir> [-DERROR_REGEX=<regex>] [-DFLAGS="<flags>"] -P check_compile.cmake
#
# Compiles SOURCE with -DCASE_<CASE> (syntax only) and succeeds iff the outcome
# is EXPECT. For EXPECT=fails the diagnostics must also match ERROR_REGEX, so a
# case cannot pass by failing for an unrelated reason.
foreach(var COMPILER SOURCE CASE EXPECT INCLUDE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_compile.cmake: -D${var}=... is required")
  endif()
endforeach()
separate_arguments(FLAGS UNIX_COMMAND "${FLAGS}")
execute_process(
  COMMAND ${COMPILER} -std=c++20 -fsyntax-only ${FLAGS} -I${INCLUDE} -DCASE_${CASE} ${SOURCE}
  RESULT_VARIABLE result ERROR_VARIABLE diagnostics OUTPUT_VARIABLE output)
if(EXPECT STREQUAL "compiles")
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "case ${CASE} must compile but does not:\n${diagnostics}")
  endif()
  message(STATUS "case ${CASE} compiles, as it must")
elseif(EXPECT STREQUAL "fails")
  if(result EQUAL 0)
    message(FATAL_ERROR "case ${CASE} must NOT compile but does")
  endif()
  if(DEFINED ERROR_REGEX AND NOT diagnostics MATCHES "${ERROR_REGEX}")
    message(FATAL_ERROR "case ${CASE} fails to compile, but not with an error matching '${ERROR_REGEX}':\n${diagnostics}")
  endif()
  string(REGEX MATCH "[^\n]*error[^\n]*" first_error "${diagnostics}")
  message(STATUS "case ${CASE} does not compile, as it must: ${first_error}")
else()
  message(FATAL_ERROR "EXPECT must be 'fails' or 'compiles', not '${EXPECT}'")
endif()
