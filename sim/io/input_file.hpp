// SPDX-License-Identifier: MIT
#pragma once
// Reading an input file whole, with an error that says what is wrong with the file: missing, a
// directory, unreadable (permission, I/O error), or larger than any input of this project.
#include <cstddef>
#include <filesystem>
#include <string>

#include "sim/io/input_error.hpp"

namespace sim::io {

/// Larger inputs are refused (the largest real ones, plans and experiment designs, are kilobytes).
inline constexpr std::size_t kMaxInputBytes = 64U << 20U;

/// The whole content of `path` (a regular file or a pipe). Throws InputError.
std::string read_text_file(const std::filesystem::path& path,
                           std::size_t max_bytes = kMaxInputBytes);

}  // namespace sim::io
