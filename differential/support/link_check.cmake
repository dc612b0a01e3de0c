# cmake -DARCHIVE=<libtransforms_differential_support.a> -DNM=<nm> -P link_check.cmake
# Fails if the support library needs any toolkit symbol: every undefined
# symbol in namespace transforms must be in transforms::diff.
execute_process(COMMAND ${NM} -C --undefined-only ${ARCHIVE}
  OUTPUT_VARIABLE undefined RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "nm failed on ${ARCHIVE}")
endif()
string(REPLACE "\n" ";" lines "${undefined}")
set(bad "")
foreach(line IN LISTS lines)
  if(line MATCHES "transforms::" AND NOT line MATCHES "^ *U transforms::diff::")
    string(APPEND bad "\n  ${line}")
  endif()
endforeach()
if(bad)
  message(FATAL_ERROR "differential support library calls the toolkit (inputs would follow a mutant):${bad}")
endif()
message(STATUS "differential support library: no toolkit symbols needed")
