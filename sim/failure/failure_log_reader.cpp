// SPDX-License-Identifier: MIT
#include "sim/failure/failure_log_reader.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>

#include "shared/core/actuator.hpp"
#include "shared/ulog/failure_state.hpp"
#include "shared/ulog/topic_format.hpp"
#include "sim/failure/failure_analysis.hpp"
#include "sim/failure/failure_input_error.hpp"
#include "sim/failure/failure_timeline_csv.hpp"
#include "sim/io/input_file.hpp"

namespace sim {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw FailureInputError(what);
}

unsigned popcount(std::uint8_t m) {
  unsigned n = 0;
  for (; m != 0U; m = static_cast<std::uint8_t>(m & (m - 1U))) ++n;
  return n;
}

void check_valid(std::uint8_t mask, const FitInputModel& model, const std::string& where) {
  if (!model.table->find(mask)) {
    fail(fmt::format("{}: state {} is outside the valid set: {}", where, mask_name(mask),
                     invalid_state_reason(mask, model)));
  }
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// ---------------------------------------------------------------- ULog

template <class T>
T le(std::string_view b, std::size_t at) {
  T v{};
  std::uint64_t u = 0;
  for (std::size_t i = 0; i < sizeof(T); ++i)
    u |= static_cast<std::uint64_t>(static_cast<std::uint8_t>(b[at + i])) << (8U * i);
  if constexpr (std::is_same_v<T, float>) {
    const auto w = static_cast<std::uint32_t>(u);
    std::memcpy(&v, &w, sizeof v);
  } else {
    v = static_cast<T>(u);
  }
  return v;
}

/// Byte offsets of the fields of a ULog format "name:type field;...".
std::map<std::string, std::pair<std::string, std::size_t>> field_offsets(std::string_view format) {
  std::map<std::string, std::pair<std::string, std::size_t>> out;
  std::string_view rest = format.substr(format.find(':') + 1);
  std::size_t offset = 0;
  while (!rest.empty()) {
    const std::size_t semi = rest.find(';');
    if (semi == std::string_view::npos) break;
    const std::string_view field = rest.substr(0, semi);
    rest.remove_prefix(semi + 1);
    const std::size_t space = field.find(' ');
    if (space == std::string_view::npos) return {};
    std::string_view type = field.substr(0, space);
    std::size_t count = 1;
    if (const std::size_t br = type.find('['); br != std::string_view::npos) {
      count = 0;
      for (char ch : type.substr(br + 1, type.size() - br - 2)) {
        if (ch < '0' || ch > '9') return {};
        count = count * 10 + static_cast<std::size_t>(ch - '0');
      }
      type = type.substr(0, br);
    }
    const std::size_t size = fc::ulog::basic_type_size(type);
    if (size == 0) return {};  // nested types: not a failure_state field
    out[std::string(field.substr(space + 1))] = {std::string(type), offset};
    offset += size * count;
  }
  return out;
}

std::vector<ObservedSegment> parse_ulog(std::string_view b, std::string_view source,
                                        const FitInputModel& model) {
  const std::string src(source);
  if (b.size() < 16) fail(fmt::format("{}: not a ULog (shorter than its 16-byte header)", src));
  std::map<std::uint16_t, std::string> subscriptions;
  std::map<std::string, std::string> formats;
  std::optional<float> trans_freq;
  std::optional<std::int32_t> table_kind;
  struct Layout {
    std::size_t ts = 0, state = 0, mask = 0, size = 0;
  };
  std::optional<Layout> layout;
  std::vector<ObservedSegment> out;
  bool active = false;  // after switch-on
  bool split = false;   // a dropout: the next sample starts a new segment
  std::uint64_t on_us = 0;
  std::uint64_t last_us = 0;
  const std::uint64_t period = model.config.step_period_us;
  const auto start_segment = [&](std::uint64_t t, std::uint8_t mask) {
    ObservedSegment s;
    s.source = src;
    s.where_kind = ObservedSegment::Where::Byte;
    s.origin_us = on_us + (t - on_us) / period * period;  // the grid point of t's cell
    s.initial_mask = mask;
    out.push_back(std::move(s));
  };
  std::size_t pos = 16;
  while (pos + 3 <= b.size()) {
    const auto size = le<std::uint16_t>(b, pos);
    const char type = b[pos + 2];
    const std::size_t body = pos + 3;
    if (body + size > b.size()) {
      fail(fmt::format("{}: byte {}: message cut short ({} bytes of {}): the log is truncated", src,
                       pos, b.size() - body, size));
    }
    const std::string_view m = b.substr(body, size);
    if (type == 'F') {
      const std::size_t colon = m.find(':');
      if (colon != std::string_view::npos)
        formats[std::string(m.substr(0, colon))] = std::string(m);
    } else if (type == 'P' && size >= 1) {
      const std::size_t key_len = static_cast<std::uint8_t>(m[0]);
      if (1 + key_len <= m.size()) {
        const std::string_view key = m.substr(1, key_len);
        const std::string_view value = m.substr(1 + key_len);
        if (key == "float FW_AF_TRANS_FREQ" && value.size() == 4) trans_freq = le<float>(value, 0);
        if (key == "int32_t FW_AF_TABLE" && value.size() == 4)
          table_kind = le<std::int32_t>(value, 0);
      }
    } else if (type == 'A' && size >= 3) {
      subscriptions[le<std::uint16_t>(m, 1)] = std::string(m.substr(3));
    } else if (type == 'O') {
      split = true;
    } else if (type == 'D' && size >= 2) {
      const auto id = le<std::uint16_t>(m, 0);
      const auto sub = subscriptions.find(id);
      if (sub != subscriptions.end() && sub->second == fc::ulog::FailureState::kName) {
        if (!layout) {
          const auto f = formats.find(std::string(fc::ulog::FailureState::kName));
          if (f == formats.end())
            fail(fmt::format("{}: failure_state data without its format", src));
          const auto fields = field_offsets(f->second);
          const auto need = [&](const char* name, const char* t) {
            const auto it = fields.find(name);
            if (it == fields.end() || it->second.first != t)
              fail(fmt::format("{}: failure_state has no field \"{} {}\"", src, t, name));
            return it->second.second;
          };
          layout = Layout{need("timestamp", "uint64_t"), need("state_index", "uint8_t"),
                          need("failed_mask", "uint8_t"), fc::ulog::format_payload_size(f->second)};
          // Checked once the parameters (all before the data) are known.
          if (trans_freq && *trans_freq != model.trans_freq_hz) {
            fail(fmt::format(
                "{}: flown with FW_AF_TRANS_FREQ = {:g} Hz, the fit's step grid is {:g} Hz (give "
                "--param FW_AF_TRANS_FREQ={:g} or the profile it was flown with)",
                src, *trans_freq, model.trans_freq_hz, *trans_freq));
          }
          if (model.table_file.empty() && table_kind &&
              *table_kind != static_cast<std::int32_t>(model.config.table)) {
            fail(
                fmt::format("{}: flown with FW_AF_TABLE = {}, the fit's is {} (give --param "
                            "FW_AF_TABLE={})",
                            src, *table_kind, static_cast<int>(model.config.table), *table_kind));
          }
        }
        const std::string_view p = m.substr(2);
        if (p.size() != layout->size) {
          fail(fmt::format("{}: byte {}: failure_state sample of {} bytes, its format says {}", src,
                           pos, p.size(), layout->size));
        }
        const auto t = le<std::uint64_t>(p, layout->ts);
        const auto mask = static_cast<std::uint8_t>(p[layout->mask]);
        if (!active) {  // the recorder's first sample is the switch-on, in ground
          active = true;
          on_us = t;
          last_us = t;
          start_segment(t, 0);  // switch-on: ground
          split = false;
        }
        if (active) {
          if (t < last_us) {
            fail(fmt::format("{}: byte {}: failure_state time {} us is before the previous {} us",
                             src, pos, t, last_us));
          }
          check_valid(mask, model, fmt::format("{}: byte {}", src, pos));
          if (split || (model.max_gap_us > 0 && t - last_us > model.max_gap_us)) {
            out.back().end_us = last_us;
            start_segment(t, mask);
            split = false;
          }
          out.back().obs.push_back({t, mask, pos});
          last_us = t;
        }
      }
    }
    pos = body + size;
  }
  if (pos != b.size())
    fail(fmt::format("{}: byte {}: the log ends inside a message header", src, pos));
  return out;
}

// ---------------------------------------------------------------- CSVs

std::vector<ObservedSegment> parse_timeline(std::string_view text, std::string_view source,
                                            const FitInputModel& model) {
  const std::vector<fc::FailureTimelineEntry> entries =
      read_timeline_csv(text, source, model.table->size());
  ObservedSegment s;
  s.source = std::string(source);
  s.where_kind = ObservedSegment::Where::Entry;
  s.obs.reserve(entries.size());
  std::uint64_t k = 0;
  for (const fc::FailureTimelineEntry& e : entries)
    s.obs.push_back({e.since_on_us, model.table->mask(e.state), ++k});
  return {std::move(s)};
}

std::optional<std::uint8_t> parse_failed_set(std::string_view s, const std::string& where) {
  s = trim(s);
  if (s.empty() || s == "none") return std::uint8_t{0};
  if (s == "end") return std::nullopt;
  std::uint8_t mask = 0;
  while (true) {
    const std::size_t plus = s.find('+');
    const std::string_view name = trim(s.substr(0, plus));
    const auto it = std::find(fc::kActuatorNames.begin(), fc::kActuatorNames.end(), name);
    if (it == fc::kActuatorNames.end()) {
      fail(
          fmt::format("{}: unknown component \"{}\" (known: AIL_L, AIL_R, ELE, THR, RUD; "
                      "\"none\" or empty for no failure, \"end\" to end the observed span)",
                      where, name));
    }
    const auto bit = static_cast<std::uint8_t>(1U << (it - fc::kActuatorNames.begin()));
    if (mask & bit) fail(fmt::format("{}: component {} listed twice", where, name));
    mask = static_cast<std::uint8_t>(mask | bit);
    if (plus == std::string_view::npos) break;
    s.remove_prefix(plus + 1);
  }
  return mask;
}

std::vector<ObservedSegment> parse_labelled(std::string_view text, std::string_view source,
                                            const FitInputModel& model) {
  const std::string src(source);
  std::vector<ObservedSegment> out;
  bool header = false;
  bool open = false;
  std::uint64_t last_us = 0;
  std::size_t line_no = 0;
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
    ++line_no;
    line = trim(line);
    if (line.empty() || line.front() == '#') continue;
    const std::string where = fmt::format("{}:{}", src, line_no);
    if (!header) {
      if (line != "time_s,failed") fail(fmt::format("{}: header must be \"time_s,failed\"", where));
      header = true;
      continue;
    }
    const std::size_t comma = line.find(',');
    if (comma == std::string_view::npos) fail(fmt::format("{}: expected \"time_s,failed\"", where));
    const std::string time_text(trim(line.substr(0, comma)));
    double t_s = 0.0;
    const auto [ptr, ec] =
        std::from_chars(time_text.data(), time_text.data() + time_text.size(), t_s);
    if (ec != std::errc{} || ptr != time_text.data() + time_text.size() || !std::isfinite(t_s) ||
        t_s < 0.0 || t_s > 1e12) {
      fail(fmt::format("{}: time_s \"{}\" is not a number of seconds in [0, 1e12]", where,
                       time_text));
    }
    const auto t_us = static_cast<std::uint64_t>(std::llround(t_s * 1e6));
    if (t_us < last_us) {
      fail(fmt::format("{}: time {} s is before the previous line's {} s", where, t_s,
                       static_cast<double>(last_us) * 1e-6));
    }
    last_us = t_us;
    const std::optional<std::uint8_t> mask = parse_failed_set(line.substr(comma + 1), where);
    if (!mask) {  // end of the observed span
      if (!open) fail(fmt::format("{}: \"end\" with no observation before it", where));
      out.back().end_us = t_us;
      open = false;
      continue;
    }
    check_valid(*mask, model, where);
    if (!open) {
      ObservedSegment s;
      s.source = src;
      s.origin_us = t_us;
      s.initial_mask = *mask;
      out.push_back(std::move(s));
      open = true;
    }
    out.back().obs.push_back({t_us, *mask, line_no});
  }
  if (!header) fail(fmt::format("{}: empty (no \"time_s,failed\" header)", src));
  return out;
}

