// SPDX-License-Identifier: MIT
#pragma once
#include <array>

#include "shared/params/param_store.hpp"

namespace fw {

/// Parameter changes for the simulator's airframe (sim/airframes/px4_v1.10_plane.json), applied
/// over the PX4 v1.10 defaults by the HIL images: catapult launch detection on, and this airframe's
/// cruise throttle at FW_AIRSPD_TRIM. SITL applies the same table
/// (sim::sitl::sitl_param_overrides()), so HIL and SITL fly the same application.
inline constexpr std::array<fc::ParamAssignment, 2> kHilParamOverrides{{
    {"LAUN_ALL_ON", 1.0F},
    {"FW_THR_CRUISE", 0.27F},
}};

}  // namespace fw
