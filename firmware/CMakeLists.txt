# SPDX-License-Identifier: MIT
# Console text (text/), the perf module (counters, the budget table, reports, the budget trace), the flight application
# (one scheduler and task graph for every board), the HIL link, board
# support and images (firmware/tools holds the image scripts they run), the budget image.
foreach(dir text perf app hil boards budget)
  add_subdirectory(${dir})
endforeach()
