# SPDX-License-Identifier: MIT
# Link-loss and state-loss failsafes (PX4 v1.10 commander rules): pure decisions in integer time.
add_library(fc_failsafe STATIC failsafe.cpp failsafe_config.cpp auto_recovery.cpp
                               stuck_value_monitor.cpp airspeed_monitor.cpp
                               gate_rejection_monitor.cpp baro_drift_monitor.cpp
                               gps_failure_params.cpp
                               stale_sample_monitor.cpp bias_shift_monitor.cpp sensor_voter.cpp)
target_link_libraries(fc_failsafe PUBLIC fc_core fc_params PRIVATE fc_warnings)

fc_add_test(failsafe_test SOURCES failsafe_test.cpp LIBS fc_failsafe)
fc_add_test(failsafe_config_test SOURCES failsafe_config_test.cpp LIBS fc_failsafe)
fc_add_test(loss_monitor_test SOURCES loss_monitor_test.cpp LIBS fc_failsafe)
fc_add_test(auto_recovery_test SOURCES auto_recovery_test.cpp LIBS fc_failsafe)
fc_add_test(stuck_value_monitor_test SOURCES stuck_value_monitor_test.cpp LIBS fc_failsafe)
fc_add_test(airspeed_monitor_test SOURCES airspeed_monitor_test.cpp LIBS fc_failsafe)
fc_add_test(gate_rejection_monitor_test SOURCES gate_rejection_monitor_test.cpp LIBS fc_failsafe)
fc_add_test(baro_drift_monitor_test SOURCES baro_drift_monitor_test.cpp LIBS fc_failsafe)
fc_add_test(gps_failure_params_test SOURCES gps_failure_params_test.cpp LIBS fc_failsafe)
fc_add_test(stale_sample_monitor_test SOURCES stale_sample_monitor_test.cpp LIBS fc_failsafe)
fc_add_test(bias_shift_monitor_test SOURCES bias_shift_monitor_test.cpp LIBS fc_failsafe)
fc_add_test(sensor_voter_test SOURCES sensor_voter_test.cpp LIBS fc_failsafe)
