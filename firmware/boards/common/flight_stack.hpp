// SPDX-License-Identifier: MIT
#pragma once
// The board's flight stack: the parameters, the flight application, the HIL link and the ground
// station's server and uploads, in static storage (too big for the 16 KiB stack). boot() makes it
// from PX4 v1.10's defaults and the simulator airframe's changes (the same as SITL's, and its
// estimator settings, fw::hil_estimator_config()); until the
// first state the ground station may change parameters and upload a mission, and the flight then
// starts from them (the application is re-made from the parameters if they changed, and flies the
// uploaded mission about home, the first state's fix, instead of kHilMission).
#include <optional>
#include <span>

#include "firmware/app/app_config.hpp"
#include "firmware/app/flight_app.hpp"
#include "firmware/app/param_table.hpp"
#include "firmware/hil/gcs_server.hpp"
#include "firmware/hil/hil_link.hpp"
#include "firmware/hil/hil_mission.hpp"
#include "firmware/hil/hil_params.hpp"
#include "firmware/perf/cost_reader.hpp"
#include "hal/cycle_counter.hpp"
#include "shared/params/param_store.hpp"

namespace fw {

/// What boot() made of the parameters: the overrides' result, then the configuration.
struct BootConfig {
  fc::ParamBatchResult set{};
  AppConfigResult app{};
  bool ok() const { return set.error == fc::ParamError::None && app.ok(); }
};

class FlightStack {
 public:
  /// The one stack (static storage), re-made by each boot().
  static FlightStack& instance() {
    static FlightStack s;
    return s;
  }

  /// The parameters, then, when they make a configuration, the application (its tasks counted
  /// with `cycles`, flying kHilMission), the link and the ground station's server. Nothing is made
  /// from a bad configuration.
  template <hal::CycleCounter C>
  BootConfig boot(const C& cycles) {
    BootConfig b;
    params_.emplace(kParamTable);
    b.set = params_->set_all(kHilParamOverrides);
    b.app = load_app_config(*params_);
    if (!b.ok()) return b;
    make_app(b.app.config, cycles);
    params_built_ = params_->generation();
    link_ = HilLink{};
    gcs_.emplace(missions_);
    gcs_->attach_params(&*params_);
    gcs_->set_config_check([](const fc::ParamStore& p) { return load_app_config(p).reason; });
    link_.attach_gcs(&*gcs_);
    missions_at_boot_ = missions_.generation();
    return b;
  }

  /// At the first state: re-makes the application if the ground station changed parameters since
  /// boot() (each set was checked, so they make a configuration). True if it did.
  template <hal::CycleCounter C>
  bool remake_if_params_changed(const C& cycles) {
    if (params_->generation() == params_built_) return false;
    make_app(load_app_config(*params_).config, cycles);
    return true;
  }

  bool mission_uploaded() const { return missions_.generation() != missions_at_boot_; }
  /// At the first state: the uploaded mission checked again about the real home (the first
  /// state's fix) and loaded into the application if it passes. A refused one is not replaced by
  /// kHilMission (as PX4 without a valid mission, AUTO_MISSION is not started).
  GcsMissionCheck load_uploaded_mission() {
    const std::span<const GcsMissionItem> up = missions_.active();
    GcsMissionCheck c =
        check_uploaded(up, link_.projection(), app_->config().position.mission, missions_.local());
    if (c.ok()) {
      const fc::MissionCheck loaded = app_->load_mission(missions_.local().first(up.size()));
      if (!loaded.ok()) c = {fc::mavlink::MavMissionResult::Invalid, loaded.index, loaded.error};
    }
    return c;
  }

  FlightApp& app() { return *app_; }
  HilLink& link() { return link_; }
  GcsServer& gcs() { return *gcs_; }

 private:
  FlightStack() = default;

  template <hal::CycleCounter C>
  void make_app(const AppConfig& config, const C& cycles) {
    AppConfig c = config;
    c.estimator = hil_estimator_config();  // sensor mode: the simulator's receivers
    app_.emplace(c);
    app_->set_cost_reader(bind_cost_reader(cycles));
    (void)app_->load_mission(kHilMission);  // constexpr mission, checked by tests/hil
  }

  std::optional<fc::ParamStore> params_;
  std::optional<FlightApp> app_;
  HilLink link_;
  GcsMissionStore missions_;  ///< the ground station's uploads (two slots, the local items)
  std::optional<GcsServer> gcs_;
  std::uint32_t params_built_ = 0;      ///< the parameters' generation the app was made from
  std::uint32_t missions_at_boot_ = 0;  ///< the uploads' generation at boot
};

}  // namespace fw
