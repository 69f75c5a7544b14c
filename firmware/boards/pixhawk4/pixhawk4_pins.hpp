// SPDX-License-Identifier: MIT
#pragma once
// Pixhawk 4 (FMUv5) wiring as data (PX4 v1.10 boards/px4/fmu-v5: board_config.h, timer_config.c).
// Only AUX1-8 PWM are FMU-direct; MAIN1-8 go through the IO coprocessor on UART8. IMUs sit on SPI1.
#include <array>
#include <cstddef>

#include "firmware/boards/pixhawk4/pixhawk4_clock.hpp"
#include "hal/stm32f7/aux_pwm.hpp"
#include "hal/stm32f7/gpio.hpp"
#include "hal/stm32f7/rcc.hpp"
#include "hal/stm32f7/tim.hpp"
#include "hal/stm32f7/usart.hpp"
#include "hal/stm32f7/usart_port.hpp"

namespace fw::pixhawk4 {

using hal::stm32f7::gpio::AltPin;
using hal::stm32f7::gpio::Port;

inline constexpr unsigned kIrqCount = 110;  // STM32F76x: positions 0..109
inline constexpr unsigned kUsart3Irq = 39;
inline constexpr unsigned kUart7Irq = 82;

/// UART7: NSH console (PE8 TX, PF6 RX, AF8), 57600 baud.
inline constexpr hal::stm32f7::UsartConfig kConsoleUart{hal::stm32f7::usart::kUart7,
                                                        kUart7Irq,
                                                        hal::stm32f7::rcc::APB1ENR::kAddress,
                                                        hal::stm32f7::rcc::apb1enr::UART7EN::kMask,
                                                        AltPin{{Port::E, 8}, 8},
                                                        AltPin{{Port::F, 6}, 8}};
inline constexpr std::uint32_t kConsoleBrr =
    hal::stm32f7::usart::brr<kClockTree.apb1_hz(), 57'600>();

/// USART3: TELEM2 (PD8 TX, PD9 RX, AF7; RTS/CTS PD12/PD11 unused), MAVLink at 921600 baud
/// (PX4's SER_TEL2_BAUD default).
inline constexpr hal::stm32f7::UsartConfig kTelem2Uart{hal::stm32f7::usart::kUsart3,
                                                       kUsart3Irq,
                                                       hal::stm32f7::rcc::APB1ENR::kAddress,
                                                       hal::stm32f7::rcc::apb1enr::USART3EN::kMask,
                                                       AltPin{{Port::D, 8}, 7},
                                                       AltPin{{Port::D, 9}, 7}};
inline constexpr std::uint32_t kTelem2Brr =
    hal::stm32f7::usart::brr<kClockTree.apb1_hz(), 921'600>();

static_assert(hal::stm32f7::gpio::valid(kConsoleUart.tx) &&
              hal::stm32f7::gpio::valid(kConsoleUart.rx));
static_assert(hal::stm32f7::gpio::valid(kTelem2Uart.tx) &&
              hal::stm32f7::gpio::valid(kTelem2Uart.rx));

inline constexpr std::array<hal::stm32f7::PwmTimer, 3> kPwmTimers{{
    {hal::stm32f7::tim::kTim1, kClockTree.apb2_timer_hz(), hal::stm32f7::rcc::APB2ENR::kAddress,
     hal::stm32f7::rcc::apb2enr::TIM1EN::kMask, true, 4},
    {hal::stm32f7::tim::kTim4, kClockTree.apb1_timer_hz(), hal::stm32f7::rcc::APB1ENR::kAddress,
     hal::stm32f7::rcc::apb1enr::TIM4EN::kMask, false, 4},
    {hal::stm32f7::tim::kTim12, kClockTree.apb1_timer_hz(), hal::stm32f7::rcc::APB1ENR::kAddress,
     hal::stm32f7::rcc::apb1enr::TIM12EN::kMask, false, 2},
}};

/// The FMU-direct AUX PWM outputs of the FMUv5: AUX1-8.
inline constexpr std::size_t kAuxOutputCount = 8;

/// AUX1..AUX8 = FMU1..FMU8: TIM1 CH4/CH3/CH2/CH1 (AF1), TIM4 CH2/CH3 (AF2), TIM12 CH1/CH2 (AF9).
inline constexpr std::array<hal::stm32f7::PwmChannel, kAuxOutputCount> kAuxChannels{{
    {0, 4, AltPin{{Port::E, 14}, 1}},
    {0, 3, AltPin{{Port::A, 10}, 1}},
    {0, 2, AltPin{{Port::E, 11}, 1}},
    {0, 1, AltPin{{Port::E, 9}, 1}},
    {1, 2, AltPin{{Port::D, 13}, 2}},
    {1, 3, AltPin{{Port::D, 14}, 2}},
    {2, 1, AltPin{{Port::H, 6}, 9}},
    {2, 2, AltPin{{Port::H, 9}, 9}},
}};
static_assert(hal::stm32f7::pwm_table_valid(kPwmTimers, kAuxChannels));

/// AUX PWM at boot: PWM_AUX_RATE's default (50 Hz) and the lowest pulse (no ESC spins up) until the
/// application writes its disarmed values.
inline constexpr std::uint32_t kPwmRateHz = 50;
inline constexpr std::uint16_t kPwmBootUs = hal::stm32f7::AuxPwm::kMinUs;

}  // namespace fw::pixhawk4
