# SPDX-License-Identifier: MIT
# The link graph, written at configure time for the include check (tests/layering/
# check_link_graph.py): every target of the tree with its folder, its sources and its direct links
# (LINK_LIBRARIES, INTERFACE_LINK_LIBRARIES). The properties are written as declared, generator
# expressions unevaluated: $<LINK_ONLY:x> (a private link of a static library) must stay visible,
# because it links x without giving x's headers to the users. The check computes the closures.
# Written once every folder has declared its targets: at the end of the top folder.

function(fc_link_graph_collect dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    fc_link_graph_collect(${sub} sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# One JSON array of strings from a CMake list (paths and target names: no control characters).
function(fc_link_graph_array out)
  set(items)
  foreach(v ${ARGN})
    string(REPLACE "\\" "\\\\" v "${v}")
    string(REPLACE "\"" "\\\"" v "${v}")
    list(APPEND items "\"${v}\"")
  endforeach()
  list(JOIN items ", " joined)
  set(${out} "[${joined}]" PARENT_SCOPE)
endfunction()

function(fc_write_link_graph)
  fc_link_graph_collect(${PROJECT_SOURCE_DIR} targets)
  set(rows)
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "UTILITY")
      continue()
    endif()
    get_target_property(dir ${t} SOURCE_DIR)
    set(props)
    foreach(p SOURCES LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
      get_target_property(v ${t} ${p})
      if(NOT v)
        set(v)
      endif()
      fc_link_graph_array(a ${v})
      list(APPEND props "\"${p}\": ${a}")
    endforeach()
    list(JOIN props ", " props)
    list(APPEND rows "  \"${t}\": {\"TYPE\": \"${type}\", \"SOURCE_DIR\": \"${dir}\", ${props}}")
  endforeach()
  list(JOIN rows ",\n" body)
  set(file ${PROJECT_BINARY_DIR}/link_graph.json)
  file(WRITE ${file}.tmp "{\"source_root\": \"${PROJECT_SOURCE_DIR}\", \"targets\": {\n${body}\n}}\n")
  # Rewritten only when it changed.
  file(COPY_FILE ${file}.tmp ${file} ONLY_IF_DIFFERENT)
  file(REMOVE ${file}.tmp)
endfunction()

cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL fc_write_link_graph)
