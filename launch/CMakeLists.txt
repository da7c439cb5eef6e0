# launch: hexapod-launch, the per-machine process supervisor, its profiles and systemd units.
add_library(hexapod_launch_core STATIC profile.cpp)
target_include_directories(hexapod_launch_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_launch_core PRIVATE tomlplusplus::tomlplusplus)
# The supervisor: child processes, restarts, ordered stop (shell code, tested with sh).
add_library(hexapod_supervisor STATIC child_process.cpp supervisor.cpp)
target_link_libraries(hexapod_supervisor PUBLIC hexapod_launch_core)

add_executable(hexapod-launch main.cpp)
target_link_libraries(hexapod-launch PRIVATE hexapod_supervisor hexapod_flags hexapod_robot)
file(GLOB HEXAPOD_PROFILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/profiles/*.toml)
hexapod_data(DESTINATION profiles COMPONENT common FILES ${HEXAPOD_PROFILES})
install(TARGETS hexapod-launch COMPONENT common)
# The robot role as a systemd service (launch/README.md), and an example of its settings.
install(FILES systemd/hexapod-robot.service systemd/hexapod-multicast.service
        DESTINATION lib/systemd/system COMPONENT robot)
hexapod_data(DESTINATION systemd COMPONENT robot FILES systemd/hexapod.env)

if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME launch_profile_test SOURCES test/profile_test.cpp LIBS hexapod_launch_core)
  target_compile_definitions(launch_profile_test PRIVATE HEXAPOD_PROFILES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/profiles")
  hexapod_add_test(NAME launch_supervisor_core_test SOURCES test/supervisor_test.cpp
                   LIBS hexapod_supervisor)
  hexapod_add_script_test(NAME launch_supervisor_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/supervisor_test.sh TIMEOUT 120)
endif()

# Twin mode: divergence between the simulated and the hardware joint states.
add_library(hexapod_twin_compare STATIC twin_compare.cpp twin_compare_lcm.cpp)
target_include_directories(hexapod_twin_compare PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_twin_compare PUBLIC hexapod_lcmtypes hexapod_robot)
add_executable(hexapod-twin-compare twin_compare_main.cpp)
target_link_libraries(hexapod-twin-compare PRIVATE hexapod_twin_compare hexapod_bus hexapod_log_files CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS hexapod-twin-compare COMPONENT robot)
if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME twin_compare_test SOURCES test/twin_compare_test.cpp LIBS hexapod_twin_compare)
endif()

# The main job's mission summary.
add_library(hexapod_mission_report STATIC mission_report.cpp mission_progress.cpp)
target_include_directories(hexapod_mission_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_mission_report PUBLIC hexapod_lcmtypes PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json)
add_executable(hexapod-mission-report mission_report_main.cpp)
target_link_libraries(hexapod-mission-report PRIVATE hexapod_mission_report hexapod_log_files hexapod_flags hexapod_bus)
install(TARGETS hexapod-mission-report COMPONENT common)
if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME mission_report_test SOURCES test/mission_report_test.cpp test/mission_progress_test.cpp LIBS hexapod_mission_report)
endif()
