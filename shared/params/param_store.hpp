// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "shared/params/param_def.hpp"

namespace fc {

enum class ParamError : std::uint8_t { None, UnknownName, NotFinite, OutOfRange, NotInteger };

/// Short reason for an error, for messages such as "FW_RR_P: out of range [0, 1]".
std::string_view to_string(ParamError e);

/// One assignment, as read from an airframe file or a command line.
struct ParamAssignment {
  std::string_view name;
  float value = 0.0F;
};

/// Result of a batch assignment: the first offending entry, if any (then nothing was changed).
struct ParamBatchResult {
  ParamError error = ParamError::None;
  std::size_t index = 0;  ///< which assignment failed
};

/// Current values of a parameter table. Validate-then-set: a rejected value changes nothing.
class ParamStore {
 public:
  static constexpr std::size_t kCapacity = 256;

  /// `defs` must outlive the store (the tables are constexpr statics). At most kCapacity entries.
  explicit ParamStore(std::span<const ParamDef> defs);

  std::span<const ParamDef> defs() const { return defs_; }
  std::optional<std::size_t> find(std::string_view name) const;

  /// Value by name; NaN when the name is unknown (names used in code are checked by tests).
  float get(std::string_view name) const;
  std::int32_t get_int(std::string_view name) const;
  float value(std::size_t i) const { return values_[i]; }

  ParamError check(std::string_view name, float value) const;
  ParamError set(std::string_view name, float value);
  /// All or nothing: validates every assignment first.
  ParamBatchResult set_all(std::span<const ParamAssignment> assignments);
  void reset_defaults();

  /// Bumped on every successful change, so users can re-read their configuration.
  std::uint32_t generation() const { return generation_; }

 private:
  std::span<const ParamDef> defs_;
  std::array<float, kCapacity> values_{};
  std::uint32_t generation_ = 0;
};

}  // namespace fc
