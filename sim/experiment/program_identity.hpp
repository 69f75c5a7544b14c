// SPDX-License-Identifier: MIT
#pragma once
// Which build of fwsim is running, so that an experiment's flights are all flown by one build:
// resume flies again a flight recorded by another build, and merge takes flights of one build only.
#include <string>

namespace sim::experiment {

/// The running executable's GNU build ID in hex ("build-id:ab21..."), which the linker derives
/// from the linked bytes; without one, the FNV-1a 64 of the executable file ("fnv1a64:...").
/// Computed once per process.
const std::string& program_identity();

}  // namespace sim::experiment
