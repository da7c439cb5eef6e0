# The bus fuzzer: hostile variants of valid messages (pure), and hexapod-bus-fuzz, which floods
# a running stack with them. fuzz_stack.sh runs the whole stack under it.
add_library(hexapod_fuzz STATIC mutator.cpp command_check.cpp)
target_include_directories(hexapod_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_fuzz PUBLIC hexapod_lcmtypes hexapod_robot)

add_executable(hexapod-bus-fuzz bus_fuzz_main.cpp)
target_link_libraries(hexapod-bus-fuzz PRIVATE hexapod_fuzz hexapod_test_support hexapod_bus
                      nlohmann_json::nlohmann_json)

hexapod_add_test(NAME fuzz_mutator_test SOURCES test/mutator_test.cpp
                 LIBS hexapod_fuzz hexapod_test_support)

# The short version of the fuzz benchmark: every subscriber of the stack under the boundary
# sweep and 20,000 random mutations per channel, with both clocks.
if(NOT HEXAPOD_WHOLE_STACK)
  return()
endif()
foreach(clock wall lockstep)
  hexapod_add_script_test(NAME fuzz_stack_${clock}_test
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_stack.sh --clock ${clock} --count 20000 TIMEOUT 240)
endforeach()
