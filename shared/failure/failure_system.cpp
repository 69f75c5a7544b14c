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

FailureTableCheck FailureSystem::configure_sensors(const SensorFailureConfig& config,
                                                   JointFailureStorage& storage) {
  apply_config(config_);  // the actuator-only chain, also when the joint one is refused
  if (!config.joint) return {};
  SensorInjector probe{};
  if (!probe.configure(config.injector, config_.seed))
    return {FailureTableError::BadSensorEffect, 0, 0};
  const FailureTableCheck c = storage.table.build(config.rules);
  if (!c.ok() && c.error != FailureTableError::Unreachable) return c;
  joint_ = &storage;
  joint_->chain.configure(config_.seed, config_.step_period_us);
  (void)joint_->chain.set_replay({});
  (void)sensors_.configure(config.injector, config_.seed);
  return c;
}

void FailureSystem::apply_config(const FailureConfig& config) {
  joint_ = nullptr;
  mask_ = 0;
  sensors_.restart();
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

void FailureSystem::decide_joint(std::uint64_t now_us, bool on) {
  JointFailureChain::Transition t;  // update() writes every field when it returns true
  pending_ = joint_->chain.update(now_us, on, t);
  if (pending_) {
    transition_ = {t.kind, t.time_us, t.since_on_us, t.step, t.from, t.to, actuators_of(t.mask)};
    transition_components_ = t.mask;
    mask_ = transition_.mask;
    if (t.kind == ChainEventKind::SwitchOn) {
      injector_.restart();
      sensors_.restart();
    }
    sensors_.update(now_us, sensors_of(t.mask));
    return;
  }
  // The chain's mask changes only with a transition: the same mask again would only move the
  // injector's clock (onsets none, captures kept).
  sensors_.set_time(now_us);
}

ControlDemand FailureSystem::inject_channels(const ControlDemand& demand) {
  if (config_.inject != FailureInjectionPoint::Channel) return demand;
  const ActuatorCommands in{{demand.roll, demand.pitch, demand.yaw, demand.throttle, 0.0F}};
  const ActuatorCommands out = injector_.apply(in, mask_);
  return {out.value[0], out.value[1], out.value[2], out.value[3]};
}

ActuatorCommands FailureSystem::inject(const ActuatorCommands& commanded) {
  const ActuatorCommands out = config_.inject == FailureInjectionPoint::Actuator
                                   ? injector_.apply(commanded, mask_)
                                   : commanded;
  if (pending_) {
    // Built in place, field by field (a FailureEvent temporary and its copy cost twice as much).
    event_.emplace(transition_, injector_.held(),
                   joint_ != nullptr ? transition_components_ : ComponentMask{transition_.mask});
    pending_ = false;
  } else {
    event_.reset();
  }
  return out;
}

}  // namespace fc
