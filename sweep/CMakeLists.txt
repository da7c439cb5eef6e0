# hexapod-sweep: grids of simulated missions, run locally or as a Slurm job array (README.md).
#
# hexapod_sweep        the library: axes, grid, settings over the configs, the in-process
#                      mission and its metrics, plan, point results, CSV, heatmap files,
#                      Slurm script (no clock, socket, file or child process)
# hexapod_sweep_files  the sweep directory: point files, results.csv, gnuplot for the heatmap
# hexapod-sweep        the shell: flags, child processes for the points, progress line

add_library(hexapod_sweep STATIC
  axis.cpp grid.cpp settings.cpp foot_slip.cpp metrics.cpp mission.cpp
  sweep_plan.cpp point_result.cpp results_csv.cpp heatmap.cpp slurm_script.cpp)
target_include_directories(hexapod_sweep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_sweep PUBLIC hexapod_sim_lcm hexapod_true_stability hexapod_controller_lcm hexapod_command_script
  PRIVATE hexapod_log_core tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)

add_library(hexapod_sweep_files STATIC sweep_dir.cpp)
target_link_libraries(hexapod_sweep_files PUBLIC hexapod_sweep PRIVATE hexapod_log_files)

add_executable(hexapod-sweep main.cpp sweep_run.cpp local_run.cpp)
target_link_libraries(hexapod-sweep PRIVATE hexapod_sweep_files hexapod_bus hexapod_flags)
install(TARGETS hexapod-sweep COMPONENT sim)

# The physics-rate study behind sim.physics.rate (sim_ode/README.md).
add_executable(sim_rate_study bench/rate_study.cpp)
target_link_libraries(sim_rate_study PRIVATE hexapod_sweep)
target_compile_definitions(sim_rate_study PRIVATE HEXAPOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME sweep_test SOURCES test/axis_test.cpp test/grid_settings_test.cpp
    test/metrics_test.cpp test/files_test.cpp LIBS hexapod_sweep_files)
  # The command line end to end: determinism, resume after a kill, the Slurm task's row.
  hexapod_add_script_test(NAME sweep_cli_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/sweep_cli_test.sh TIMEOUT 300)
  add_dependencies(sweep_test hexapod-sweep)
  # A 4-point sweep through a single-node Slurm on localhost; skipped where Slurm cannot run.
  hexapod_add_script_test(NAME sweep_slurm_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/sweep_slurm_test.sh TIMEOUT 300)
  set_tests_properties(sweep_slurm_test PROPERTIES SKIP_RETURN_CODE 77)
endif()
