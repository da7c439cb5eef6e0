# teleop: hexapod-teleop (gamepad, keyboard, script) and the command script format.

# The command script parser, shared with hexapod-gait-offline and the tests.
add_library(hexapod_command_script STATIC command_script.cpp)
target_include_directories(hexapod_command_script PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_command_script PUBLIC hexapod_lcmtypes)

# The pure core: gamepad/keyboard mapping, mapping file, virtual gamepad file, publish
# schedule. No SDL, no LCM sockets, no clock.
add_library(hexapod_teleop_core STATIC
  gamepad_layout.cpp dead_zone.cpp mapping_config.cpp mapping.cpp teleop_messages.cpp keyboard.cpp virtual_gamepad_script.cpp publish_schedule.cpp
  script_player.cpp)
target_include_directories(hexapod_teleop_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_teleop_core PUBLIC hexapod_lcmtypes hexapod_command_script
  PRIVATE hexapod_robot)  # robot_model/toml_reader reads the mapping file

if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME command_script_test SOURCES test/command_script_test.cpp LIBS hexapod_command_script)
  hexapod_add_test(NAME mapping_test SOURCES test/mapping_test.cpp LIBS hexapod_teleop_core)
  hexapod_add_test(NAME keyboard_test SOURCES test/keyboard_test.cpp LIBS hexapod_teleop_core)
  hexapod_add_test(NAME virtual_gamepad_script_test SOURCES test/virtual_gamepad_script_test.cpp
    LIBS hexapod_teleop_core)
  hexapod_add_test(NAME publish_schedule_test SOURCES test/publish_schedule_test.cpp
    LIBS hexapod_teleop_core)
  hexapod_add_test(NAME script_player_test SOURCES test/script_player_test.cpp
    LIBS hexapod_teleop_core)
endif()

# The program, with SDL2, only in a build with the station (HEXAPOD_BUILD_STATION).
if(NOT HEXAPOD_BUILD_STATION)
  return()
endif()

# The SDL2 shell: game controllers, hot-plug, virtual joystick.
add_library(hexapod_teleop_sdl STATIC sdl_gamepad.cpp)
target_link_libraries(hexapod_teleop_sdl PUBLIC hexapod_teleop_core PRIVATE SDL2::SDL2)

# The runners, one per input, and their clocks (shell code: clocks, terminal, LCM).
add_library(hexapod_teleop_runners STATIC
  gamepad_runner.cpp keyboard_runner.cpp script_runner.cpp teleop_clock.cpp teleop_publisher.cpp)
target_link_libraries(hexapod_teleop_runners PUBLIC hexapod_teleop_sdl hexapod_teleop_core hexapod_bus)

add_executable(hexapod-teleop main.cpp teleop_options.cpp)
target_link_libraries(hexapod-teleop PRIVATE hexapod_teleop_runners hexapod_robot)
install(TARGETS hexapod-teleop COMPONENT station)
hexapod_data(DESTINATION teleop COMPONENT station FILES config/xbox360.toml)

if(HEXAPOD_BUILD_TESTS)
  # The real binary over real udpm, in a private network namespace.
  hexapod_add_test(NAME teleop_process_test SOURCES test/teleop_process_test.cpp
    LIBS hexapod_teleop_core hexapod_bus hexapod_test_support SDL2::SDL2 util NETNS TIMEOUT 240)
  add_dependencies(teleop_process_test hexapod-teleop)
endif()

# Figures, not tests: heartbeat, input-to-publish latency, CPU (teleop/README.md quotes them).
if(HEXAPOD_BUILD_TESTS)
  add_executable(hexapod-teleop-timing bench/teleop_timing.cpp)
  target_include_directories(hexapod-teleop-timing PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(hexapod-teleop-timing PRIVATE hexapod_bus hexapod_test_support)
  target_compile_definitions(hexapod-teleop-timing PRIVATE HEXAPOD_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  add_dependencies(hexapod-teleop-timing hexapod-teleop)
endif()
