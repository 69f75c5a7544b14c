// SPDX-License-Identifier: MIT
#pragma once
// The one way JSON input files are read: the file (input_file.hpp), then a parser that turns
// every failure into an InputError naming the file and the key path or position. It refuses
// what nlohmann::json::parse would abort on or accept silently: numbers beyond the double range
// (nlohmann throws out_of_range), nesting deeper than a limit (checked before the value is
// built, so nothing recursive ever sees it), and duplicate keys (the last would win unseen).
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "sim/io/input_error.hpp"

namespace sim::io {

/// Deeper nesting is refused. The deepest real input (a QGC plan with complex items) has about 8.
inline constexpr std::size_t kMaxJsonDepth = 64;

/// Parses `text`; `source` (the file name) starts every message. Throws InputError.
nlohmann::json parse_json(std::string_view text, std::string_view source,
                          std::size_t max_depth = kMaxJsonDepth);

/// read_text_file + parse_json. Throws InputError.
nlohmann::json load_json_file(const std::filesystem::path& path,
                              std::size_t max_depth = kMaxJsonDepth);

/// "parent.key" ("key" at the top level).
std::string key_path(std::string_view parent, std::string_view key);
/// "parent[index]".
std::string index_path(std::string_view parent, std::size_t index);

/// A short description of a value for a message: a scalar as written (strings cut to 40
/// characters), an object or array by kind and size, never its content.
std::string describe_value(const nlohmann::json& v);

}  // namespace sim::io
