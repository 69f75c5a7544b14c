# SPDX-License-Identifier: MIT
# The stochastic compound failure model (Markov chain) and the actuator failure injector.
# Decision code (chain, table, PRNG, injector, system) is integer-only; the float files are
# failure_config.cpp (parameters to integers) and failure_effect_output.cpp (a drawn stuck position
# to a command, the loss-of-effectiveness multiply).
set(FC_FAILURE_DECISION_SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/failure_table.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/failure_chain.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/joint_failure_table.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/failure_injector.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/failure_system.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sensor_failure_injector.cpp)

add_library(fc_failure STATIC ${FC_FAILURE_DECISION_SOURCES} failure_config.cpp
                              failure_effect_output.cpp sensor_effect_output.cpp)
target_link_libraries(fc_failure PUBLIC fc_core fc_params PRIVATE fc_warnings)

set(FC_FAILURE_TESTDATA ${CMAKE_CURRENT_SOURCE_DIR}/testdata)
fc_add_test(xoshiro128ss_test SOURCES xoshiro128ss_test.cpp LIBS fc_failure)
fc_add_test(failure_table_test SOURCES failure_table_test.cpp LIBS fc_failure)
fc_add_test(failure_chain_test SOURCES failure_chain_test.cpp LIBS fc_failure
            DEFINITIONS FC_FAILURE_TESTDATA="${FC_FAILURE_TESTDATA}")
fc_add_test(joint_failure_table_test SOURCES joint_failure_table_test.cpp LIBS fc_failure
            DEFINITIONS FC_FAILURE_TESTDATA="${FC_FAILURE_TESTDATA}")
fc_add_test(sensor_failure_injector_test SOURCES sensor_failure_injector_test.cpp LIBS fc_failure)
fc_add_test(failure_injector_test SOURCES failure_injector_test.cpp LIBS fc_failure)
fc_add_test(failure_system_test SOURCES failure_system_test.cpp LIBS fc_failure)
fc_add_test(failure_config_test SOURCES failure_config_test.cpp LIBS fc_failure)
fc_add_test(failure_profile_test SOURCES failure_profile_test.cpp LIBS fc_failure)

# Cortex-M3 proof (no FPU, soft-float ABI): the decision sources compiled for an M3 must reference
# no float or double helper (__aeabi_f*, __aeabi_d*, ...). Our options come after the global
# Cortex-M7 flags, so the last -mcpu / -mfloat-abi / -mfpu win.
if(NOT FC_HOST)
  add_library(fc_failure_m3_proof OBJECT ${FC_FAILURE_DECISION_SOURCES})
  target_link_libraries(fc_failure_m3_proof PRIVATE fc_core fc_params fc_warnings)
  target_compile_options(fc_failure_m3_proof PRIVATE -mcpu=cortex-m3 -mthumb -mfloat-abi=soft
                                                     -mfpu=auto)
  if(FC_BUILD_TESTS)
    find_program(FC_ARM_NM arm-none-eabi-nm REQUIRED)
    # The decisions the proof must cover (defined in its objects): the actuator chain and
    # injector, and the joint chain's decision with the sensor injector's (its onsets and draws,
    # the stuck captures and the choice of effect; the effects' float arithmetic is in
    # sensor_effect_output.cpp). The chains' schedule check and sampled step are inline: they
    # are compiled here inside FailureSystem::tick and decide_joint, and the injector's apply()
    # inside FailureSystem::inject (its onsets and draws ahead are the two functions named).
    set(fc_failure_m3_required
        "fc::FailureSystem::tick"
        "fc::FailureSystem::inject"
        "fc::FailureInjector::capture"
        "fc::FailureInjector::draw_ahead"
        "fc::BasicFailureChain<fc::FailureTable>::update_edge"
        "fc::FailureTable::build_default"
        "fc::FailureSystem::decide_joint"
        "fc::BasicFailureChain<fc::JointFailureTable>::update_edge"
        "fc::JointFailureTable::build"
        "fc::SensorInjector::update"
        "fc::SensorInjector::gps_failed"
        "fc::SensorInjector::scalar"
        "fc::SensorInjector::vector")
    add_test(NAME failure_no_float_m3
             COMMAND ${CMAKE_COMMAND} -DNM=${FC_ARM_NM}
                     "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:fc_failure_m3_proof>,;>"
                     "-DREQUIRED=${fc_failure_m3_required}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_float.cmake)
    # The coverage check must be able to fail: a decision function the objects do not define.
    add_test(NAME failure_no_float_m3_coverage_canary
             COMMAND ${CMAKE_COMMAND} -DNM=${FC_ARM_NM}
                     "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:fc_failure_m3_proof>,;>"
                     "-DREQUIRED=fc::SensorInjector::no_such_decision"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_float.cmake)
    set_tests_properties(failure_no_float_m3_coverage_canary PROPERTIES WILL_FAIL ON
                                                                        LABELS "unit;budget")
    set_tests_properties(failure_no_float_m3 PROPERTIES LABELS "unit;budget")
    # The checker itself must be able to fail: a canary with float arithmetic has to be caught.
    add_library(fc_failure_m3_canary OBJECT no_float_canary.cpp)
    target_link_libraries(fc_failure_m3_canary PRIVATE fc_warnings)
    target_compile_options(fc_failure_m3_canary PRIVATE -mcpu=cortex-m3 -mthumb -mfloat-abi=soft
                                                        -mfpu=auto)
    add_test(NAME failure_no_float_m3_canary
             COMMAND ${CMAKE_COMMAND} -DNM=${FC_ARM_NM}
                     "-DOBJECTS=$<JOIN:$<TARGET_OBJECTS:fc_failure_m3_canary>,;>"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/check_no_float.cmake)
    set_tests_properties(failure_no_float_m3_canary PROPERTIES WILL_FAIL ON LABELS "unit;budget")
  endif()
endif()
