// SPDX-License-Identifier: MIT
// On target: RCAC float equivalence. The float channel the firmware flies and a double
// channel, fed the same excited data on the Cortex-M7 (its FPU: single in hardware, double in
// the FPv5-D16 unit), stay together: after 10 s at 250 Hz the gains agree to 1e-3 relative and
// every output to 1e-3 of full scale (u_max = 1). The host's rcac_equivalence_test shows both
// match the batch least-squares minimiser; this shows the target's float arithmetic does not drift.
#include <cmath>
#include <cstdint>

#include "firmware/boards/common/self_test.hpp"
#include "shared/rcac/rcac_channel.hpp"

namespace {

/// xorshift32 mapped to [-1, 1): deterministic excitation without a library generator.
struct Excitation {
  std::uint32_t s = 0x1234'5678U;
  float next() {
    s ^= s << 13U;
    s ^= s >> 17U;
    s ^= s << 5U;
    return static_cast<float>(s >> 8U) * (2.0F / 16777216.0F) - 1.0F;
  }
};

}  // namespace

FW_SELF_TEST(rcac_float_matches_double_on_target) {
  static fc::RcacChannel<float> f;  // static: off the 16 KiB stack
  static fc::RcacChannel<double> d;
  f.reinitialise();
  d.reinitialise();
  Excitation x;
  constexpr float kDt = 0.004F;
  float worst_u = 0.0F;
  bool finite = true;
  for (int k = 0; k < 2500; ++k) {
    const float e = 0.2F * x.next();
    const float r = 0.5F * x.next();
    const float uf = f.step(e, r, kDt, true);
    const double ud =
        d.step(static_cast<double>(e), static_cast<double>(r), static_cast<double>(kDt), true);
    finite = finite && std::isfinite(uf) && std::isfinite(ud);
    worst_u = std::fmax(worst_u, std::fabs(uf - static_cast<float>(ud)));
  }
  double num = 0.0;
  double den = 0.0;
  for (int i = 0; i < 4; ++i) {
    const double diff = static_cast<double>(f.rho()(i)) - d.rho()(i);
    num += diff * diff;
    den += d.rho()(i) * d.rho()(i);
  }
  t.check(finite, "outputs finite");
  t.check(den > 1e-6, "the gains moved away from zero (the data excites the channel)");
  t.check(num <= 1e-6 * den, "float gains within 1e-3 relative of double");
  t.check(worst_u <= 1e-3F, "float output within 1e-3 of double at every step");
}
