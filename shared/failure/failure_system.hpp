// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include "shared/core/actuator.hpp"
#include "shared/core/control_demand.hpp"
#include "shared/failure/failure_chain.hpp"
#include "shared/failure/failure_config.hpp"
#include "shared/failure/failure_event.hpp"
#include "shared/failure/failure_injector.hpp"
#include "shared/failure/failure_table.hpp"
#include "shared/failure/joint_failure_table.hpp"
#include "shared/failure/sensor_failure_injector.hpp"

namespace fc {

/// The joint chain's table and chain (about 17 KB), owned by whoever flies the joint chain and lent
/// to one FailureSystem (configure_sensors), so that a system on the actuator-only chain, e.g. the
/// budget image's timing copies, does not carry it.
struct JointFailureStorage {
  JointFailureStorage() = default;
  JointFailureStorage(const JointFailureStorage&) = delete;  // the chain points at the table
  JointFailureStorage& operator=(const JointFailureStorage&) = delete;
  JointFailureChain chain{table};  // points at the table (declared last), not read in construction
  /// Last: the members the 250 Hz path uses stay within a load's 4 KB immediate offset.
  JointFailureTable table{};
};

/// Chain + injector, statically allocated and never torn down: "off" is pass-through. The
/// application calls tick() once per 250 Hz tick between the mixer and the outputs; the chain
/// decides first, so switching off restores pass-through in the same tick.
class FailureSystem {
 public:
  /// Default configuration and the default 18-state table, switch off.
  FailureSystem();
  FailureSystem(const FailureSystem&) = delete;  // the chain points at our table
  FailureSystem& operator=(const FailureSystem&) = delete;

  /// The config's table (FW_AF_TABLE: the rules, or the 2023 module's 15 states from p_loop and
  /// p_ground; max order then plays no part). On a rule error nothing changes. Resets to ground,
  /// off; the next switch-on starts the sequence from the seed.
  FailureTableCheck configure(const FailureConfig& config);
  /// A user table (already validated by its loader; validated again here). Resets to ground, off.
  FailureTableCheck configure(const FailureConfig& config, const FailureTable& table);
  /// The joint chain over actuators and sensors (FW_AF_SNS_EN = 1) instead of the actuator-only
  /// chain, with the actuator configuration's seed, period, switch and actuator effects; the
  /// sensor injector follows its sensor bits. Call after configure() (which returns to the
  /// actuator-only chain); `joint` false keeps that chain. On a rule error, or a sensor effect
  /// its sensor does not have (BadSensorEffect), the system stays on the actuator-only chain.
  /// `storage` (caller-owned, outliving its use here) holds the joint table and chain. Resets to
  /// ground, off.
  FailureTableCheck configure_sensors(const SensorFailureConfig& config,
                                      JointFailureStorage& storage);
  /// Replay a recorded timeline (caller-owned storage) instead of sampling; empty = sample.
  /// Call after configure() (which returns to sampling); states index the chain in use.
  TimelineError set_replay(std::span<const FailureTimelineEntry> timeline) {
    return joint_ != nullptr ? joint_->chain.set_replay(timeline) : chain_.set_replay(timeline);
  }

  /// `rc_pulse_us`: all RC channels, index 0 = channel 1 (0 = absent). The switch is on when the
  /// configured channel exists and its pulse is above the threshold; RC loss therefore means off.
  /// tick() = decide() then inject(): the actuator injection point only (the channel point needs
  /// inject_channels() between them).
  ActuatorCommands tick(std::uint64_t now_us, std::span<const std::uint16_t> rc_pulse_us,
                        const ActuatorCommands& commanded);
  /// The same with the switch given directly (SITL scenarios set switch times).
  ActuatorCommands tick_switch(std::uint64_t now_us, bool switch_on,
                               const ActuatorCommands& commanded);

  /// Stage 1, the chain's decision: reads the switch and steps the chain when its period is due.
  /// The two stages are separate calls so that the application can time each (the budget
  /// table has the chain step and the injector as tasks of their own).
  /// Inline (with the chain's schedule check and sampled step): the 250 Hz path without calls.
  void decide(std::uint64_t now_us, std::span<const std::uint16_t> rc_pulse_us) {
    // rc_index_ = FW_AF_RC_CHAN - 1, wrapped to 2^32 - 1 for channel 0: one unsigned compare
    // tests both "configured" and "present".
    const std::size_t i = rc_index_;
    const bool on = i < rc_pulse_us.size() && rc_pulse_us[i] > config_.rc_threshold_us;
    decide_switch(now_us, on);
  }
  void decide_switch(std::uint64_t now_us, bool switch_on) {
    switch_on_ = switch_on;
    if (!actuator_chain_enabled_) {
      if (joint_ != nullptr) {
        decide_joint(now_us, switch_on && config_.enabled);
      } else {
        decide_disabled(now_us);
      }
      return;
    }
    // The transition is written into the event slot inject() will show: no copy of it there.
    // Its whole mask (components) is its actuator mask here.
    ChainTransition& t = decided_->transition;
    if (switch_on && chain_.sampling()) {
      // The 250 Hz path: a sampled step when due, never a switch-on.
      pending_ = chain_.update_sampling(now_us, t);
      if (pending_) mask_ = t.mask;
      return;
    }
    pending_ = chain_.update(now_us, switch_on, t);
    if (!pending_) return;
    mask_ = t.mask;
    // The effect stream restarts with the state stream: the stuck values, too, depend only on
    // the seed and the time since switch-on.
    if (t.kind == ChainEventKind::SwitchOn) injector_.restart();
  }
  /// Stage 2, the injector: applies the current failure mask to the actuator commands (injection
  /// point actuator; pass-through with the channel point); completes the event of this tick's
  /// decision (with the held values).
  ActuatorCommands inject(const ActuatorCommands& commanded);
  /// The channel injection point, between the rate controllers and the mixer: with FW_AF_INJECT
  /// = channel, applies the mask to roll, pitch, yaw, throttle (mask bits 0..3 in that order, the
  /// 2023 module's mapping; bit 4, flaps, has no channel here); otherwise pass-through. Call it
  /// after decide() and before inject() of the same tick.
  ControlDemand inject_channels(const ControlDemand& demand);

