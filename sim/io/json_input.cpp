// SPDX-License-Identifier: MIT
#include "sim/io/json_input.hpp"

#include <optional>
#include <utility>
#include <vector>

#include "sim/io/input_file.hpp"

namespace sim::io {
namespace {

using nlohmann::json;

/// At most `n` characters of `s`, non-printable bytes as '?', "..." when cut.
std::string excerpt(std::string_view s, std::size_t n = 40) {
  std::string out;
  for (std::size_t i = 0; i < s.size() && i < n; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    out += c >= 0x20 && c < 0x7F ? static_cast<char>(c) : '?';
  }
  if (s.size() > n) out += "...";
  return out;
}

/// Line and column (from 1) of byte `offset` of `text`.
std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::size_t offset) {
  std::size_t line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

/// Builds the document from nlohmann's SAX events, tracking the key path; stops at the first
/// problem and keeps it.
class Builder {
 public:
  Builder(std::string_view text, std::size_t max_depth) : text_(text), max_depth_(max_depth) {}

  bool null() { return put(json(nullptr)); }
  bool boolean(bool v) { return put(json(v)); }
  bool number_integer(json::number_integer_t v) { return put(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return put(json(v)); }
  bool number_float(json::number_float_t v, const json::string_t&) { return put(json(v)); }
  bool string(json::string_t& v) { return put(json(std::move(v))); }
  bool binary(json::binary_t&) { return problem_at_path("binary values are not JSON"); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool key(json::string_t& k) {
    Frame& f = stack_.back();
    const bool duplicate = f.node->contains(k);
    f.key = std::move(k);
    f.has_key = true;
    return duplicate ? problem_at_path("duplicate key") : true;
  }
  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& ex) {
    const auto [line, column] = line_column(text_, position > 0 ? position - 1 : 0);
    if (ex.id == 406) {  // out_of_range: number overflow
      return problem_at_path("number " + excerpt(last_token) +
                             " is beyond the range of a double (line " + std::to_string(line) +
                             ", column " + std::to_string(column) + ")");
    }
    // nlohmann's text: "[json.exception.parse_error.101] parse error at line L, column C: <what>;
    // last read: '<token>'". Keep <what>, and the token only as an excerpt.
    std::string what = ex.what();
    if (const std::size_t at = what.find(": "); at != std::string::npos) what = what.substr(at + 2);
    if (const std::size_t at = what.find("; last read:"); at != std::string::npos) what.resize(at);
    std::string p = "not valid JSON: line " + std::to_string(line) + ", column " +
                    std::to_string(column) + ": " + what;
    if (!last_token.empty()) p += " (at '" + excerpt(last_token) + "')";
    problem_ = std::move(p);
    return false;
  }

  const std::optional<std::string>& problem() const { return problem_; }
  json take() { return std::move(root_); }

 private:
  struct Frame {
    json* node;
    std::string key;       ///< objects: the key being read
    bool has_key = false;  ///< objects: a key has been read
  };

  bool put(json v) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return true;
    }
    Frame& f = stack_.back();
    if (f.node->is_array()) {
      f.node->push_back(std::move(v));
    } else {
      (*f.node)[f.key] = std::move(v);
    }
    return true;
  }
  bool open(json empty) {
    if (stack_.size() >= max_depth_) {
      return problem_at_path("nested deeper than " + std::to_string(max_depth_) + " levels");
    }
    json* node = nullptr;
    if (stack_.empty()) {
      root_ = std::move(empty);
      node = &root_;
    } else {
      Frame& f = stack_.back();
      if (f.node->is_array()) {
        f.node->push_back(std::move(empty));
        node = &f.node->back();
      } else {
        node = &((*f.node)[f.key] = std::move(empty));
      }
    }
    stack_.push_back({node, {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  /// The key path of the value being read: "a.b[2].c"; long paths keep their ends.
  std::string path() const {
    std::string p;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      const Frame& f = stack_[i];
      const bool innermost = i + 1 == stack_.size();
      if (f.node->is_array()) {
        // The innermost array's next element is being read; an outer one's last holds the rest.
        p = index_path(p, innermost ? f.node->size() : f.node->size() - 1);
      } else if (f.has_key) {
        p = key_path(p, excerpt(f.key));
      }
    }
    if (p.empty()) return "(top level)";
    if (p.size() > 160) p = p.substr(0, 60) + "..." + p.substr(p.size() - 80);
    return p;
  }
  bool problem_at_path(const std::string& what) {
    problem_ = path() + ": " + what;
    return false;
  }

  std::string_view text_;
  std::size_t max_depth_;
  json root_;
  std::vector<Frame> stack_;
  std::optional<std::string> problem_;
};

}  // namespace

std::string key_path(std::string_view parent, std::string_view key) {
  return parent.empty() ? std::string(key) : std::string(parent) + "." + std::string(key);
}

std::string index_path(std::string_view parent, std::size_t index) {
  return std::string(parent) + "[" + std::to_string(index) + "]";
}

std::string describe_value(const json& v) {
  switch (v.type()) {
    case json::value_t::object:
      return "an object of " + std::to_string(v.size()) + " keys";
    case json::value_t::array:
      return "an array of " + std::to_string(v.size()) + " values";
    case json::value_t::string:
      return "\"" + excerpt(v.get_ref<const std::string&>()) + "\"";
    default:
      return v.dump();  // a scalar: a few characters
  }
}

json parse_json(std::string_view text, std::string_view source, std::size_t max_depth) {
  Builder b(text, max_depth);
  bool ok = false;
  try {
    ok = json::sax_parse(text, &b);
  } catch (const json::exception& e) {  // not expected from sax_parse; never let one escape raw
    throw InputError(std::string(source) + ": cannot parse: " + excerpt(e.what(), 120));
  }
  if (b.problem()) throw InputError(std::string(source) + ": " + *b.problem());
  if (!ok) throw InputError(std::string(source) + ": not valid JSON");
  return b.take();
}

json load_json_file(const std::filesystem::path& path, std::size_t max_depth) {
  return parse_json(read_text_file(path), path.string(), max_depth);
}

}  // namespace sim::io
