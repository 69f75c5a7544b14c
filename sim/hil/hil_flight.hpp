// SPDX-License-Identifier: MIT
#pragma once
// One flight of the HIL mission (fw::kHilMission), either through the HIL endpoint (the firmware
// on the other end of a link) or in-process (the same fw::FlightApp, the same parameters), and
// the comparison of two such flights: failure timeline and track.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/hil/hil_endpoint.hpp"
#include "sim/physics/airframe.hpp"
#include "sim/sitl/csv_log_writer.hpp"
#include "sim/sitl/flight_summary.hpp"
#include "sim/sitl/scenario.hpp"

namespace sim::hil {

struct TrackPoint {
  std::uint64_t time_us = 0;
  Eigen::Vector3d pos_ned = Eigen::Vector3d::Zero();  ///< true CG position, m from home
};

struct RecordedFlight {
  sitl::FlightSummary summary{};
  std::vector<TrackPoint> track;          ///< one point per control tick
  std::vector<ReportedFailure> failures;  ///< every failure-chain event, in order
  HilEndpointStats link{};                ///< HIL flights only
  bool link_lost = false;  ///< HIL flight ended because the firmware stopped answering
};

/// The failure switch's 1-based RC channel as the HIL firmware reads it: FW_AF_RC_CHAN of PX4
/// v1.10's defaults with fw::kHilParamOverrides (what the boards boot with and fly_in_process
/// flies). The simulator drives the switch there (Scenario::failure_switch_channel).
std::size_t hil_failure_switch_channel();

/// The reference: fw::FlightApp in-process with PX4 v1.10 defaults + fw::kHilParamOverrides, on
/// what the firmware flies in `input` mode: the onboard estimate of the same sensor samples
/// (Sensors: `scenario` flown with StateSource::Estimate), or the true state (State: Truth).
RecordedFlight fly_in_process(const sitl::Scenario& scenario, const Airframe& airframe,
                              HilInputMode input, sitl::CsvLogWriter* log = nullptr);

/// Through `endpoint` (already connected); ends like SITL, or when the link is lost. Sends the
/// shutdown command at the end when `shutdown_at_end`.
RecordedFlight fly_hil(HilEndpoint& endpoint, const sitl::Scenario& scenario,
                       const Airframe& airframe, sitl::CsvLogWriter* log = nullptr,
                       bool shutdown_at_end = true);

struct FlightComparison {
  bool timeline_equal = false;
  std::size_t failures_a = 0, failures_b = 0;
  std::size_t first_timeline_difference = 0;  ///< index, when not equal
  double max_track_error_m = 0.0;  ///< largest 3-D distance between the tracks at equal times
  double mean_track_error_m = 0.0;
  std::size_t compared_points = 0;
  std::size_t length_a = 0, length_b = 0;
  std::string describe() const;
};

FlightComparison compare_flights(const RecordedFlight& a, const RecordedFlight& b);

}  // namespace sim::hil