  /// Event of the most recent tick, if it had one (log it then; the next tick replaces it).
  const std::optional<FailureEvent>& event() const { return *event_; }

  /// The RC switch as decide() read it this tick.
  bool switch_on() const { return switch_on_; }
  /// Index into the chain in use (the joint table's when joint()).
  std::uint8_t state() const { return joint_ != nullptr ? joint_->chain.state() : chain_.state(); }
  /// The failed actuators (bit i = actuator i), whichever chain runs.
  std::uint8_t mask() const { return mask_; }
  /// Every failed component: actuators in bits 0..4, sensors in bits 5..10 (failure_component.hpp).
  ComponentMask components() const {
    return joint_ != nullptr ? joint_->chain.mask() : chain_.mask();
  }
  /// The joint chain runs (configure_sensors with FW_AF_SNS_EN = 1).
  bool joint() const { return joint_ != nullptr; }
  /// The sensor injector, following the joint chain's sensor bits (pass-through otherwise):
  /// the caller applies it to the samples between decide() and the estimator.
  SensorInjector& sensor_injector() { return sensors_; }
  const SensorInjector& sensor_injector() const { return sensors_; }
  /// The joint table in use; only while joint().
  const JointFailureTable& joint_table() const { return joint_->table; }
  const ActuatorCommands& held() const { return injector_.held(); }
  ChainCounters counters() const { return chain_.counters(); }
  const FailureTable& table() const { return table_; }
  const FailureChain& chain() const { return chain_; }
  const FailureInjector& injector() const { return injector_; }
  const FailureConfig& config() const { return config_; }

 private:
  void apply_config(const FailureConfig& config);
  /// decide_switch() of a disabled system on the actuator-only chain.
  void decide_disabled(std::uint64_t now_us);
  void decide_joint(std::uint64_t now_us, bool on);
  /// decide_joint()'s switch edges and replay (the rare part).
  void decide_joint_edge(std::uint64_t now_us, bool on);

  FailureChain chain_{table_};  // points at table_ (declared last), not read in construction
  FailureInjector injector_{};
  FailureConfig config_{};
  /// Two event slots, always holding a value: decide() writes the transition into *decided_,
  /// inject() completes it (held values, components) and shows it (event_), and the next
  /// decision goes to the other slot, so event() keeps the last tick's event until inject().
  /// No event: event_ points at kNoEvent.
  std::array<std::optional<FailureEvent>, 2> slots_{std::optional<FailureEvent>{std::in_place},
                                                    std::optional<FailureEvent>{std::in_place}};
  static constexpr std::optional<FailureEvent> kNoEvent{};
  FailureEvent* decided_ = &*slots_[0];
  std::optional<FailureEvent>* decided_slot_ = &slots_[0];  ///< the slot *decided_ is in
  std::optional<FailureEvent>* other_slot_ = &slots_[1];
  const std::optional<FailureEvent>* event_ = &kNoEvent;
  SensorInjector sensors_{};
  ComponentMask transition_components_ = 0;  ///< joint chain: the decided transition's whole mask
  std::size_t rc_index_ = 0;                 ///< config_.rc_channel - 1 (wraps for channel 0)
  /// config_.enabled on the actuator-only chain: decide()'s inline path.
  bool actuator_chain_enabled_ = false;
  /// The failed actuators, whichever chain runs: set by decide() on every transition (the
  /// chain's state changes only then), so the injector does not look it up in the table.
  std::uint8_t mask_ = 0;
  JointFailureStorage* joint_ = nullptr;  ///< the joint chain in use, else the actuator chain
  bool pending_ = false;
  bool switch_on_ = false;  ///< the switch as decide() read it
  /// Last: the table is some 10 KB, so the members the 250 Hz path uses stay within the 4 KB of
  /// a load's immediate offset from the object (no extra address arithmetic on the M7).
  FailureTable table_{};
};

}  // namespace fc
