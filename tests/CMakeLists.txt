# System-level tests: messages, the bus, and (later) end-to-end runs of the real processes.
# Tests of one part live beside it, in <part>/test/.
add_subdirectory(support)
add_subdirectory(fuzz)

hexapod_add_test(NAME lcmtypes_test SOURCES lcmtypes_test.cpp LIBS hexapod_lcmtypes)

# Decode bounds: every type against boundary values, and the same sweep against lcm-gen's
# unguarded output, where it must find the failures the guard removes.
file(GLOB probe_lcm_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lcmtypes/*.lcm)
hexapod_lcm_cpp(TARGET hexapod_test_lcmtypes PACKAGE hexapod_test FILES ${probe_lcm_files})
hexapod_add_test(NAME decode_guard_test SOURCES decode_guard_test.cpp
                 LIBS hexapod_test_support hexapod_test_lcmtypes hexapod_bus)
if(NOT HEXAPOD_SANITIZE)  # its children cap their address space, which ASan cannot run in
  hexapod_add_test(NAME decode_guard_unguarded_test SOURCES decode_guard_test.cpp
                   LIBS hexapod_lcmtypes_raw hexapod_test_lcmtypes_raw)
  target_sources(decode_guard_unguarded_test PRIVATE support/sample_messages.cpp)
  target_include_directories(decode_guard_unguarded_test PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(decode_guard_unguarded_test PRIVATE HEXAPOD_UNGUARDED_DECODE)
endif()
hexapod_add_test(NAME udpm_loopback_test SOURCES udpm_loopback_test.cpp LIBS hexapod_bus NETNS)
hexapod_add_script_test(NAME tree_hygiene_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tree_hygiene_test.sh TIMEOUT 60)
hexapod_add_script_test(NAME format_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format_test.sh TIMEOUT 120)
if(HEXAPOD_BUILD_JAVA)
  hexapod_add_script_test(NAME spy_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/spy_test.sh TIMEOUT 60)
endif()

# The tests below run every program: only in a build of the whole stack.
if(NOT HEXAPOD_WHOLE_STACK)
  return()
endif()
hexapod_add_script_test(NAME flags_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/flags_test.sh TIMEOUT 300)

# End to end: the real processes under hexapod-launch 
foreach(t mission restart stop swap lan five_legs twin identify)
  hexapod_add_script_test(NAME e2e_${t}_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e/${t}_test.sh TIMEOUT 180)
endforeach()
# These two measure the servos' timing (identification fits the response read as fast as the
# bus answers; the twin compares trajectories in time): alone, so that another test's load
# does not starve their reads (a shared core once halved a joint's reads and put the fitted
# backlash 15 % off).
set_tests_properties(e2e_identify_test e2e_twin_test PROPERTIES RUN_SERIAL TRUE)

# Packages: the Debian packages built, extracted into a fresh root and run from there with the
# trees hidden; a robot-only configure that sees no SDL2, OpenGL, ODE or Java (tests/packaging).
# Not in the sanitizer build: its packages would depend on libasan.
if(HEXAPOD_BUILD_JAVA AND NOT HEXAPOD_SANITIZE)
  hexapod_add_script_test(NAME package_test
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/package_test.sh ${CMAKE_CPACK_COMMAND} TIMEOUT 300)
endif()
hexapod_add_script_test(NAME robot_only_configure_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/packaging/robot_only_test.sh ${CMAKE_COMMAND} TIMEOUT 120)
