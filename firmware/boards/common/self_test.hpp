// SPDX-License-Identifier: MIT
#pragma once
#include <cmath>
#include <cstdint>
#include <string_view>

#include "firmware/text/text_buffer.hpp"

/// Target-side unit checks, run by the self-test image in QEMU (exit status 0 = all passed).
///
/// Adding a check is one registration in a source file of firmware/boards/selftest/ (every file
/// there is in the self-test image):
///
///     FW_SELF_TEST(param_store_rejects_out_of_range) {
///       t.check(store.set("FW_RR_P", 5.0F) == fc::ParamError::OutOfRange, "FW_RR_P=5 rejected");
///     }
///
/// The registration is a constant in the .fw_self_tests section: no constructor, no heap.
namespace fw {

class SelfTestContext {
 public:
  using Writer = void (*)(std::string_view);
  explicit SelfTestContext(Writer w) : write_(w) {}

  /// Records a failed expectation (and keeps going, so one run shows every failure).
  bool check(bool ok, std::string_view what) {
    ++checks_;
    if (!ok) fail(what);
    return ok;
  }
  /// |actual - expected| <= tolerance, and both finite.
  bool check_near(float actual, float expected, float tolerance, std::string_view what) {
    ++checks_;
    const bool ok = std::isfinite(actual) && std::isfinite(expected) &&
                    std::fabs(actual - expected) <= tolerance;
    if (!ok) {
      TextBuffer<160> line;
      line << "    " << what << ": got ";
      line.sdec(static_cast<std::int64_t>(actual * 1e6F)) << "e-6, expected ";
      line.sdec(static_cast<std::int64_t>(expected * 1e6F)) << "e-6\n";
      fail_line(line.view());
    }
    return ok;
  }
  std::uint32_t failures() const { return failures_; }
  std::uint32_t checks() const { return checks_; }
  void write(std::string_view s) const { write_(s); }

 private:
  void fail(std::string_view what) {
    TextBuffer<160> line;
    line << "    failed: " << what << "\n";
    fail_line(line.view());
  }
  void fail_line(std::string_view line) {
    ++failures_;
    write_(line);
  }
  Writer write_;
  std::uint32_t failures_ = 0;
  std::uint32_t checks_ = 0;
};

struct SelfTest {
  const char* name;
  void (*run)(SelfTestContext&);
};

/// Runs every registered check, prints one line per check and a summary; returns the number of
/// checks that failed.
std::uint32_t run_self_tests(SelfTestContext::Writer write);

}  // namespace fw

#define FW_SELF_TEST(ident)                                                                  \
  static void fw_self_test_##ident(::fw::SelfTestContext& t);                                \
  [[gnu::used,                                                                               \
    gnu::section(".fw_self_tests")]] static const ::fw::SelfTest fw_self_test_entry_##ident{ \
      #ident, &fw_self_test_##ident};                                                        \
  static void fw_self_test_##ident([[maybe_unused]] ::fw::SelfTestContext& t)
