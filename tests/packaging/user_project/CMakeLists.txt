# A program of one's own that talks to the robot, built against the installed hexapod-dev
# package only (package_test.sh builds it; README.md shows it to users).
cmake_minimum_required(VERSION 3.22)
project(hexapod_listen LANGUAGES CXX)

find_package(hexapod 0.1 REQUIRED)
add_executable(hexapod_listen main.cpp)
target_compile_features(hexapod_listen PRIVATE cxx_std_17)
target_link_libraries(hexapod_listen PRIVATE hexapod::lcmtypes)
