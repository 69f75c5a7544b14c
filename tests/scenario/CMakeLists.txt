# SPDX-License-Identifier: MIT
# Closed-loop SITL scenarios: the firmware's flight application flying the ODE airframe.
set(SCENARIO_LIBS sim_sitl)
fc_add_test(level_flight_test SOURCES level_flight_test.cpp LIBS ${SCENARIO_LIBS} LABELS scenario TIMEOUT 300)
fc_add_test(mission_flight_test SOURCES mission_flight_test.cpp LIBS ${SCENARIO_LIBS} LABELS scenario TIMEOUT 300)
fc_add_test(repeatability_test SOURCES repeatability_test.cpp LIBS ${SCENARIO_LIBS} LABELS scenario TIMEOUT 300)
fc_add_test(energy_test SOURCES energy_test.cpp LIBS ${SCENARIO_LIBS} LABELS scenario TIMEOUT 300)
# The Hilbert flight is 45 minutes of simulated time per controller: "slow" keeps it out of the
# sanitizer run (host-asan excludes benchmark|slow), not out of the host suite.
fc_add_test(controller_flight_test SOURCES controller_flight_test.cpp LIBS ${SCENARIO_LIBS} fc_plan
            LABELS "scenario;slow" TIMEOUT 900)
fc_add_test(failure_effect_flight_test SOURCES failure_effect_flight_test.cpp LIBS ${SCENARIO_LIBS} LABELS scenario TIMEOUT 300)
# Link-loss and state-loss failsafes in closed loop (about 12 minutes of flight, a few seconds).
fc_add_test(failsafe_flight_test SOURCES failsafe_flight_test.cpp LIBS ${SCENARIO_LIBS} LABELS scenario TIMEOUT 300)
# The estimator listening to the sensors while the rectangle mission flies on truth.
fc_add_test(estimator_shadow_test SOURCES estimator_shadow_test.cpp LIBS ${SCENARIO_LIBS} LABELS scenario TIMEOUT 300)
# NAV_LAND to touchdown (about a minute of flight).
fc_add_test(landing_flight_test SOURCES landing_flight_test.cpp LIBS ${SCENARIO_LIBS} LABELS scenario TIMEOUT 300)
# The board's PWM stage in closed loop against the direct path (two 40 s flights, about 2 s).
fc_add_test(servo_pwm_flight_test SOURCES servo_pwm_flight_test.cpp LIBS ${SCENARIO_LIBS} LABELS scenario TIMEOUT 300)
# QGC-like plans (tests/plans): load, refusal messages, and a speed-change and a DO_JUMP plan
# flown (about 5 minutes of flight together).
fc_add_test(plan_flight_test SOURCES plan_flight_test.cpp LIBS ${SCENARIO_LIBS} sim_plan
            DEFINITIONS FWFAIL_PLAN_DIR="${PROJECT_SOURCE_DIR}/tests/plans" LABELS scenario TIMEOUT 300)
# One forced sensor failure per flight on the estimator (GPS loss, pitot blocked, baro stuck, mag
# offset, gyro and accelerometer stuck and bias jump): detection within its bound, the flight goes
# on (about 8 minutes of flight, a few seconds).
fc_add_test(sensor_failure_flight_test SOURCES sensor_failure_flight_test.cpp LIBS ${SCENARIO_LIBS} LABELS scenario TIMEOUT 300)
