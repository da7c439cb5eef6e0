# hexapod_bus: channel names, the one decode entry (decode.h) and the helpers every process's
# LCM shell uses. hexapod_flags: the command-line helpers, for programs with or without LCM.
# hexapod_auth: signatures and the command gate, pure (no socket), also for log replay.
add_library(hexapod_flags STATIC flags.cpp)
target_include_directories(hexapod_flags PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_flags PUBLIC CLI11::CLI11)

add_library(hexapod_auth STATIC auth.cpp command_gate.cpp)
set_target_properties(hexapod_auth PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(hexapod_auth PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_auth PUBLIC hexapod_lcmtypes PRIVATE PkgConfig::SODIUM)

add_library(hexapod_bus SHARED lcm_shell.cpp)
target_include_directories(hexapod_bus PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_bus PUBLIC PkgConfig::LCM hexapod_lcmtypes hexapod_flags hexapod_auth)
install(TARGETS hexapod_bus LIBRARY DESTINATION ${HEXAPOD_INSTALL_LIBDIR} COMPONENT common)
add_executable(hexapod-key key_main.cpp)
target_link_libraries(hexapod-key PRIVATE hexapod_bus)
install(TARGETS hexapod-key COMPONENT common)
# The channel names, for programs of other people that talk to the robot (hexapod-dev).
install(FILES channels.h DESTINATION include/hexapod COMPONENT dev)

if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME bus_sim_clock_test SOURCES test/sim_clock_test.cpp LIBS hexapod_lcmtypes)
  target_include_directories(bus_sim_clock_test PRIVATE ${PROJECT_SOURCE_DIR})
  hexapod_add_test(NAME bus_int_arith_test SOURCES test/int_arith_test.cpp LIBS hexapod_lcmtypes)
  target_include_directories(bus_int_arith_test PRIVATE ${PROJECT_SOURCE_DIR})
  hexapod_add_test(NAME bus_controller_lock_test SOURCES test/controller_lock_test.cpp)
  target_include_directories(bus_controller_lock_test PRIVATE ${PROJECT_SOURCE_DIR})
  hexapod_add_test(NAME bus_auth_test SOURCES test/auth_test.cpp LIBS hexapod_bus hexapod_test_support)
  hexapod_add_test(NAME bus_lcm_shell_test SOURCES test/lcm_shell_test.cpp LIBS hexapod_bus)
  hexapod_add_test(NAME bus_command_gate_test SOURCES test/command_gate_test.cpp
    LIBS hexapod_bus hexapod_test_support)
endif()

if(HEXAPOD_BUILD_BENCHMARKS)
  # Sign and verify time per message (bus/README.md quotes it).
  add_executable(auth_benchmark bench/auth_benchmark.cpp)
  target_link_libraries(auth_benchmark PRIVATE hexapod_auth benchmark::benchmark)
endif()
