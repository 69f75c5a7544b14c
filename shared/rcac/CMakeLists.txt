# SPDX-License-Identifier: MIT
# Retrospective Cost Adaptive Control: header-only channel template, float attitude augmentation,
# parameter table and loader.
add_library(fc_rcac STATIC rcac_attitude_augmentation.cpp rcac_config_loader.cpp)
target_link_libraries(fc_rcac PUBLIC fc_core fc_params PRIVATE fc_warnings)

foreach(t rcac_channel_test rcac_equivalence_test rcac_adaptation_test rcac_params_test
          rcac_attitude_augmentation_test)
  fc_add_test(${t} SOURCES ${t}.cpp LIBS fc_rcac)
endforeach()
# 10^6 float steps: runs in the normal host preset; excluded from host-asan by its label.
fc_add_test(rcac_long_run_test SOURCES rcac_long_run_test.cpp LIBS fc_rcac TIMEOUT 300 LABELS slow)
