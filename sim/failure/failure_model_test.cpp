// SPDX-License-Identifier: MIT
// The table `fwsim failure` (and `fwsim failure fit`) analyses is the one the flight application
// flies, to the bit, for probabilities where rounding in double and in float disagree.
#include "sim/failure/failure_model.hpp"

#include <fmt/core.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "firmware/app/app_config.hpp"
#include "firmware/app/flight_app.hpp"
#include "firmware/app/param_table.hpp"
#include "sim/cli/command_registry.hpp"
#include "sim/cli/param_overrides.hpp"

namespace {

/// Floats p in [0, 1] whose ppm the flight code rounds (one float multiply by 1e6f, + 0.5,
/// truncation) differently from llround(double(p) * 1e6): the values the analysis once got wrong.
std::vector<float> awkward_probabilities(std::size_t want) {
  std::vector<float> out;
  for (std::uint32_t k = 100'000; k < 900'000 && out.size() < want; k += 997) {
    // The floats next to a half ppm, k + 0.5.
    float lo = static_cast<float>((k + 0.5) / 1e6);
    for (int i = 0; i < 3; ++i) lo = std::nextafter(lo, 0.0F);
    float p = lo;
    for (int n = 0; n < 7; ++n, p = std::nextafter(p, 1.0F)) {
      const auto flight = static_cast<std::uint32_t>(p * 1.0e6F + 0.5F);
      const auto dbl = static_cast<std::uint32_t>(std::llround(static_cast<double>(p) * 1e6));
      if (flight != dbl) {
        out.push_back(p);
        break;
      }
    }
  }
  return out;
}

TEST(FailureModel, AnalysedTableIsTheFlownOne) {
  const std::vector<float> ps = awkward_probabilities(8);
  ASSERT_GE(ps.size(), 4U) << "no awkward probability found: the test would prove nothing";
  for (const float p : ps) {
    for (const char* which : {"FW_AF_LB_PROB", "FW_AF_GS_PROB"}) {
      for (const int table_kind : {0, 1}) {
        const std::string assignment = fmt::format("{}={:.9g}", which, p);
        sim::FailureModelOptions o;
        o.params = {assignment, fmt::format("FW_AF_TABLE={}", table_kind)};
        if (p > 0.6F)
          o.params.push_back(fmt::format(
              "{}=0.1", std::string(which) == "FW_AF_LB_PROB" ? "FW_AF_GS_PROB" : "FW_AF_LB_PROB"));
        const sim::FailureModel m = sim::resolve_failure_model(o);

        fc::ParamStore app_params(fw::kParamTable);
        sim::cli::apply_overrides(app_params, o.params);
        const fw::AppConfigResult cfg = fw::load_app_config(app_params);
        ASSERT_TRUE(cfg.ok()) << cfg.reason;
        const auto app = std::make_unique<fw::FlightApp>(cfg.config);
        const fc::FailureTable& flown = app->failure().table();
        EXPECT_EQ(m.config.p_loop_ppm, cfg.config.failure.p_loop_ppm) << assignment;
        EXPECT_EQ(m.config.p_ground_ppm, cfg.config.failure.p_ground_ppm) << assignment;
        ASSERT_EQ(m.table.size(), flown.size());
        for (std::size_t i = 0; i < flown.size(); ++i) {
          EXPECT_EQ(m.table.mask(i), flown.mask(i));
          for (std::size_t j = 0; j < flown.size(); ++j)
            ASSERT_EQ(m.table.weight(i, j), flown.weight(i, j))
                << assignment << " " << i << "," << j;
        }
      }
    }
  }
}

TEST(FailureModel, BadProfileIsAnError) {
  sim::FailureModelOptions o;
  o.profile = "nope";
  EXPECT_THROW((void)sim::resolve_failure_model(o), sim::cli::CommandError);
}

}  // namespace
