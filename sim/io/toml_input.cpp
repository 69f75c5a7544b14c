// SPDX-License-Identifier: MIT
#include "sim/io/toml_input.hpp"

#include <string>

#include "sim/io/input_file.hpp"

namespace sim::io {

toml::table parse_toml(std::string_view text, std::string_view source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const toml::source_position at = e.source().begin;
    std::string what(e.description());
    if (what.size() > 200) what = what.substr(0, 200) + "...";
    throw InputError(std::string(source) + ": not valid TOML: line " + std::to_string(at.line) +
                     ", column " + std::to_string(at.column) + ": " + what);
  }
}

toml::table load_toml_file(const std::filesystem::path& path) {
  return parse_toml(read_text_file(path), path.string());
}

}  // namespace sim::io
