// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

namespace fc {

/// The first 50 states (one per step) of the default chain (max order 3, p_loop 0.3, p_ground 0.4)
/// for FW_AF_SEED = 42: the same numbers as testdata/golden_seed42_default.csv (the host test
/// checks both agree), for target builds that must show they draw the same sequence.
inline constexpr std::uint32_t kGoldenSeed = 42;
inline constexpr std::array<std::uint8_t, 50> kGoldenStates{
    1,  10, 0, 2, 2,  2,  2, 2, 9, 9, 9, 0, 4,  4, 0, 1, 1, 0, 3, 0, 0, 0, 1, 10, 14,
    14, 12, 5, 5, 13, 16, 8, 4, 0, 0, 0, 3, 12, 0, 4, 4, 8, 0, 4, 4, 4, 0, 0, 0,  4,
};

}  // namespace fc
