// SPDX-License-Identifier: MIT
#include "sim/failure/failure_table_file.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "sim/failure/failure_analysis.hpp"
#include "sim/failure/failure_input_error.hpp"
#include "sim/io/input_file.hpp"
#include "sim/io/json_input.hpp"

namespace sim {
namespace {

[[noreturn]] void fail(std::string_view source, const std::string& what) {
  throw FailureInputError(fmt::format("{}: {}", source, what));
}

std::uint8_t parse_state(const nlohmann::json& s, std::size_t index, std::string_view source) {
  if (!s.is_array()) fail(source, fmt::format("state {}: must be a list of actuator names", index));
  std::uint8_t mask = 0;
  for (const auto& name : s) {
    if (!name.is_string())
      fail(source, fmt::format("state {}: actuator names must be strings", index));
    const std::string n = name.get<std::string>();
    const auto it = std::find(fc::kActuatorNames.begin(), fc::kActuatorNames.end(), n);
    if (it == fc::kActuatorNames.end()) {
      fail(source,
           fmt::format("state {}: unknown actuator \"{}\" (known: AIL_L, AIL_R, ELE, THR, RUD)",
                       index, n));
    }
    const auto bit = static_cast<std::uint8_t>(1U << (it - fc::kActuatorNames.begin()));
    if (mask & bit) fail(source, fmt::format("state {}: actuator {} listed twice", index, n));
    mask = static_cast<std::uint8_t>(mask | bit);
  }
  return mask;
}

/// Largest-remainder conversion of one row of probabilities to weights summing to 2^32.
std::array<std::uint64_t, fc::kMaxFailureStates> to_weights(const std::vector<double>& p) {
  const double sum = std::accumulate(p.begin(), p.end(), 0.0);
  const double one = static_cast<double>(fc::kProbabilityOne);
  std::array<std::uint64_t, fc::kMaxFailureStates> w{};
  std::vector<double> frac(p.size(), 0.0);
  std::uint64_t total = 0;
  for (std::size_t j = 0; j < p.size(); ++j) {
    const double exact = p[j] / sum * one;
    const double fl = std::floor(exact);
    w[j] = static_cast<std::uint64_t>(fl);
    frac[j] = exact - fl;
    total += w[j];
  }
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return frac[a] > frac[b]; });
  for (std::size_t k = 0; total < fc::kProbabilityOne; k = (k + 1) % order.size()) {
    if (p[order[k]] > 0.0) {
      ++w[order[k]];
      ++total;
    }
  }
  // Rounding can only push a floor over by float error, never in practice; take it back if so.
  for (std::size_t k = order.size(); total > fc::kProbabilityOne && k-- > 0;) {
    if (w[order[k]] > 0) {
      --w[order[k]];
      --total;
    }
  }
  return w;
}

}  // namespace

