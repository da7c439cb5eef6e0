# logger: hexapod-log (record, summary, export, plot, replay). See README.md.

# The pure part: message fields, export, summary, plot data, replay (events in, figures out).
add_library(hexapod_log_core STATIC
  message_fields.cpp
  export.cpp
  summary.cpp
  plot.cpp
  plot_data.cpp
  plot_time.cpp
  replay_input.cpp
  replay_feed.cpp
  replay_compare.cpp
  replay.cpp)
target_include_directories(hexapod_log_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_log_core PUBLIC hexapod_lcmtypes hexapod_controller_lcm hexapod_robot hexapod_auth
  PRIVATE nlohmann_json::nlohmann_json)

# The shell: log files in and out, gnuplot, the recorder's file handling.
add_library(hexapod_log_files STATIC log_reader.cpp log_files.cpp gnuplot.cpp recorder.cpp)
target_link_libraries(hexapod_log_files PUBLIC hexapod_log_core PkgConfig::LCM)

add_executable(hexapod-log main.cpp record_command.cpp replay_command.cpp recorder_shell.cpp)
target_link_libraries(hexapod-log PRIVATE hexapod_log_files hexapod_bus hexapod_controller_flags)
install(TARGETS hexapod-log COMPONENT common)

if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME message_fields_test SOURCES test/message_fields_test.cpp
    LIBS hexapod_log_files)
  hexapod_add_test(NAME log_reader_test SOURCES test/log_reader_test.cpp LIBS hexapod_log_files)
  hexapod_add_test(NAME export_test SOURCES test/export_test.cpp
    LIBS hexapod_log_files nlohmann_json::nlohmann_json)
  hexapod_add_test(NAME summary_test SOURCES test/summary_test.cpp LIBS hexapod_log_files)
  hexapod_add_test(NAME recorder_test SOURCES test/recorder_test.cpp LIBS hexapod_log_files)
  hexapod_add_test(NAME replay_test SOURCES test/replay_test.cpp LIBS hexapod_log_files)
  hexapod_add_test(NAME plot_test SOURCES test/plot_test.cpp LIBS hexapod_log_files)
  hexapod_add_test(NAME plot_time_test SOURCES test/plot_time_test.cpp LIBS hexapod_log_files)
  add_dependencies(plot_time_test hexapod-log)  # runs `hexapod-log plot` for its default
  hexapod_add_test(NAME plot_series_test SOURCES test/plot_series_test.cpp LIBS hexapod_log_files)
  # The golden logs of tests/data/ (recorded from hexapod-gait by logger/record_golden.sh).
  hexapod_add_test(NAME golden_log_test SOURCES test/golden_log_test.cpp LIBS hexapod_log_files)
  add_test(NAME replay_cli_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/replay_cli_test.sh)
  set_tests_properties(replay_cli_test PROPERTIES TIMEOUT 120 LABELS script
    ENVIRONMENT "HEXAPOD_BIN=${PROJECT_BINARY_DIR}/bin;HEXAPOD_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

if(HEXAPOD_BUILD_TESTS)
  # Publishes numbered messages at a known rate: the recorder's loss measurements and tests.
  add_executable(log_test_publisher test/test_publisher.cpp)
  target_link_libraries(log_test_publisher PRIVATE hexapod_bus CLI11::CLI11)
  set_target_properties(log_test_publisher PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  hexapod_add_script_test(NAME record_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/record_test.sh
    TIMEOUT 120)
endif()

if(HEXAPOD_BUILD_BENCHMARKS AND HEXAPOD_BUILD_TESTS)
  add_executable(replay_benchmark bench/replay_benchmark.cpp)
  target_link_libraries(replay_benchmark PRIVATE hexapod_log_files benchmark::benchmark GTest::gtest)
  target_compile_definitions(replay_benchmark PRIVATE HEXAPOD_DEFAULT_CONFIG="${HEXAPOD_DEFAULT_CONFIG}"
    HEXAPOD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
