// SPDX-License-Identifier: MIT
#include "sim/experiment/flight_result.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace ex = sim::experiment;

namespace {

ex::FlightResult sample() {
  ex::FlightResult r;
  r.id = "pid_failure_s3";
  r.controller = "pid";
  r.condition = "failure";
  r.seed = 3;
  r.failure_seed = 77;
  r.outcome = ex::FlightOutcome::Crash;
  r.end_reason = "ground contact";
  r.duration_s = 123.5;
  r.crash_time_s = 120.25;
  r.crash_state = 5;
  r.crash_mask = 0x12;
  r.distance_m = 2000.0;
  r.mission_index = 4;
  r.track_points = 1000;
  r.dtw_m = 1234.5;  // dtw_norm_m and the cross-track metrics stay NaN: stored as null
  r.dtw_path_length = 1500;
  r.onsets = 2;
  r.timeline = {{20.0, 1, 0x01}, {25.5, 5, 0x12}};
  return r;
}

std::string error_of(const nlohmann::json& j) {
  try {
    (void)ex::result_from_json(j);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(FlightResult, RoundTripsThroughJsonWithNanAsNull) {
  const ex::FlightResult r = sample();
  const nlohmann::json j = ex::to_json(r);
  EXPECT_TRUE(j.at("dtw_norm_m").is_null());
  const ex::FlightResult back = ex::result_from_json(j);
  EXPECT_EQ(ex::to_json(back), j);
  EXPECT_EQ(back.outcome, ex::FlightOutcome::Crash);
  EXPECT_TRUE(std::isnan(back.dtw_norm_m));
  EXPECT_DOUBLE_EQ(back.crash_time_s, 120.25);
  ASSERT_EQ(back.timeline.size(), 2U);
  EXPECT_EQ(back.timeline[1].mask, 0x12);
}

TEST(FlightResult, TimelineCarriesTheComponentsAndReadsOldResultsAsActuatorsOnly) {
  ex::FlightResult r = sample();
  // GPS (bit 5) and the elevator (bit 2) failed; the actuator mask keeps the elevator only.
  r.timeline = {{20.0, 1, 0x00, 0x020}, {25.5, 5, 0x04, 0x024}};
  const nlohmann::json j = ex::to_json(r);
  EXPECT_EQ(j.at("timeline").at(1), nlohmann::json::array({25.5, 5, 0x04, 0x024}));
  const ex::FlightResult back = ex::result_from_json(j);
  ASSERT_EQ(back.timeline.size(), 2U);
  EXPECT_EQ(back.timeline[0].mask, 0x00);
  EXPECT_EQ(back.timeline[0].components, 0x020);
  EXPECT_EQ(back.timeline[1].mask, 0x04);
  EXPECT_EQ(back.timeline[1].components, 0x024);
  EXPECT_EQ(ex::to_json(back), j);
  // A result written before the components were recorded: [t_s, state, mask].
  nlohmann::json old = j;
  old["timeline"] = nlohmann::json::array(
      {nlohmann::json::array({20.0, 1, 0x01}), nlohmann::json::array({25.5, 5, 0x12})});
  const ex::FlightResult o = ex::result_from_json(old);
  ASSERT_EQ(o.timeline.size(), 2U);
  EXPECT_EQ(o.timeline[0].components, 0x01);
  EXPECT_EQ(o.timeline[1].mask, 0x12);
  EXPECT_EQ(o.timeline[1].components, 0x12);
  EXPECT_DOUBLE_EQ(o.timeline[1].t_s, 25.5);
  EXPECT_EQ(o.timeline[1].state, 5);
  // A component beyond the chain's 11 is refused, naming the field and the event.
  nlohmann::json bad = j;
  bad["timeline"] = nlohmann::json::array({nlohmann::json::array({25.5, 5, 0x04, 0x804})});
  EXPECT_EQ(error_of(bad),
            "result: field 'timeline': the event at 25.5 s has components 0x804, beyond the 11 "
            "components of the chain");
  bad["timeline"] = nlohmann::json::array({nlohmann::json::array({25.5, 5, 0x04, 36, 1})});
  EXPECT_EQ(error_of(bad), "result: field 'timeline' has the wrong type");
}

TEST(FlightResult, NamesTheMissingOrMistypedField) {
  nlohmann::json j = ex::to_json(sample());
  j.erase("track_points");
  EXPECT_EQ(error_of(j), "result: field 'track_points' missing");
  j = ex::to_json(sample());
  j["seed"] = "three";
  EXPECT_EQ(error_of(j), "result: field 'seed' has the wrong type");
  j = ex::to_json(sample());
  j["timeline"] = nlohmann::json::array({nlohmann::json::array({1.0, 2})});
  EXPECT_EQ(error_of(j), "result: field 'timeline' has the wrong type");
  j = ex::to_json(sample());
  j["outcome"] = "landed";
  EXPECT_EQ(error_of(j), "result: field 'outcome' is 'landed' (completed, crash or fault)");
  EXPECT_EQ(error_of(nlohmann::json::array()), "result: field 'id' missing");
}

TEST(FlightResult, SensorDetectionsRoundTripAndAreOptional) {
  ex::FlightResult r = sample();
  EXPECT_FALSE(ex::to_json(r).contains("detections")) << "actuator-only results are unchanged";
  r.detections = {{"airspeed", 41.0, 43.5},
                  {"gps_lost", 50.0, std::nan("")},
                  {"baro_stuck", std::nan(""), 60.0}};
  const nlohmann::json j = ex::to_json(r);
  const ex::FlightResult back = ex::result_from_json(j);
  ASSERT_EQ(back.detections.size(), 3U);
  EXPECT_EQ(back.detections[0], r.detections[0]);
  EXPECT_TRUE(std::isnan(back.detections[1].detected_s));
  EXPECT_TRUE(std::isnan(back.detections[2].onset_s));
  EXPECT_EQ(ex::to_json(back), j);
  nlohmann::json bad = j;
  bad["detections"] = nlohmann::json::array({nlohmann::json::array({1.0, 2.0})});
  EXPECT_NE(error_of(bad).find("detections"), std::string::npos);
}
