// SPDX-License-Identifier: MIT
// fc::ParamStore on the target: the rules of shared/params, with values derived by hand from a
// small table written here (bounds chosen so every rule has a case).
#include <array>
#include <cmath>

#include "firmware/boards/common/self_test.hpp"
#include "shared/params/param_store.hpp"

namespace {
constexpr std::array<fc::ParamDef, 3> kTable{{
    {"T_RATE", fc::ParamType::Int32, 50.0F, 50.0F, 400.0F, "Hz", "rate"},
    {"T_MIN", fc::ParamType::Int32, 1000.0F, 800.0F, 1400.0F, "us", "minimum"},
    {"T_GAIN", fc::ParamType::Float, 0.5F, 0.0F, 1.0F, "", "gain"},
}};
static_assert(fc::param_table_valid(kTable));
}  // namespace

FW_SELF_TEST(param_store_defaults_and_validation) {
  static fc::ParamStore store{kTable};  // static: 1 KiB of values, kept off the stack
  store.reset_defaults();
  t.check(store.get("T_MIN") == 1000.0F, "T_MIN default 1000");
  t.check(store.get_int("T_RATE") == 50, "T_RATE default 50");
  t.check(std::isnan(store.get("NO_SUCH_PARAM")), "unknown name reads NaN");

  const std::uint32_t gen = store.generation();
  t.check(store.set("T_MIN", 1500.0F) == fc::ParamError::OutOfRange,
          "1500 above T_MIN's 1400 rejected");
  t.check(store.get("T_MIN") == 1000.0F, "rejected value changed nothing");
  t.check(store.set("T_RATE", 100.5F) == fc::ParamError::NotInteger,
          "fractional integer parameter rejected");
  t.check(store.set("T_GAIN", NAN) == fc::ParamError::NotFinite, "NaN rejected");
  t.check(store.set("NOPE", 1.0F) == fc::ParamError::UnknownName, "unknown name rejected");
  t.check(store.generation() == gen, "generation unchanged by rejections");

  const std::array<fc::ParamAssignment, 2> batch{{{"T_GAIN", 0.25F}, {"T_RATE", 9000.0F}}};
  const fc::ParamBatchResult r = store.set_all(batch);
  t.check(r.error == fc::ParamError::OutOfRange && r.index == 1U, "batch names its second entry");
  t.check(store.get("T_GAIN") == 0.5F, "failed batch is all-or-nothing");

  t.check(store.set("T_RATE", 400.0F) == fc::ParamError::None, "400 accepted");
  t.check(store.get_int("T_RATE") == 400 && store.generation() == gen + 1U,
          "value and generation updated");
}
