# cmake -DARCHIVE=<lib.a> -DNM=<nm> -DALLOWED=<ns1::,ns2::> -P link_check.cmake
# Fails if the archive needs any toolkit symbol: every undefined symbol in
# namespace transforms must be in one of the ALLOWED namespaces (the
# harness's own code). Used on the reference layer (ALLOWED
# transforms::reference::) and on the differential support library.
execute_process(COMMAND ${NM} -C --undefined-only ${ARCHIVE}
  OUTPUT_VARIABLE undefined RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "nm failed on ${ARCHIVE}")
endif()
string(REPLACE "\n" ";" lines "${undefined}")
string(REPLACE "," ";" ALLOWED "${ALLOWED}")
set(bad "")
foreach(line IN LISTS lines)
  if(NOT line MATCHES "transforms::")
    continue()
  endif()
  set(allowed FALSE)
  foreach(prefix IN LISTS ALLOWED)
    string(FIND "${line}" " U ${prefix}" at)
    if(NOT at EQUAL -1)
      set(allowed TRUE)
    endif()
  endforeach()
  if(NOT allowed)
    string(APPEND bad "\n  ${line}")
  endif()
endforeach()
get_filename_component(name ${ARCHIVE} NAME)
if(bad)
  message(FATAL_ERROR "${name} calls the toolkit (its inputs or yardsticks would follow a mutant):${bad}")
endif()
message(STATUS "${name}: no toolkit symbol needed (only ${ALLOWED})")
