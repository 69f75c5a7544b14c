// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>

/// Typed memory-mapped registers, the one register-access style of the HAL. A register is a type
/// (Reg32: its address is a template argument) or, for a peripheral instance chosen at run time, a
/// value with the same operations (Reg32At). A field is a type (offset and width), so a wrong
/// width or an out-of-range constant is a compile error, and the generated code is a single load
/// or store.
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

/// A 32-bit register at an address known at run time: one instance of a peripheral chosen from a
/// board table (a GPIO port, a timer, a UART). The same operations as Reg32, which is this with
/// the address fixed at compile time; the one place a register address becomes a reference.
class Reg32At {
 public:
  constexpr explicit Reg32At(std::uintptr_t address) : address_(address) {}

  volatile std::uint32_t& ref() const {
    return *reinterpret_cast<volatile std::uint32_t*>(address_);
  }
  std::uint32_t read() const { return ref(); }
  void write(std::uint32_t v) const { ref() = v; }
  void set_bits(std::uint32_t mask) const { ref() = ref() | mask; }
  void clear_bits(std::uint32_t mask) const { ref() = ref() & ~mask; }
  /// Read-modify-write: the bits of `mask` become those of `bits`.
  void modify(std::uint32_t mask, std::uint32_t bits) const { ref() = (ref() & ~mask) | bits; }

  template <class F>
  std::uint32_t get() const {
    return F::extract(read());
  }
  template <class F>
  bool test() const {
    return (read() & F::kMask) != 0U;
  }
  /// Read-modify-write of one field.
  template <class F>
  void put(std::uint32_t v) const {
    modify(F::kMask, F::place(v));
  }

 private:
  std::uintptr_t address_;
};

/// Register `offset` of the peripheral instance at `base`.
constexpr Reg32At reg_at(std::uintptr_t base, std::uintptr_t offset) {
  return Reg32At{base + offset};
}

template <std::uintptr_t Address>
struct Reg32 {
  static_assert(Address % 4 == 0, "32-bit registers are word aligned");
  static constexpr std::uintptr_t kAddress = Address;
  static constexpr Reg32At at() { return Reg32At{Address}; }
  static volatile std::uint32_t& ref() { return at().ref(); }
  static std::uint32_t read() { return at().read(); }
  static void write(std::uint32_t v) { at().write(v); }
  static void set_bits(std::uint32_t mask) { at().set_bits(mask); }
  static void clear_bits(std::uint32_t mask) { at().clear_bits(mask); }

  template <class F>
  static std::uint32_t get() {
    return at().get<F>();
  }
  template <class F>
  static bool test() {
    return at().test<F>();
  }
  template <class F>
  static void put(std::uint32_t v) {
    at().put<F>(v);
  }
};

/// Byte-wide register at a run-time address (NVIC priorities, CMSDK registers accessed as bytes).
class Reg8At {
 public:
  constexpr explicit Reg8At(std::uintptr_t address) : address_(address) {}
  volatile std::uint8_t& ref() const { return *reinterpret_cast<volatile std::uint8_t*>(address_); }
  std::uint8_t read() const { return ref(); }
  void write(std::uint8_t v) const { ref() = v; }

 private:
  std::uintptr_t address_;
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
