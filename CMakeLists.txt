cmake_minimum_required(VERSION 3.22)
project(hexapod VERSION 0.1.0 LANGUAGES C CXX)

# Release unless told otherwise: the controller and simulator are timed in benchmarks.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEXAPOD_BUILD_TESTS "Build the tests" ON)
option(HEXAPOD_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(HEXAPOD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-Wall -Wextra)

if(HEXAPOD_SANITIZE)
  # -fno-sanitize=vptr: LCM's own C++ subscription trampoline (lcm-cpp-impl.hpp) calls the
  # handler through a cast that GCC's vptr check rejects, so every LCM receive would abort.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined -fno-sanitize=vptr)
endif()

# Every executable in <build>/bin, the shared library next to it.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
# $ORIGIN-relative, so bin/ and lib/ can be copied as they are (cmake --install).
set(CMAKE_BUILD_RPATH "\$ORIGIN/../lib")

# Dependencies, all from Debian packages (scripts/install-deps.sh).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
pkg_check_modules(LCM_JAVA REQUIRED lcm-java)
pkg_get_variable(LCM_JAR lcm-java classpath)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(LIBSERIAL REQUIRED IMPORTED_TARGET libserial)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SDL2 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Java REQUIRED COMPONENTS Development)
find_program(LCM_GEN lcm-gen REQUIRED)
include(cmake/HexapodLcm.cmake)

# The robot description every process reads unless given --config.
set(HEXAPOD_DEFAULT_CONFIG ${PROJECT_SOURCE_DIR}/config/tigerbug.toml)

if(HEXAPOD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(rapidcheck REQUIRED)
  include(cmake/HexapodTesting.cmake)
endif()
if(HEXAPOD_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(lcmtypes)
add_subdirectory(bus)
add_subdirectory(robot_model)
add_subdirectory(gait_controller)
add_subdirectory(teleop)
add_subdirectory(sim_ode)
add_subdirectory(servo_driver)
add_subdirectory(logger)
add_subdirectory(viewer)
add_subdirectory(launch)
add_subdirectory(sweep)
add_subdirectory(tools)
if(HEXAPOD_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# cmake --install build --prefix /opt/hexapod: binaries, libraries, the robot description,
# launch profiles, systemd units and missions (set HEXAPOD_CONFIG=<prefix>/config/tigerbug.toml).
install(DIRECTORY ${PROJECT_BINARY_DIR}/bin/ DESTINATION bin USE_SOURCE_PERMISSIONS)
install(DIRECTORY ${PROJECT_BINARY_DIR}/lib/ DESTINATION lib USE_SOURCE_PERMISSIONS)
install(DIRECTORY ${PROJECT_BINARY_DIR}/share/ DESTINATION share)
install(DIRECTORY config missions DESTINATION .)
install(DIRECTORY launch/profiles launch/systemd DESTINATION launch)
