# SPDX-License-Identifier: MIT
# The flight application (one scheduler and task graph for every board), the HIL link, board
# support and images (firmware/tools holds the image scripts they run), the budget image.
foreach(dir app hil boards budget)
  add_subdirectory(${dir})
endforeach()
