// SPDX-License-Identifier: MIT
#pragma once
// The one way TOML input files are read: the file (input_file.hpp), then toml++ with its error
// turned into an InputError "FILE: not valid TOML: line L, column C: problem". toml++ itself
// refuses nesting deeper than its limit and numbers it cannot represent, as parse errors.
#include <toml++/toml.h>
#include <filesystem>
#include <string_view>

#include "sim/io/input_error.hpp"

namespace sim::io {

/// Parses `text`; `source` (the file name) starts every message. Throws InputError.
toml::table parse_toml(std::string_view text, std::string_view source);

/// read_text_file + parse_toml. Throws InputError.
toml::table load_toml_file(const std::filesystem::path& path);

}  // namespace sim::io
