# SPDX-License-Identifier: MIT
# sim_experiment: the ensemble (design and design file, worker processes, per-flight logs, results
# and their integrity records, metrics, paired statistics, summary, report) behind `fwsim experiment`
# and `fwsim merge`.
find_package(tomlplusplus REQUIRED)
add_library(sim_experiment STATIC controller_spec.cpp experiment_design.cpp design_file.cpp failure_profile_adapter.cpp
                                  flight_result.cpp flight_runner.cpp track_metrics.cpp paired_statistics.cpp
                                  progress_bar.cpp ensemble_runner.cpp flight_integrity.cpp program_identity.cpp experiment_summary.cpp experiment_plan.cpp
                                  experiment_report.cpp experiment_output.cpp)
target_include_directories(sim_experiment PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sim_experiment PUBLIC sim_sitl sim_failure sim_dtw sim_plan sim_report sim_cli_params fc_plan fc_ulog fw_app
                                            nlohmann_json::nlohmann_json fmt::fmt PRIVATE tomlplusplus::tomlplusplus sim_io fc_warnings)

# ver_sw of the flight logs: the project's version (a git hash would change the logs' bytes with
# every commit and go stale between configures).
set_source_files_properties(flight_runner.cpp PROPERTIES COMPILE_DEFINITIONS FWFAIL_VERSION="${PROJECT_VERSION}")

target_sources(fwsim PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/experiment_command.cpp ${CMAKE_CURRENT_SOURCE_DIR}/merge_command.cpp)
target_link_libraries(fwsim PRIVATE sim_experiment)

fc_add_test(paired_statistics_test SOURCES paired_statistics_test.cpp LIBS sim_experiment)
fc_add_test(track_metrics_test SOURCES track_metrics_test.cpp LIBS sim_experiment)
fc_add_test(design_file_test SOURCES design_file_test.cpp LIBS sim_experiment)
fc_add_test(flight_result_test SOURCES flight_result_test.cpp LIBS sim_experiment)
fc_add_test(flight_integrity_test SOURCES flight_integrity_test.cpp LIBS sim_experiment)
fc_add_test(experiment_design_test SOURCES experiment_design_test.cpp LIBS sim_experiment)
fc_add_test(experiment_summary_test SOURCES experiment_summary_test.cpp LIBS sim_experiment)