LoadedFailureTable parse_failure_table(std::string_view json_text, std::string_view source,
                                       bool allow_unreachable) {
  nlohmann::json doc;
  try {
    doc = io::parse_json(json_text, source);
  } catch (const io::InputError& e) {
    throw FailureInputError(e.what());
  }
  if (!doc.is_object()) fail(source, "must be a JSON object with \"states\" and \"matrix\"");
  for (const auto& [key, value] : doc.items()) {
    if (key != "states" && key != "matrix" && key != "allow_unreachable" && key != "comment") {
      fail(source,
           fmt::format("unknown key \"{}\" (expected states, matrix, allow_unreachable)", key));
    }
  }
  if (!doc.contains("states") || !doc["states"].is_array()) fail(source, "missing list \"states\"");
  if (!doc.contains("matrix") || !doc["matrix"].is_array()) fail(source, "missing list \"matrix\"");
  if (doc.contains("allow_unreachable")) {
    if (!doc["allow_unreachable"].is_boolean())
      fail(source, "\"allow_unreachable\" must be true or false");
    allow_unreachable = allow_unreachable || doc["allow_unreachable"].get<bool>();
  }

  const auto& states = doc["states"];
  const std::size_t n = states.size();
  if (n == 0) fail(source, "\"states\" is empty (state 0 must be ground: [])");
  if (n > fc::kMaxFailureStates) {
    fail(source, fmt::format("{} states, at most {}", n, fc::kMaxFailureStates));
  }
  std::vector<std::uint8_t> masks;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t m = parse_state(states[i], i, source);
    if (i == 0 && m != 0) fail(source, "state 0 must be ground ([], no failed actuator)");
    if (i > 0 && m == 0) fail(source, fmt::format("state {}: ground ([]) must be state 0 only", i));
    if (fc::is_forbidden(m)) {
      fail(source,
           fmt::format("state {} ({}): forbidden combination (both ailerons, or ELE with THR)", i,
                       mask_name(m)));
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (masks[j] == m)
        fail(source, fmt::format("state {} ({}) repeats state {}", i, mask_name(m), j));
    }
    masks.push_back(m);
  }

  const auto& matrix = doc["matrix"];
  if (matrix.size() != n)
    fail(source,
         fmt::format("\"matrix\" has {} rows, expected {} (one per state)", matrix.size(), n));
  fc::FailureWeights weights{};
  for (std::size_t i = 0; i < n; ++i) {
    const auto& row = matrix[i];
    if (!row.is_array() || row.size() != n) {
      fail(source,
           fmt::format("matrix row {} ({}): expected {} numbers", i, mask_name(masks[i]), n));
    }
    std::vector<double> p;
    for (std::size_t j = 0; j < n; ++j) {
      if (!row[j].is_number())
        fail(source, fmt::format("matrix row {} column {}: not a number", i, j));
      const double v = row[j].get<double>();
      if (!std::isfinite(v) || v < 0.0 || v > 1.0) {
        fail(source,
             fmt::format("matrix row {} column {}: probability {} outside [0, 1]", i, j, v));
      }
      p.push_back(v);
    }
    const double sum = std::accumulate(p.begin(), p.end(), 0.0);
    if (std::fabs(sum - 1.0) > kRowSumTolerance) {
      fail(source, fmt::format("matrix row {} ({}) sums to {:.9g}, not 1 (tolerance {:g})", i,
                               mask_name(masks[i]), sum, kRowSumTolerance));
    }
    const auto w = to_weights(p);
    std::copy(w.begin(), w.begin() + static_cast<std::ptrdiff_t>(n), weights[i].begin());
  }

  LoadedFailureTable out;
  const fc::FailureTableCheck c = out.table.build(masks, weights, true);
  if (!c.ok() && c.error != fc::FailureTableError::Unreachable) {
    fail(source, fmt::format("state {}: {}", c.state, fc::to_string(c.error)));
  }
  const std::uint32_t reach = out.table.reachable_from_ground();
  std::vector<std::string> unreachable;
  for (std::size_t i = 0; i < n; ++i) {
    if (!((reach >> i) & 1U)) unreachable.push_back(fmt::format("{} ({})", i, mask_name(masks[i])));
  }
  if (!unreachable.empty()) {
    std::string list;
    for (const auto& u : unreachable) list += (list.empty() ? "" : ", ") + u;
    const std::string msg = fmt::format("unreachable from ground: state {}", list);
    if (!allow_unreachable) {
      fail(source, msg + " (set \"allow_unreachable\": true or --allow-unreachable to accept)");
    }
    out.warnings.push_back(fmt::format("{}: {}", source, msg));
  }
  return out;
}

LoadedFailureTable load_failure_table_file(const std::string& path, bool allow_unreachable) {
  std::string text;
  try {
    text = io::read_text_file(path);
  } catch (const io::InputError& e) {
    throw FailureInputError(e.what());
  }
  return parse_failure_table(text, path, allow_unreachable);
}

std::uint64_t failure_table_fnv1a64(const fc::FailureTable& table) {
  std::uint64_t h = 14695981039346656037ULL;
  const auto add = [&h](std::uint64_t v, int bytes) {
    for (int b = 0; b < bytes; ++b) {
      h ^= (v >> (8 * b)) & 0xFFU;
      h *= 1099511628211ULL;
    }
  };
  const std::size_t n = table.size();
  add(n, 1);
  for (std::size_t i = 0; i < n; ++i) add(table.mask(i), 1);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) add(table.weight(i, j), 8);
  return h;
}

}  // namespace sim