std::string_view first_content_line(std::string_view text) {
  while (!text.empty()) {
    const std::size_t nl = text.find('\n');
    const std::string_view line = trim(text.substr(0, nl));
    if (!line.empty() && line.front() != '#') return line;
    if (nl == std::string_view::npos) break;
    text.remove_prefix(nl + 1);
  }
  return {};
}

}  // namespace

std::string invalid_state_reason(std::uint8_t mask, const FitInputModel& model) {
  if (!model.table_file.empty()) {
    return fmt::format("not a state of the table {} (add it to the table's states to admit it)",
                       model.table_file);
  }
  if (model.config.table == fc::FailureTableKind::Paper2023) {
    return "not one of the 2023 table's 15 states (no parameter widens that table)";
  }
  if (fc::is_forbidden(mask)) {
    return "it fails both ailerons, or the elevator with the throttle, a pair the rules forbid "
           "(no max order or table file admits it)";
  }
  return fmt::format(
      "{} actuators failed at once, beyond FW_AF_MAX_ORDER = {} (widen the rules "
      "with --param FW_AF_MAX_ORDER={})",
      popcount(mask), model.config.max_order, popcount(mask));
}

std::vector<ObservedSegment> parse_fit_input(std::string_view bytes, std::string_view source,
                                             const FitInputModel& model) {
  if (bytes.size() >= 7 && bytes.substr(0, 4) == "ULog") return parse_ulog(bytes, source, model);
  const std::string_view first = first_content_line(bytes);
  if (first == "time_us,state") return parse_timeline(bytes, source, model);
  if (first == "time_s,failed") return parse_labelled(bytes, source, model);
  fail(
      fmt::format("{}: not a ULog, a timeline CSV (\"time_us,state\") or a labelled CSV "
                  "(\"time_s,failed\")",
                  source));
}

std::vector<ObservedSegment> read_fit_input(const std::string& path, const FitInputModel& model) {
  std::string bytes;
  try {
    bytes = io::read_text_file(path, std::size_t{1} << 31U);
  } catch (const io::InputError& e) {
    throw FailureInputError(e.what());
  }
  return parse_fit_input(bytes, path, model);
}

}  // namespace sim
