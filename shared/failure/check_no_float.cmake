# SPDX-License-Identifier: MIT
# cmake -DNM=<arm-none-eabi-nm> -DOBJECTS=<a.o;b.o> -P check_no_float.cmake
# Fails when an object references a float/double run-time helper (soft-float ABI) or libm.
if(NOT NM OR NOT OBJECTS)
  message(FATAL_ERROR "check_no_float: NM and OBJECTS must be set")
endif()
set(bad "")
foreach(obj IN LISTS OBJECTS)
  if(NOT EXISTS "${obj}")
    message(FATAL_ERROR "check_no_float: ${obj} does not exist (build fc_failure_m3_proof first)")
  endif()
  execute_process(COMMAND ${NM} -u "${obj}" OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "check_no_float: ${NM} -u ${obj} failed (${rc})")
  endif()
  string(REPLACE "\n" ";" lines "${undefined}")
  foreach(line IN LISTS lines)
    string(STRIP "${line}" line)
    string(REGEX REPLACE "^U +" "" sym "${line}")
    # __aeabi_f* / __aeabi_d* (arith, compare, convert: f2d, d2f, i2f, f2iz, fcmp..., l2f ...),
    # __aeabi_[iul]2[fd], libgcc's generic __*sf*/__*df* helpers and libm functions.
    if(sym MATCHES "^__aeabi_(f|d|[iul]+2[fd]|[ui]*l2[fd])" OR sym MATCHES "^__[a-z]*(sf|df)"
       OR sym MATCHES "^(sqrtf?|floorf?|ceilf?|roundf?|lroundf?|fabsf?|fmodf?|powf?|expf?|logf?)$")
      list(APPEND bad "${obj}: ${sym}")
    endif()
  endforeach()
  message(STATUS "checked ${obj}")
endforeach()
if(bad)
  string(REPLACE ";" "\n  " bad "${bad}")
  message(FATAL_ERROR "float helpers referenced by the integer-only failure code:\n  ${bad}")
endif()
message(STATUS "no float helper referenced")
