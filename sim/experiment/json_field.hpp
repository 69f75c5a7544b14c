// SPDX-License-Identifier: MIT
#pragma once
// One way to read a field of a stored JSON record (a design, a flight result): a missing field
// or one of another type is std::invalid_argument "<record>: field '<name>' missing" or
// "... has the wrong type", never nlohmann's own exception.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string_view>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

namespace sim::experiment {

template <class T>
void read_field(const nlohmann::json& j, std::string_view record, const char* name, T& out) {
  if (!j.is_object() || !j.contains(name)) {
    throw std::invalid_argument(fmt::format("{}: field '{}' missing", record, name));
  }
  try {
    out = j.at(name).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::invalid_argument(fmt::format("{}: field '{}' has the wrong type", record, name));
  }
}

/// A number that may be absent in value: JSON has no NaN, so "no value" is stored as null.
inline void read_number_or_null(const nlohmann::json& j, std::string_view record, const char* name,
                                double& out) {
  if (j.is_object() && j.contains(name) && j.at(name).is_null()) {
    out = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  read_field(j, record, name, out);
}

}  // namespace sim::experiment
