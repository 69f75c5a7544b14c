// SPDX-License-Identifier: MIT
#pragma once

namespace fw {
/// The image's entry after start-up (C++ forbids taking main's address). Each image defines it
/// once: the flight image in <board>/main.cpp, the self-test image in qemu-m7/selftest_main.cpp.
int app_main();
}  // namespace fw
