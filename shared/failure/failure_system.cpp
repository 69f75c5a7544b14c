// SPDX-License-Identifier: MIT
// Integer decisions and float copies only (part of the Cortex-M3 no-float proof).
#include "shared/failure/failure_system.hpp"

namespace fc {

FailureSystem::FailureSystem() {
  // The default rules always build: usable before the application loads its parameters.
  (void)table_.build_default(config_.max_order, config_.p_loop_ppm, config_.p_ground_ppm);
  apply_config(config_);
}

FailureTableCheck FailureSystem::configure(const FailureConfig& config) {
  const FailureTableCheck c =
      config.table == FailureTableKind::Paper2023
          ? table_.build_paper2023(config.p_loop_ppm, config.p_ground_ppm)
          : table_.build_default(config.max_order, config.p_loop_ppm, config.p_ground_ppm);
  // Unreachable states (stay or ground probability 1) are the user's choice: built and reported.
  if (!c.ok() && c.error != FailureTableError::Unreachable) return c;
  apply_config(config);
  return c;
}

FailureTableCheck FailureSystem::configure(const FailureConfig& config, const FailureTable& table) {
  const FailureTableCheck c = table.validate();
  if (!c.ok() && c.error != FailureTableError::Unreachable) return c;
  table_ = table;
  apply_config(config);
  return c;
}

void FailureSystem::apply_config(const FailureConfig& config) {
  config_ = config;
  chain_.configure(config.seed, config.step_period_us);
  (void)chain_.set_replay({});
  injector_.configure(config.effect, config.value, config.loe_k, config.stuck_frac_q16,
                      config.seed);
  event_.reset();
  pending_ = false;
}

ActuatorCommands FailureSystem::tick(std::uint64_t now_us,
                                     std::span<const std::uint16_t> rc_pulse_us,
                                     const ActuatorCommands& commanded) {
  decide(now_us, rc_pulse_us);
  return inject(commanded);
}

ActuatorCommands FailureSystem::tick_switch(std::uint64_t now_us, bool switch_on,
                                            const ActuatorCommands& commanded) {
  decide_switch(now_us, switch_on);
  return inject(commanded);
}

void FailureSystem::decide(std::uint64_t now_us, std::span<const std::uint16_t> rc_pulse_us) {
  const std::size_t ch = config_.rc_channel;  // 1-based
  const bool on =
      ch >= 1U && ch <= rc_pulse_us.size() && rc_pulse_us[ch - 1U] > config_.rc_threshold_us;
  decide_switch(now_us, on);
}

void FailureSystem::decide_switch(std::uint64_t now_us, bool switch_on) {
  switch_on_ = switch_on;
  pending_ = chain_.update(now_us, switch_on && config_.enabled, transition_);
  // The effect stream restarts with the state stream: the stuck values, too, depend only on the
  // seed and the time since switch-on.
  if (pending_ && transition_.kind == ChainEventKind::SwitchOn) injector_.restart();
}

ControlDemand FailureSystem::inject_channels(const ControlDemand& demand) {
  if (config_.inject != FailureInjectionPoint::Channel) return demand;
  const ActuatorCommands in{{demand.roll, demand.pitch, demand.yaw, demand.throttle, 0.0F}};
  const ActuatorCommands out = injector_.apply(in, chain_.mask());
  return {out.value[0], out.value[1], out.value[2], out.value[3]};
}

ActuatorCommands FailureSystem::inject(const ActuatorCommands& commanded) {
  const ActuatorCommands out = config_.inject == FailureInjectionPoint::Actuator
                                   ? injector_.apply(commanded, chain_.mask())
                                   : commanded;
  if (pending_) {
    event_ = FailureEvent{transition_, injector_.held()};
    pending_ = false;
  } else {
    event_.reset();
  }
  return out;
}

}  // namespace fc
