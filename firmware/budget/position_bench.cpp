// SPDX-License-Identifier: MIT
#include "firmware/budget/position_bench.hpp"

#include <cstring>

#include "firmware/app/elapsed_s.hpp"
#include "shared/control/euler.hpp"
#include "shared/core/schedule.hpp"

namespace fw {
namespace {

std::uint32_t part_count(const FlightApp& app, PositionPart p) {
  return app.position_part(p).count();
}

}  // namespace

void PositionBench::before_tick(const FlightApp& app) {
  // A byte copy, padding included, so that the memcmp after the parts compares like with like;
  // the controller holds no pointer but its mission's span (read only, still valid).
  std::memcpy(static_cast<void*>(&copy_), static_cast<const void*>(&app.position_controller()),
              sizeof copy_);
  for (std::size_t p = 0; p < kPositionPartCount; ++p) {
    part_counts_[p] = part_count(app, static_cast<PositionPart>(p));
  }
  coarse_sum_ = app.perf(Task::Position).sum();
}

void PositionBench::close_update(std::uint32_t coarse, std::uint64_t now_us) {
  // Not reproduced (the application changed its controller outside the parts on that tick, e.g.
  // a command): the update counts with the application's own reading, an upper bound.
  const std::uint32_t cost = update_ok_ ? update_cost_ : coarse;
  if (!update_ok_) ++mismatches_;
  const std::uint32_t worst = per_update_.max();
  per_update_.add(cost);
  if (per_update_.max() > worst) worst_at_us_ = now_us;
  update_cost_ = 0;
  update_ok_ = true;
  update_open_ = false;
}

void PositionBench::after_tick(const FlightApp& app, const fc::VehicleState& state,
                               std::uint64_t now_us) {
  const auto ran = [&](PositionPart p) {
    return part_count(app, p) != part_counts_[static_cast<std::size_t>(p)];
  };
  const bool navigator = ran(PositionPart::Navigator);
  const bool lateral = ran(PositionPart::Lateral);
  const bool longitudinal = ran(PositionPart::Longitudinal);
  if (!navigator && !lateral && !longitudinal) return;
  // What the application's counter added this tick: an update it closed, as it read it.
  const auto coarse = static_cast<std::uint32_t>(app.perf(Task::Position).sum() - coarse_sum_);
  fc::PositionController& pc = copy_;
  const fc::AttitudeSolution att = fc::attitude_solution(state.q_nb);
  const std::uint32_t period = fc::stage_def(fc::Stage::PositionControl).period_us;
  const float nominal_s = static_cast<float>(period) * kUsToS;
  // The application's parts in its order, with its dt (the first tick: one period).
  if (navigator) {
    // An update whose TECS never ran is closed by the next navigator step, as the application's.
    if (update_open_) close_update(coarse, now_us);
    const float dt = started_ ? elapsed_s(now_us, last_navigator_us_, period) : nominal_s;
    update_cost_ += timer_.cost([&] { pc.update_navigator(state, dt); });
    last_navigator_us_ = now_us;
    update_open_ = true;
  }
  if (lateral) {
    const float dt = started_ ? elapsed_s(now_us, last_position_us_, period) : nominal_s;
    update_cost_ += timer_.cost([&] { (void)pc.update_l1(state, att, dt); });
    last_position_us_ = now_us;
    update_open_ = true;
  }
  if (longitudinal) update_cost_ += timer_.cost([&] { (void)pc.update_longitudinal(state, att); });
  started_ = true;
  if (std::memcmp(static_cast<const void*>(&copy_),
                  static_cast<const void*>(&app.position_controller()), sizeof copy_) != 0) {
    update_ok_ = false;
  }
  if (longitudinal) close_update(coarse, now_us);
}

}  // namespace fw
