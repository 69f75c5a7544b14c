// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

/// Typed memory-mapped registers. A register is a type (its address is a template argument), a
/// field is a type (offset and width), so a wrong width or an out-of-range constant is a compile
/// error, and the generated code is a single load or store.
namespace hal::mmio {

template <unsigned Offset, unsigned Width>
struct Field {
  static_assert(Width >= 1 && Width <= 32, "field width must be 1..32 bits");
  static_assert(Offset + Width <= 32, "field must fit in a 32-bit register");
  static constexpr unsigned kOffset = Offset;
  static constexpr unsigned kWidth = Width;
  static constexpr std::uint32_t kMax = Width == 32 ? 0xFFFF'FFFFU : ((1U << Width) - 1U);
  static constexpr std::uint32_t kMask = kMax << Offset;

  /// Field value placed in position; the constant is checked at compile time.
  template <std::uint32_t V>
  static constexpr std::uint32_t value() {
    static_assert(V <= kMax, "value does not fit in the field");
    return V << Offset;
  }
  /// Run-time value, truncated to the field (callers validate before).
  static constexpr std::uint32_t place(std::uint32_t v) { return (v << Offset) & kMask; }
  static constexpr std::uint32_t extract(std::uint32_t reg) { return (reg & kMask) >> Offset; }
};

template <unsigned B>
using Bit = Field<B, 1>;

static_assert(Field<4, 4>::kMask == 0xF0U && Field<4, 4>::value<0xA>() == 0xA0U);
static_assert(Field<0, 32>::kMask == 0xFFFF'FFFFU && Bit<31>::kMask == 0x8000'0000U);
static_assert(Field<6, 9>::extract(216U << 6) == 216U);

template <std::uintptr_t Address>
struct Reg32 {
  static_assert(Address % 4 == 0, "32-bit registers are word aligned");
  static constexpr std::uintptr_t kAddress = Address;

  static volatile std::uint32_t& ref() {
    return *reinterpret_cast<volatile std::uint32_t*>(Address);
  }
  static std::uint32_t read() { return ref(); }
  static void write(std::uint32_t v) { ref() = v; }
  static void set_bits(std::uint32_t mask) { ref() = ref() | mask; }
  static void clear_bits(std::uint32_t mask) { ref() = ref() & ~mask; }

  template <class F>
  static std::uint32_t get() {
    return F::extract(read());
  }
  template <class F>
  static bool test() {
    return (read() & F::kMask) != 0U;
  }
  /// Read-modify-write of one field.
  template <class F>
  static void put(std::uint32_t v) {
    ref() = (ref() & ~F::kMask) | F::place(v);
  }
};

/// Byte-wide register (NVIC priorities, CMSDK registers accessed as bytes).
template <std::uintptr_t Address>
struct Reg8 {
  static volatile std::uint8_t& ref() { return *reinterpret_cast<volatile std::uint8_t*>(Address); }
  static std::uint8_t read() { return ref(); }
  static void write(std::uint8_t v) { ref() = v; }
};

/// Busy-waits until `done()` or `max_polls` polls; false on timeout (callers count it).
template <class Pred>
bool wait_for(Pred done, std::uint32_t max_polls) {
  for (std::uint32_t i = 0; i < max_polls; ++i) {
    if (done()) return true;
  }
  return done();
}

}  // namespace hal::mmio
