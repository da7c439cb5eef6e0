cmake_minimum_required(VERSION 3.22)
project(hexapod VERSION 0.1.0 LANGUAGES C CXX)

# Release unless told otherwise: the controller and simulator are timed in benchmarks.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEXAPOD_BUILD_TESTS "Build the tests" ON)
option(HEXAPOD_BUILD_BENCHMARKS "Build the benchmarks" ON)
# The parts beyond the robot's own (controller, servo driver, logger, launcher, tools). A robot
# computer needs none of them: -DHEXAPOD_BUILD_SIM=OFF -DHEXAPOD_BUILD_STATION=OFF
# -DHEXAPOD_BUILD_JAVA=OFF builds without ODE, SDL2, OpenGL and Java (README.md, "Packages").
option(HEXAPOD_BUILD_SIM "Build the simulator, hexapod-sim (needs ODE)" ON)
option(HEXAPOD_BUILD_STATION "Build hexapod-teleop and hexapod-view (need SDL2, OpenGL)" ON)
option(HEXAPOD_BUILD_JAVA "Build the Java message types jar and hexapod-spy (need a JDK, lcm-java)" ON)
# The end-to-end tests run the whole stack: simulator, teleop and all.
set(HEXAPOD_WHOLE_STACK OFF)
if(HEXAPOD_BUILD_SIM AND HEXAPOD_BUILD_STATION)
  set(HEXAPOD_WHOLE_STACK ON)
endif()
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

# The build tree is laid out as an installed copy (cmake/HexapodData.cmake): executables in
# <build>/bin, the shared libraries in <build>/lib/hexapod, the data in <build>/share/hexapod.
include(cmake/HexapodData.cmake)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${HEXAPOD_INSTALL_LIBDIR})
# $ORIGIN-relative and the same built and installed: a program finds the libraries in
# ../lib/hexapod, a library its siblings in its own folder. No path of the build tree is kept.
set(CMAKE_INSTALL_RPATH "\$ORIGIN/../${HEXAPOD_INSTALL_LIBDIR};\$ORIGIN")
set(CMAKE_BUILD_WITH_INSTALL_RPATH ON)

# Dependencies, all from Debian packages (scripts/install-deps.sh). The robot's own first.
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
pkg_check_modules(LIBSERIAL REQUIRED IMPORTED_TARGET libserial)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_program(LCM_GEN lcm-gen REQUIRED)
include(cmake/HexapodLcm.cmake)
if(HEXAPOD_BUILD_SIM)
  pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
endif()
if(HEXAPOD_BUILD_STATION)
  find_package(SDL2 REQUIRED)  # the viewer finds OpenGL, SDL2_ttf and libpng itself
endif()
if(HEXAPOD_BUILD_JAVA)
  pkg_check_modules(LCM_JAVA REQUIRED lcm-java)
  pkg_get_variable(LCM_JAR lcm-java classpath)
  find_package(Java REQUIRED COMPONENTS Development)
endif()

# The robot description every process reads unless given --config (DefaultConfigPath finds
# it next to the program; the tests and benchmarks name the repository's file).
set(HEXAPOD_DEFAULT_CONFIG ${PROJECT_SOURCE_DIR}/config/tigerbug.toml)
hexapod_data(DESTINATION config COMPONENT common FILES config/tigerbug.toml)
hexapod_data(DESTINATION missions COMPONENT common FILES missions/demo.txt)
hexapod_data(DESTINATION missions/terrain COMPONENT common FILES
  missions/terrain/step.toml missions/terrain/step.txt missions/terrain/slope.toml
  missions/terrain/slope.txt missions/terrain/rough.toml missions/terrain/rough.txt)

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
add_subdirectory(servo_model)  # the XL430 model of the simulator and the emulator
add_subdirectory(terrain)  # the simulator's ground, drawn by the viewer too
add_subdirectory(gait_controller)
add_subdirectory(teleop)  # its command script parser is the controller's too
if(HEXAPOD_BUILD_SIM)
  add_subdirectory(sim_ode)
endif()
add_subdirectory(servo_driver)
add_subdirectory(logger)
if(HEXAPOD_BUILD_STATION)
  add_subdirectory(viewer)
endif()
add_subdirectory(launch)
if(HEXAPOD_BUILD_SIM)
  add_subdirectory(sweep)  # runs the simulator in process
endif()
if(HEXAPOD_BUILD_JAVA)
  add_subdirectory(tools)
endif()
if(HEXAPOD_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# `cmake --install build [--prefix DIR]` and the Debian packages (`cpack` in the build tree):
# each part installs its programs and data with the component of its package.
include(cmake/HexapodPackaging.cmake)
