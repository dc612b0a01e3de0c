# Runs COMMAND (a list), requires exit status STATUS and every regular
# expression of REGEX (a list) in its output, and none matching NOT_REGEX.
# Prints the output either way, so a failing test shows the checker's report.
execute_process(COMMAND ${COMMAND} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${out}${err}")
if(NOT status STREQUAL "${STATUS}")
  message(FATAL_ERROR "exit status ${status}, expected ${STATUS}")
endif()
foreach(re IN LISTS REGEX)
  if(NOT "${out}${err}" MATCHES "${re}")
    message(FATAL_ERROR "output does not match \"${re}\"")
  endif()
endforeach()
if(NOT_REGEX AND "${out}${err}" MATCHES "${NOT_REGEX}")
  message(FATAL_ERROR "output matches \"${NOT_REGEX}\", which it must not")
endif()
