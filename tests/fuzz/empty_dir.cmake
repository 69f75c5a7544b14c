# SPDX-License-Identifier: MIT
# cmake -DDIR=<path> -P empty_dir.cmake: leaves <path> an empty directory.
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})
