// SPDX-License-Identifier: MIT
#pragma once
#include "shared/control/attitude_params.hpp"
#include "shared/control/mixer_params.hpp"
#include "shared/control/position_params.hpp"
#include "shared/failsafe/failsafe_params.hpp"
#include "shared/failsafe/gps_failure_params.hpp"
#include "shared/failure/failure_params.hpp"
#include "shared/params/param_def.hpp"
#include "shared/plan/geofence_params.hpp"
#include "shared/plan/hilbert_mission.hpp"
#include "shared/rcac/rcac_params.hpp"

namespace fw {

/// Every parameter of the flight application, one table: the module tables joined.
inline constexpr auto kParamTable = fc::join_param_tables(
    fc::kAttitudeParams, fc::kAttitudeModeParams, fc::kMixerParams, fc::kPositionParams,
    fc::kFailureParams, fc::kSensorFailureParams, fc::kFailsafeParams, fc::kRcacParams,
    fc::kHilbertPlanParams, fc::kGeofenceParams, fc::kGpsFailureParams);

static_assert(fc::param_table_valid(kParamTable), "names unique across modules, defaults in range");
static_assert(kParamTable.size() <= fc::ParamStore::kCapacity, "grow ParamStore::kCapacity");

}  // namespace fw
