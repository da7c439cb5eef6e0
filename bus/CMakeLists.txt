# hexapod_bus: channel names, the one decode entry (decode.h) and the helpers every process's
# LCM shell uses. hexapod_flags: the command-line helpers, for programs with or without LCM.
add_library(hexapod_flags STATIC flags.cpp)
target_include_directories(hexapod_flags PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_flags PUBLIC CLI11::CLI11)

add_library(hexapod_bus SHARED lcm_shell.cpp)
target_include_directories(hexapod_bus PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_bus PUBLIC PkgConfig::LCM hexapod_lcmtypes hexapod_flags)
install(TARGETS hexapod_bus LIBRARY DESTINATION ${HEXAPOD_INSTALL_LIBDIR} COMPONENT common)
# The channel names, for programs of other people that talk to the robot (hexapod-dev).
install(FILES channels.h DESTINATION include/hexapod COMPONENT dev)

if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME bus_sim_clock_test SOURCES test/sim_clock_test.cpp LIBS hexapod_lcmtypes)
  target_include_directories(bus_sim_clock_test PRIVATE ${PROJECT_SOURCE_DIR})
endif()
