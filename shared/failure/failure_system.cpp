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
  actuator_chain_enabled_ = false;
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
  event_ = &kNoEvent;
  pending_ = false;
  rc_index_ = std::size_t{config.rc_channel} - 1U;  // channel 0 (none) wraps: never below a size
  actuator_chain_enabled_ = config.enabled;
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

void FailureSystem::decide_disabled(std::uint64_t now_us) {
  // The chain sees the switch off (a switch-off edge still returns it to ground).
  ChainTransition& t = decided_->transition;
  pending_ = chain_.update(now_us, false, t);
  if (pending_) mask_ = t.mask;
}

void FailureSystem::decide_joint(std::uint64_t now_us, bool on) {
  JointFailureChain& chain = joint_->chain;
  if (!on || !chain.sampling()) {
    decide_joint_edge(now_us, on);
    return;
  }
  if (!chain.due(now_us)) {
    pending_ = false;
    // No transition, so the same mask: only the sensor injector's clock (of its drifts) moves.
    sensors_.set_time(now_us);
    chain.prepare_next();
    return;
  }
  // The sampled step written into the event slot (its mask field takes the actuator bits, the
  // whole mask is kept for inject()): no transition to copy.
  ChainTransition& t = decided_->transition;
  const ComponentMask m = chain.step_due(now_us, t);
  t.mask = actuators_of(m);
  transition_components_ = m;
  mask_ = t.mask;
  pending_ = true;
  sensors_.update(now_us, sensors_of(m));
}

void FailureSystem::decide_joint_edge(std::uint64_t now_us, bool on) {
  JointFailureChain::Transition t;  // update() writes every field when it returns true
  pending_ = joint_->chain.update(now_us, on, t);
  if (pending_) {
    decided_->transition = {t.kind, t.time_us, t.since_on_us,       t.step,
                            t.from, t.to,      actuators_of(t.mask)};
    transition_components_ = t.mask;
    mask_ = decided_->transition.mask;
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
    // decide() wrote the transition into this slot: only the held values and the components are
    // added, and the next decision takes the other slot.
    FailureEvent& e = *decided_;
    e.held = injector_.held();
    e.components = joint_ != nullptr ? transition_components_ : ComponentMask{e.transition.mask};
    std::optional<FailureEvent>* const shown = decided_slot_;
    event_ = shown;
    decided_slot_ = other_slot_;
    other_slot_ = shown;
    decided_ = &**decided_slot_;
    pending_ = false;
  } else {
    event_ = &kNoEvent;
  }
  return out;
}

}  // namespace fc
