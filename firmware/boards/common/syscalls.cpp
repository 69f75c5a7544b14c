// SPDX-License-Identifier: MIT
// The few newlib-nano system calls a bare-metal image can reach. There is no heap: _sbrk refuses
// every request and counts it, so a hidden allocation shows up in the counters (and the self-test
// checks that the count is zero) instead of quietly growing into the stack.
#include <sys/stat.h>

#include <cerrno>
#include <cstdint>

#include "firmware/boards/common/syscalls.hpp"

namespace {
volatile std::uint32_t g_heap_requests = 0;  // written from library code paths only
}

namespace fw {
std::uint32_t heap_requests() {
  return g_heap_requests;
}
}  // namespace fw

extern "C" {

void* _sbrk(std::ptrdiff_t /*increment*/) {
  g_heap_requests = g_heap_requests + 1U;
  errno = ENOMEM;
  return reinterpret_cast<void*>(-1);
}

void _exit(int status) {
  fw_board_exit(status);
}

[[noreturn]] void abort() {
  fw_board_exit(134);
}  // 128 + SIGABRT, as a shell would report

int _kill(int /*pid*/, int /*sig*/) {
  errno = EINVAL;
  return -1;
}
int _getpid() {
  return 1;
}
int _write(int /*fd*/, const char* /*buf*/, int /*len*/) {
  errno = ENOSYS;
  return -1;
}
int _read(int /*fd*/, char* /*buf*/, int /*len*/) {
  errno = ENOSYS;
  return -1;
}
int _close(int /*fd*/) {
  return -1;
}
int _lseek(int /*fd*/, int /*off*/, int /*whence*/) {
  return -1;
}
int _isatty(int /*fd*/) {
  return 0;
}
int _fstat(int /*fd*/, struct stat* st) {
  st->st_mode = S_IFCHR;
  return 0;
}
// Static destructors never run (main never returns on hardware): registering them would only
// cost RAM.
int atexit(void (* /*fn*/)()) {
  return 0;
}
void __cxa_pure_virtual() {
  fw_board_exit(135);
}
void* __dso_handle = nullptr;

}  // extern "C"
