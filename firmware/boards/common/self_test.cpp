// SPDX-License-Identifier: MIT
#include "firmware/boards/common/self_test.hpp"

extern "C" {
extern const fw::SelfTest __fw_self_tests_start[];
extern const fw::SelfTest __fw_self_tests_end[];
}

namespace fw {

std::uint32_t run_self_tests(SelfTestContext::Writer write) {
  std::uint32_t failed_tests = 0;
  std::uint32_t total = 0;
  std::uint32_t checks = 0;
  for (const SelfTest* test = __fw_self_tests_start; test < __fw_self_tests_end; ++test) {
    SelfTestContext t{write};
    test->run(t);
    ++total;
    checks += t.checks();
    const bool ok = t.failures() == 0U && t.checks() > 0U;  // a check that checks nothing fails
    if (!ok) ++failed_tests;
    TextBuffer<128> line;
    line << (ok ? "[ PASS ] " : "[ FAIL ] ") << test->name << " (";
    line.dec(t.checks()) << " checks)\n";
    write(line.view());
  }
  TextBuffer<128> summary;
  summary << "self-test: ";
  summary.dec(total - failed_tests) << "/";
  summary.dec(total) << " passed, ";
  summary.dec(checks) << " checks\n";
  write(summary.view());
  if (total == 0U) return 1;  // an empty run proves nothing
  return failed_tests;
}

}  // namespace fw
