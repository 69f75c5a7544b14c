# SPDX-License-Identifier: MIT
# The flight application (one scheduler and task graph for every board), board support, image tools.
foreach(dir app hil boards budget tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
