// SPDX-License-Identifier: MIT
#include "sim/failure/failure_timeline_csv.hpp"

#include <fmt/core.h>

#include <charconv>
#include <istream>
#include <ostream>
#include <sstream>

#include "sim/failure/failure_input_error.hpp"
#include "sim/io/input_file.hpp"
#include "sim/io/output_file.hpp"

namespace sim {
namespace {

[[noreturn]] void fail(std::string_view source, std::size_t line, const std::string& what) {
  throw FailureInputError(fmt::format("{}:{}: {}", source, line, what));
}

template <class T>
bool parse_uint(std::string_view s, T& out) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc{} && p == s.data() + s.size();
}

}  // namespace

void write_timeline_csv(std::ostream& out, std::span<const fc::FailureTimelineEntry> entries) {
  out << "time_us,state\n";
  for (const auto& e : entries) out << e.since_on_us << ',' << unsigned{e.state} << '\n';
}

void write_timeline_csv_file(const std::string& path,
                             std::span<const fc::FailureTimelineEntry> entries) {
  // Written beside and renamed, so a reader never sees half a file.
  std::ostringstream text;
  write_timeline_csv(text, entries);
  try {
    io::write_file_atomically(path, text.str());
  } catch (const io::OutputError& e) {
    throw FailureInputError(e.what());
  }
}

std::vector<fc::FailureTimelineEntry> read_timeline_csv(std::string_view text,
                                                        std::string_view source,
                                                        std::size_t table_size) {
  // One pass over the text, no copies: a recorded run of 10^7 steps is 170 MB.
  std::vector<fc::FailureTimelineEntry> out;
  std::size_t n = 0;
  bool header = false;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
    ++n;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line.front() == '#') continue;
    if (!header) {
      if (line != "time_us,state") fail(source, n, "header must be \"time_us,state\"");
      header = true;
      continue;
    }
    const auto comma = line.find(',');
    if (comma == std::string_view::npos) fail(source, n, "expected \"time_us,state\"");
    fc::FailureTimelineEntry e{};
    unsigned state = 0;
    if (!parse_uint(line.substr(0, comma), e.since_on_us)) {
      fail(source, n,
           fmt::format("time_us \"{}\" is not a non-negative integer", line.substr(0, comma)));
    }
    if (!parse_uint(line.substr(comma + 1), state)) {
      fail(source, n,
           fmt::format("state \"{}\" is not a non-negative integer", line.substr(comma + 1)));
    }
    if (state >= table_size) {
      fail(source, n,
           fmt::format("state {} outside the failure table (0..{})", state, table_size - 1));
    }
    if (!out.empty() && e.since_on_us < out.back().since_on_us) {
      fail(source, n,
           fmt::format("time_us {} is before the previous line's {}", e.since_on_us,
                       out.back().since_on_us));
    }
    e.state = static_cast<std::uint8_t>(state);
    out.push_back(e);
  }
  if (!header) fail(source, n, "empty timeline (no \"time_us,state\" header)");
  return out;
}

std::vector<fc::FailureTimelineEntry> read_timeline_csv(std::istream& in, std::string_view source,
                                                        std::size_t table_size) {
  std::ostringstream text;
  text << in.rdbuf();
  return read_timeline_csv(text.str(), source, table_size);
}

std::vector<fc::FailureTimelineEntry> read_timeline_csv_file(const std::string& path,
                                                             std::size_t table_size) {
  std::string text;
  try {
    text = io::read_text_file(path);
  } catch (const io::InputError& e) {
    throw FailureInputError(e.what());
  }
  return read_timeline_csv(std::string_view(text), path, table_size);
}

std::optional<fc::FailureTimelineEntry> timeline_entry_of(const fc::ChainTransition& t) {
  if (t.kind != fc::ChainEventKind::Step && t.kind != fc::ChainEventKind::Replay)
    return std::nullopt;
  return fc::FailureTimelineEntry{t.since_on_us, t.to};
}

}  // namespace sim
