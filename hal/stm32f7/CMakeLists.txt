# SPDX-License-Identifier: MIT
# STM32F765 backend (Pixhawk 4): registers from RM0410 as typed constants, the clock-tree driver
# (the board declares its tree), GPIO, USART with interrupt ring buffers, AUX PWM on
# TIM1/TIM4/TIM12, IWDG, SysTick clock.
fc_add_test(ring_buffer_test SOURCES ring_buffer_test.cpp LIBS hal_interface)
if(FC_HOST)
  return()
endif()
# Declared in every Arm build, built only when a board links it.
add_library(hal_stm32f7 STATIC EXCLUDE_FROM_ALL aux_pwm.cpp gpio.cpp)
target_link_libraries(hal_stm32f7 PUBLIC hal_cortex_m7 PRIVATE fc_warnings)
