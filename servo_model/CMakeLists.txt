# hexapod_servo_model: the one XL430-W250 model (position PID -> PWM -> torque-speed line,
# backlash, Present Load) that the simulator's motors and the servo emulator both run.
# Pure: no clock, no ODE, no files. See servo_model.h.
add_library(hexapod_servo_model STATIC servo_model.cpp)
target_include_directories(hexapod_servo_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_servo_model PUBLIC hexapod_robot)
set_target_properties(hexapod_servo_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME servo_model_test SOURCES test/servo_model_test.cpp
    LIBS hexapod_servo_model)
endif()
