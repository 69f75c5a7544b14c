# SPDX-License-Identifier: MIT
# sim_experiment: the ensemble (design, worker processes, per-flight logs and results, summary,
# report) behind `fwsim experiment` and `fwsim merge`.
add_library(sim_experiment STATIC controller_spec.cpp experiment_design.cpp flight_result.cpp flight_runner.cpp
                                  progress_bar.cpp ensemble_runner.cpp flight_integrity.cpp experiment_summary.cpp experiment_plan.cpp
                                  experiment_report.cpp experiment_output.cpp)
target_include_directories(sim_experiment PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_experiment PUBLIC sim_sitl sim_dtw sim_plan sim_report fc_plan fc_ulog fw_app
                                            nlohmann_json::nlohmann_json fmt::fmt PRIVATE sim_io fc_warnings)

target_sources(fwsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/experiment_command.cpp ${CMAKE_CURRENT_SOURCE_DIR}/merge_command.cpp)
target_link_libraries(fwsim PRIVATE sim_experiment)
