// SPDX-License-Identifier: MIT
#include "sim/budget/trace_recorder.hpp"

#include <gtest/gtest.h>

#include "firmware/app/param_table.hpp"

namespace {

class CountingAutopilot final : public sim::sitl::SensorAutopilot {
 public:
  fc::ActuatorCommands tick(std::uint64_t, const fc::VehicleState&, const hal::RcFrame&) override {
    ADD_FAILURE() << "the recorder passes the sensor tick";
    return {};
  }
  fc::ActuatorCommands tick(std::uint64_t now_us, fw::SensorInput&, const hal::RcFrame&) override {
    ++ticks;
    fc::ActuatorCommands c{};
    c.value[0] = static_cast<float>(now_us) * 1e-6F;
    return c;
  }
  sim::sitl::AutopilotStatus status() const override { return {3, false, 0}; }
  int ticks = 0;
};

TEST(TraceRecorder, PassesThroughAndSerializesChangedParamsMissionAndRecords) {
  CountingAutopilot inner;
  sim::budget::TraceRecorder rec(inner);
  fw::SensorInput s;
  hal::RcFrame rc;
  rc.channel_count = 8;
  rc.pulse_us[7] = 2000;
  for (std::uint64_t t = 0; t < 3; ++t) {
    s.gps.pos_ned_m = {static_cast<float>(t), 0.0F, -40.0F};
    s.gps_fresh = t == 2;
    const fc::ActuatorCommands out = rec.tick(t * 4000, s, rc);
    EXPECT_EQ(out.value[0], static_cast<float>(t * 4000) * 1e-6F);  // the inner app's commands
  }
  // A state tick is refused (the trace has no place for a state).
  EXPECT_THROW(rec.tick(12'000, fc::VehicleState{}, rc), std::logic_error);
  EXPECT_EQ(inner.ticks, 3);
  EXPECT_EQ(rec.status().mission_index, 3U);
  EXPECT_EQ(rec.record_count(), 3U);

  fc::ParamStore params{fw::kParamTable};
  ASSERT_EQ(params.set("FW_RCAC_EN", 1.0F), fc::ParamError::None);
  const std::array<fc::MissionItem, 2> mission{
      {{fc::MissionCommand::Takeoff, 250.0F, 0.0F, 40.0F},
       {fc::MissionCommand::Waypoint, 550.0F, 0.0F, 40.0F}}};
  const std::vector<std::uint8_t> bytes = rec.serialize(params, mission, 42);
  using namespace fw::trace;
  ASSERT_EQ(bytes.size(), kHeaderBytes + 1 * kParamBytes + 2 * kMissionBytes + 3 * kRecordBytes);
  Header h;
  ASSERT_EQ(
      decode_header(std::span<const std::uint8_t, kHeaderBytes>(bytes.data(), kHeaderBytes), h),
      DecodeError::None);
  EXPECT_EQ(h.param_count, 1);  // only the parameter that differs from its default
  EXPECT_EQ(h.mission_count, 2);
  EXPECT_EQ(h.record_count, 3U);
  EXPECT_EQ(h.seed, 42U);
  const Param p = decode_param(
      std::span<const std::uint8_t, kParamBytes>(bytes.data() + kHeaderBytes, kParamBytes));
  EXPECT_EQ(p.name_view(), "FW_RCAC_EN");
  EXPECT_EQ(p.value, 1.0F);
  const std::size_t first = kHeaderBytes + kParamBytes + 2 * kMissionBytes;
  const Record r2 = decode_record(std::span<const std::uint8_t, kRecordBytes>(
      bytes.data() + first + 2 * kRecordBytes, kRecordBytes));
  EXPECT_EQ(r2.now_us, 8000U);
  EXPECT_EQ(r2.sensors.gps.pos_ned_m.x(), 2.0F);
  EXPECT_TRUE(r2.sensors.gps_fresh);
  EXPECT_EQ(r2.rc.pulse_us[7], 2000);
}

}  // namespace
