# hexapod-sim: TigerBug as a rigid-body model in ODE (see README.md in this folder).
#
# hexapod_sim_core  the pure core: model, servos, sensors, ticks (no clock, no socket)
# hexapod_sim_lcm   translation between the core's values and the LCM messages (no socket)
# hexapod-sim       the thin shell: flags, LCM, pacing / lockstep loop

add_library(hexapod_sim_core STATIC sim_config.cpp body_snapshot.cpp sim_model.cpp simulator.cpp
  summary.cpp terrain_geoms.cpp)
target_include_directories(hexapod_sim_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_sim_core PUBLIC hexapod_robot hexapod_servo_model hexapod_terrain PkgConfig::ODE
  PRIVATE nlohmann_json::nlohmann_json)
hexapod_data(DESTINATION sim COMPONENT sim FILES config/sim.toml)

add_library(hexapod_sim_lcm STATIC sim_lcm.cpp)
target_link_libraries(hexapod_sim_lcm PUBLIC hexapod_sim_core hexapod_lcmtypes)

# The simulator walked in lockstep by the controller, in one process (five_legs_walking_test,
# gait_controller/bench/five_legs_bench).
add_library(hexapod_true_stability STATIC true_stability.cpp)
target_link_libraries(hexapod_true_stability PUBLIC hexapod_sim_core hexapod_gait_core)
add_library(hexapod_lockstep_walk STATIC lockstep_walk.cpp terrain_walk.cpp)
target_link_libraries(hexapod_lockstep_walk PUBLIC hexapod_sim_lcm hexapod_controller_lcm
                      hexapod_true_stability)

add_executable(hexapod-sim main.cpp sim_options.cpp sim_publisher.cpp)
target_link_libraries(hexapod-sim PRIVATE hexapod_sim_lcm hexapod_bus CLI11::CLI11)
install(TARGETS hexapod-sim COMPONENT sim)

if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME sim_config_test SOURCES test/sim_config_test.cpp LIBS hexapod_sim_core)
  hexapod_add_test(NAME terrain_sim_test SOURCES test/terrain_sim_test.cpp LIBS hexapod_sim_core)
  # The controller walks the simulator over the courses of missions/terrain, in one process.
  hexapod_add_test(NAME terrain_walking_test SOURCES test/terrain_walking_test.cpp
    LIBS hexapod_lockstep_walk)
  # Adaptive footing against the blind one and the ground truth, on each course.
  hexapod_add_test(NAME adaptive_footing_test SOURCES test/adaptive_footing_test.cpp
    LIBS hexapod_lockstep_walk)
  # Touch-down by load against the simulator's contacts.
  hexapod_add_test(NAME contact_estimate_test SOURCES test/contact_estimate_test.cpp
    LIBS hexapod_lockstep_walk)
  hexapod_add_test(NAME sim_model_test SOURCES test/sim_model_test.cpp
    LIBS hexapod_sim_core nlohmann_json::nlohmann_json hexapod_test_support)
  add_dependencies(sim_model_test hexapod-kin)  # compared with `hexapod-kin fk`
  hexapod_add_test(NAME simulator_test SOURCES test/simulator_test.cpp LIBS hexapod_sim_core)
  hexapod_add_test(NAME sim_lcm_test SOURCES test/sim_lcm_test.cpp LIBS hexapod_sim_lcm)
  # Walking: the simulator core driven in-process, in lockstep, by the gait controller core.
  hexapod_add_test(NAME walking_test SOURCES test/walking_test.cpp LIBS hexapod_sim_lcm hexapod_controller_lcm hexapod_command_script TIMEOUT 600)
  # A leg fails while walking: the controller walks on five (one run per leg, about 1 s each).
  hexapod_add_test(NAME five_legs_walking_test SOURCES test/five_legs_walking_test.cpp
    LIBS hexapod_lockstep_walk TIMEOUT 300)
  # The process itself over real udpm, inside a private network namespace.
  hexapod_add_test(NAME sim_lockstep_test SOURCES test/sim_lockstep_test.cpp
    LIBS hexapod_bus hexapod_robot nlohmann_json::nlohmann_json hexapod_test_support NETNS TIMEOUT 300)
  add_dependencies(sim_lockstep_test hexapod-sim hexapod-gait)
endif()

if(HEXAPOD_BUILD_BENCHMARKS)
  # By hand: gait_controller/bench/five_legs_bench.sh (speeds, margins, tilts of every gait).
  add_executable(five_legs_bench ${PROJECT_SOURCE_DIR}/gait_controller/bench/five_legs_bench.cpp)
  target_link_libraries(five_legs_bench PRIVATE hexapod_lockstep_walk)
  set_target_properties(five_legs_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  # By hand: the terrain courses, blind and adaptive footing side by side (a Markdown table).
  add_executable(terrain_bench bench/terrain_bench.cpp)
  target_link_libraries(terrain_bench PRIVATE hexapod_lockstep_walk CLI11::CLI11)
  set_target_properties(terrain_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  add_executable(sim_benchmark bench/sim_benchmark.cpp)
  target_link_libraries(sim_benchmark PRIVATE hexapod_sim_core benchmark::benchmark)
  set_target_properties(sim_benchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
endif()

# The measurements behind the stepper choice (sim_ode/README.md).
add_executable(sim_stepper_study bench/stepper_study.cpp)
target_link_libraries(sim_stepper_study PRIVATE hexapod_sim_core)
