// SPDX-License-Identifier: MIT
#include "sim/budget/trace_recorder.hpp"

#include <stdexcept>

#include "sim/io/output_file.hpp"

namespace sim::budget {

fc::ActuatorCommands TraceRecorder::tick(std::uint64_t, const fc::VehicleState&,
                                         const hal::RcFrame&) {
  throw std::logic_error(
      "budget trace: the trace records sensor samples; fly on the estimate (state_source "
      "Estimate), not on the true state");
}

fc::ActuatorCommands TraceRecorder::tick(std::uint64_t now_us, fw::SensorInput& sensors,
                                         const hal::RcFrame& rc) {
  const std::size_t at = records_.size();
  records_.resize(at + fw::trace::kRecordBytes);
  fw::trace::encode_record({now_us, sensors, rc},
                           std::span<std::uint8_t, fw::trace::kRecordBytes>(
                               records_.data() + at, fw::trace::kRecordBytes));
  return inner_.tick(now_us, sensors, rc);
}

std::vector<std::uint8_t> TraceRecorder::serialize(const fc::ParamStore& params,
                                                   std::span<const fc::MissionItem> mission,
                                                   std::uint64_t seed) const {
  std::vector<fw::trace::Param> changed;
  const auto defs = params.defs();
  for (std::size_t i = 0; i < defs.size(); ++i) {
    if (params.value(i) == defs[i].default_value) continue;
    if (defs[i].name.size() > fw::trace::kParamNameBytes) {
      throw std::invalid_argument("parameter " + std::string(defs[i].name) +
                                  ": name longer than 16 characters");
    }
    fw::trace::Param p;
    for (std::size_t k = 0; k < defs[i].name.size(); ++k) p.name[k] = defs[i].name[k];
    p.value = params.value(i);
    changed.push_back(p);
  }
  if (changed.size() > fw::trace::kMaxParams)
    throw std::invalid_argument("more than 64 changed parameters");
  if (mission.size() > fw::trace::kMaxMission)
    throw std::invalid_argument("mission longer than 64 items");

  fw::trace::Header h;
  h.param_count = static_cast<std::uint16_t>(changed.size());
  h.mission_count = static_cast<std::uint16_t>(mission.size());
  h.record_count = static_cast<std::uint32_t>(record_count());
  h.seed = seed;

  using namespace fw::trace;
  std::vector<std::uint8_t> out(kHeaderBytes + changed.size() * kParamBytes +
                                mission.size() * kMissionBytes);
  std::uint8_t* p = out.data();
  encode_header(h, std::span<std::uint8_t, kHeaderBytes>(p, kHeaderBytes));
  p += kHeaderBytes;
  for (const Param& c : changed) {
    encode_param(c, std::span<std::uint8_t, kParamBytes>(p, kParamBytes));
    p += kParamBytes;
  }
  for (const fc::MissionItem& m : mission) {
    encode_mission_item(m, std::span<std::uint8_t, kMissionBytes>(p, kMissionBytes));
    p += kMissionBytes;
  }
  out.insert(out.end(), records_.begin(), records_.end());
  return out;
}

void write_file(const std::string& path, std::span<const std::uint8_t> bytes) {
  io::write_file(path, bytes);  // every write and the close checked; sim::io::OutputError
}

}  // namespace sim::budget
