// SPDX-License-Identifier: MIT
#include "shared/params/param_store.hpp"

#include <cmath>

namespace fc {

std::string_view to_string(ParamError e) {
  switch (e) {
    case ParamError::None:
      return "ok";
    case ParamError::UnknownName:
      return "unknown parameter name";
    case ParamError::NotFinite:
      return "value is not a finite number";
    case ParamError::OutOfRange:
      return "value out of range";
    case ParamError::NotInteger:
      return "value must be an integer";
  }
  return "unknown error";
}

ParamStore::ParamStore(std::span<const ParamDef> defs)
    : defs_(defs.size() <= kCapacity ? defs : defs.first(kCapacity)) {
  reset_defaults();
}

void ParamStore::reset_defaults() {
  for (std::size_t i = 0; i < defs_.size(); ++i) values_[i] = defs_[i].default_value;
  ++generation_;
}

std::optional<std::size_t> ParamStore::find(std::string_view name) const {
  for (std::size_t i = 0; i < defs_.size(); ++i) {
    if (defs_[i].name == name) return i;
  }
  return std::nullopt;
}

float ParamStore::get(std::string_view name) const {
  const auto i = find(name);
  return i ? values_[*i] : std::nanf("");
}

std::int32_t ParamStore::get_int(std::string_view name) const {
  const auto i = find(name);
  return i ? static_cast<std::int32_t>(values_[*i]) : 0;
}

ParamError ParamStore::check(std::string_view name, float value) const {
  const auto i = find(name);
  if (!i) return ParamError::UnknownName;
  const ParamDef& d = defs_[*i];
  if (!std::isfinite(value)) return ParamError::NotFinite;
  if (d.type == ParamType::Int32 && std::nearbyint(value) != value) return ParamError::NotInteger;
  if (value < d.min || value > d.max) return ParamError::OutOfRange;
  return ParamError::None;
}

ParamError ParamStore::set(std::string_view name, float value) {
  const ParamError e = check(name, value);
  if (e != ParamError::None) return e;
  values_[*find(name)] = value;
  ++generation_;
  return ParamError::None;
}

ParamBatchResult ParamStore::set_all(std::span<const ParamAssignment> assignments) {
  for (std::size_t k = 0; k < assignments.size(); ++k) {
    const ParamError e = check(assignments[k].name, assignments[k].value);
    if (e != ParamError::None) return {e, k};
  }
  for (const ParamAssignment& a : assignments) values_[*find(a.name)] = a.value;
  ++generation_;
  return {};
}

}  // namespace fc
