# hexapod_test_support: what several tests and the fuzzer share.
add_library(hexapod_test_support STATIC sample_messages.cpp child_process.cpp)
target_include_directories(hexapod_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_test_support PUBLIC hexapod_lcmtypes)
