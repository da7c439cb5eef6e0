# gait_controller: the paper's kinematics, body manipulation and gaits as a pure library
# (hexapod_gait_core), the Controller every consumer uses, and the processes and tools built
# on it. See README.md.
add_library(hexapod_gait_core SHARED gait_table.cpp body_motion.cpp diff_ik.cpp gait_core_config.cpp
  gait_core.cpp gait_sequences.cpp touchdown.cpp footing.cpp failed_legs.cpp static_stability.cpp
  controller_config.cpp input_guard.cpp leg_monitor.cpp body_levelling.cpp contact_estimator.cpp controller.cpp)
target_include_directories(hexapod_gait_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_gait_core PUBLIC hexapod_robot Eigen3::Eigen)
install(TARGETS hexapod_gait_core LIBRARY DESTINATION ${HEXAPOD_INSTALL_LIBDIR} COMPONENT common)

# The translator between the controller's structs and the bus messages.
add_library(hexapod_controller_lcm STATIC controller_lcm.cpp)
target_link_libraries(hexapod_controller_lcm PUBLIC hexapod_gait_core hexapod_lcmtypes)

if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME gait_table_test SOURCES test/gait_table_test.cpp LIBS hexapod_gait_core)
  hexapod_add_test(NAME body_motion_test SOURCES test/body_motion_test.cpp LIBS hexapod_gait_core)
  hexapod_add_test(NAME diff_ik_test SOURCES test/diff_ik_test.cpp LIBS hexapod_gait_core)
  hexapod_add_test(NAME gait_core_test SOURCES test/gait_core_test.cpp LIBS hexapod_gait_core)
  hexapod_add_test(NAME footing_test SOURCES test/footing_test.cpp LIBS hexapod_gait_core)
  hexapod_add_test(NAME static_stability_test SOURCES test/static_stability_test.cpp
                   LIBS hexapod_gait_core)
  hexapod_add_test(NAME leg_monitor_test SOURCES test/leg_monitor_test.cpp LIBS hexapod_gait_core)
  hexapod_add_test(NAME body_levelling_test SOURCES test/body_levelling_test.cpp LIBS hexapod_gait_core)
  hexapod_add_test(NAME five_legs_test SOURCES test/five_legs_test.cpp LIBS hexapod_gait_core)
  hexapod_add_test(NAME controller_test SOURCES test/controller_test.cpp LIBS hexapod_controller_lcm)
endif()

# The controller's settings as flags, for every program that runs it.
add_library(hexapod_controller_flags STATIC controller_flags.cpp)
target_link_libraries(hexapod_controller_flags PUBLIC hexapod_controller_lcm hexapod_flags)

# Runs the Controller over a command script (hexapod-gait-offline and tests).
add_library(hexapod_gait_offline STATIC script_runner.cpp)
target_link_libraries(hexapod_gait_offline PUBLIC hexapod_controller_lcm hexapod_command_script)

add_executable(hexapod-kin kin_main.cpp)
target_link_libraries(hexapod-kin PRIVATE hexapod_robot hexapod_flags nlohmann_json::nlohmann_json)
add_executable(hexapod-gait-offline gait_offline_main.cpp)
target_link_libraries(hexapod-gait-offline PRIVATE hexapod_gait_offline hexapod_controller_flags)
install(TARGETS hexapod-kin COMPONENT common)
install(TARGETS hexapod-gait-offline COMPONENT robot)
add_executable(hexapod-gait-drift bench/gait_drift.cpp)
target_link_libraries(hexapod-gait-drift PRIVATE hexapod_controller_lcm hexapod_flags)

if(HEXAPOD_BUILD_BENCHMARKS)
  find_package(orocos_kdl REQUIRED)
  add_executable(gait_tick_benchmark bench/gait_tick_benchmark.cpp)
  target_link_libraries(gait_tick_benchmark PRIVATE hexapod_controller_lcm benchmark::benchmark ${orocos_kdl_LIBRARIES})
  target_include_directories(gait_tick_benchmark SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
endif()

if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME gait_tools_test SOURCES test/tools_test.cpp
                   LIBS nlohmann_json::nlohmann_json hexapod_test_support)
  add_dependencies(gait_tools_test hexapod-kin hexapod-gait-offline)
endif()

add_library(hexapod_gait_shell STATIC gait_shell.cpp)
target_link_libraries(hexapod_gait_shell PUBLIC hexapod_controller_lcm hexapod_bus hexapod_auth)
add_executable(hexapod-gait gait_main.cpp)
target_link_libraries(hexapod-gait PRIVATE hexapod_gait_shell hexapod_controller_flags hexapod_bus)
install(TARGETS hexapod-gait COMPONENT robot)
if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME gait_main_test SOURCES test/gait_main_test.cpp LIBS hexapod_bus hexapod_robot
                   hexapod_test_support NETNS TIMEOUT 120)
  add_dependencies(gait_main_test hexapod-gait)
  hexapod_add_test(NAME gait_shell_test SOURCES test/gait_shell_test.cpp LIBS hexapod_gait_shell)
endif()
