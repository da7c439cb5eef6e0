# hexapod_add_test(NAME name SOURCES a.cpp ... [LIBS lib ...] [NETNS] [LABELS l ...])
#
# Builds a GoogleTest executable and registers it with CTest. NETNS runs it through
# tools/netns-run: a private network namespace with only loopback and multicast routed
# over it, so a test that opens LCM can never put a packet on a real network.
# RapidCheck's seed for the property tests under CTest: fixed, so that a CI run is
# reproducible and a failure is the code's, not the draw's. Configure with
# -DHEXAPOD_RC_PARAMS= for fresh random draws on every run (what to do before a release).
set(HEXAPOD_RC_PARAMS "seed=1" CACHE STRING "RC_PARAMS of the property tests under CTest")

function(hexapod_add_test)
  cmake_parse_arguments(T "NETNS" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE GTest::gtest_main GTest::gmock rapidcheck rapidcheck_gtest ${T_LIBS})
  target_compile_definitions(${T_NAME} PRIVATE
    HEXAPOD_DEFAULT_CONFIG="${HEXAPOD_DEFAULT_CONFIG}"
    HEXAPOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    HEXAPOD_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  if(T_NETNS)
    add_test(NAME ${T_NAME} COMMAND ${PROJECT_SOURCE_DIR}/tools/netns-run $<TARGET_FILE:${T_NAME}>)
    list(APPEND T_LABELS netns)
  else()
    add_test(NAME ${T_NAME} COMMAND ${T_NAME})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "${T_LABELS}")
  if(HEXAPOD_RC_PARAMS)
    set_tests_properties(${T_NAME} PROPERTIES ENVIRONMENT "RC_PARAMS=${HEXAPOD_RC_PARAMS}")
  endif()
endfunction()

# hexapod_add_script_test(NAME name COMMAND cmd args... [TIMEOUT s])
# A test that is a command (usually a shell script driving the real binaries), always in
# its own network namespace.
function(hexapod_add_script_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "COMMAND" ${ARGN})
  add_test(NAME ${T_NAME} COMMAND ${PROJECT_SOURCE_DIR}/tools/netns-run ${T_COMMAND})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS "netns;script"
    ENVIRONMENT "HEXAPOD_BIN=${PROJECT_BINARY_DIR}/bin;HEXAPOD_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()
