# SPDX-License-Identifier: MIT
# STM32F765 backend (Pixhawk 4): registers from RM0410 as typed constants, clock tree, GPIO, USART
# with interrupt ring buffers, AUX PWM on TIM1/TIM4/TIM12, IWDG, SysTick, DWT cycle counter.
add_library(hal_stm32f7 STATIC aux_pwm.cpp gpio.cpp system_clock.cpp)
target_link_libraries(hal_stm32f7 PUBLIC hal_interface PRIVATE fc_warnings)
