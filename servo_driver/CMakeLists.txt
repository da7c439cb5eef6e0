# servo_driver: hexapod-servo, the real servo bus (DYNAMIXEL Protocol 2.0), and
# hexapod-servo-emu, a fake bus of XL430 servos on a pseudo-terminal. See README.md.

# The pure core: protocol, calibration, bus client and driver logic (no clock, no I/O).
add_library(hexapod_servo_core STATIC
  protocol.cpp
  calibration.cpp
  bus_client.cpp
  driver.cpp
  driver_startup.cpp
  driver_goals.cpp
  driver_health.cpp
  cycle_stats.cpp
  cycle_schedule.cpp
  identify_plan.cpp
  identify_fit.cpp
  identify_run.cpp
  identify_report.cpp)
target_include_directories(hexapod_servo_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_servo_core PUBLIC hexapod_robot hexapod_servo_model
                      PRIVATE tomlplusplus::tomlplusplus)
hexapod_data(DESTINATION servo COMPONENT robot FILES config/calibration.toml)

# The shell's parts: LCM translation and the LibSerial port.
add_library(hexapod_servo_lcm STATIC servo_lcm.cpp)
target_link_libraries(hexapod_servo_lcm PUBLIC hexapod_servo_core hexapod_lcmtypes hexapod_bus)
add_library(hexapod_servo_serial STATIC serial_bus.cpp)
target_link_libraries(hexapod_servo_serial PUBLIC hexapod_servo_core PRIVATE PkgConfig::LIBSERIAL)

find_package(Threads REQUIRED)

# The emulator: its core (fake XL430 servos behind a byte stream, pure) and its pty shell.
add_library(hexapod_servo_emu_core STATIC emulator/emulated_servos.cpp emulator/in_memory_bus.cpp
  emulator/static_load.cpp emulator/dynamic_load.cpp)
target_link_libraries(hexapod_servo_emu_core PUBLIC hexapod_servo_core hexapod_servo_model
                      PRIVATE nlohmann_json::nlohmann_json)
add_library(hexapod_servo_pty STATIC emulator/pty_emulator.cpp)
target_link_libraries(hexapod_servo_pty PUBLIC hexapod_servo_emu_core)

add_executable(hexapod-servo main.cpp servo_options.cpp identify_command.cpp)
target_link_libraries(hexapod-servo PRIVATE hexapod_servo_serial hexapod_servo_lcm hexapod_bus
                      CLI11::CLI11)
add_executable(hexapod-servo-emu emulator/main.cpp)
target_link_libraries(hexapod-servo-emu PRIVATE hexapod_servo_pty hexapod_flags Threads::Threads)
install(TARGETS hexapod-servo hexapod-servo-emu COMPONENT robot)

if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME servo_protocol_test SOURCES test/protocol_test.cpp LIBS hexapod_servo_core)
  hexapod_add_test(NAME servo_calibration_test SOURCES test/calibration_test.cpp LIBS hexapod_servo_core)
  hexapod_add_test(NAME servo_identify_test SOURCES test/identify_test.cpp LIBS hexapod_servo_core)
  hexapod_add_test(NAME servo_identify_run_test SOURCES test/identify_run_test.cpp
                   LIBS hexapod_servo_emu_core)
  hexapod_add_test(NAME servo_driver_test SOURCES test/driver_test.cpp LIBS hexapod_servo_emu_core)
  hexapod_add_test(NAME servo_cycle_schedule_test SOURCES test/cycle_schedule_test.cpp
                   LIBS hexapod_servo_core)
  hexapod_add_test(NAME servo_static_load_test SOURCES emulator/test/static_load_test.cpp
    LIBS hexapod_servo_emu_core)
  hexapod_add_test(NAME servo_dynamic_load_test SOURCES emulator/test/dynamic_load_test.cpp
    LIBS hexapod_servo_emu_core)
  hexapod_add_test(NAME servo_emulated_servos_test SOURCES emulator/test/emulated_servos_test.cpp
                   LIBS hexapod_servo_emu_core)
endif()

if(HEXAPOD_BUILD_TESTS)
  # Driver + emulator over a real pseudo-terminal (threads in one process).
  hexapod_add_test(NAME servo_pty_integration_test SOURCES test/integration_test.cpp
                   LIBS hexapod_servo_serial hexapod_servo_pty nlohmann_json::nlohmann_json
                   Threads::Threads)
  # The two executables as processes, with LCM, in a private network namespace.
  hexapod_add_test(NAME servo_process_test SOURCES test/process_test.cpp
                   LIBS hexapod_servo_core hexapod_bus nlohmann_json::nlohmann_json
                   hexapod_test_support NETNS)
  add_dependencies(servo_process_test hexapod-servo hexapod-servo-emu)
endif()

if(HEXAPOD_BUILD_BENCHMARKS)
  add_executable(servo_cycle_bench bench/cycle_bench.cpp)
  target_link_libraries(servo_cycle_bench PRIVATE hexapod_servo_pty hexapod_servo_serial
                        benchmark::benchmark Threads::Threads)
  target_compile_definitions(servo_cycle_bench PRIVATE HEXAPOD_DEFAULT_CONFIG="${HEXAPOD_DEFAULT_CONFIG}")
  set_target_properties(servo_cycle_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
endif()
