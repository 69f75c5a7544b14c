// SPDX-License-Identifier: MIT
#pragma once

namespace sim {

/// A horizontal position in the local frame of home, m (x north, y east).
struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

}  // namespace sim
