// SPDX-License-Identifier: MIT
#pragma once
#include <array>
#include <cstdint>

#include "shared/failure/split_mix64.hpp"

namespace fc {

/// xoshiro128** 1.1 (Blackman & Vigna 2018): 32-bit output, 128-bit state, 32-bit operations only,
/// so the Cortex-M7 and the host produce the same bits. Exact algorithm (s = state words, mod
/// 2^32):
///   result = rotl(s1 * 5, 7) * 9
///   t = s1 << 9
///   s2 ^= s0; s3 ^= s1; s1 ^= s2; s0 ^= s3; s2 ^= t; s3 = rotl(s3, 11)
///   return result
/// Seeding (ours): a 32-bit seed is widened to 64 bits (the stream number in the high word) and
/// expanded by SplitMix64; its first output
/// a gives s0 = low32(a), s1 = high32(a), its second b gives s2 = low32(b), s3 = high32(b).
/// Two consecutive SplitMix64 outputs are never both zero, so the state is never all-zero.
class Xoshiro128ss {
 public:
  constexpr explicit Xoshiro128ss(std::uint32_t seed = 0) { reseed(seed); }

  /// Raw state, for reference-vector tests. An all-zero state is a fixed point: do not pass one.
  constexpr explicit Xoshiro128ss(const std::array<std::uint32_t, 4>& state) : s_(state) {}

  /// `stream` selects an independent sequence for the same seed: SplitMix64 starts from
  /// seed + stream * 2^32 (stream 0 is the chain's state stream, 1 the injector's effect stream).
  constexpr void reseed(std::uint32_t seed, std::uint32_t stream = 0) {
    SplitMix64 sm(std::uint64_t{seed} | (std::uint64_t{stream} << 32U));
    const std::uint64_t a = sm.next();
    const std::uint64_t b = sm.next();
    s_ = {static_cast<std::uint32_t>(a), static_cast<std::uint32_t>(a >> 32U),
          static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(b >> 32U)};
  }

  constexpr std::uint32_t next() {
    const std::uint32_t result = rotl(s_[1] * 5U, 7U) * 9U;
    const std::uint32_t t = s_[1] << 9U;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 11U);
    return result;
  }

  constexpr const std::array<std::uint32_t, 4>& state() const { return s_; }

 private:
  static constexpr std::uint32_t rotl(std::uint32_t x, unsigned k) {
    return (x << k) | (x >> (32U - k));
  }

  std::array<std::uint32_t, 4> s_{};
};

}  // namespace fc
