# The Debian packages, one per component of the install rules (`cpack` in the build tree):
#
#   hexapod-common   what every machine runs: the launcher and its profiles, the logger,
#                    hexapod-kin, hexapod-mission-report, the robot description, the missions
#                    and the project's shared libraries
#   hexapod-robot    the robot computer: controller, servo driver and its emulator, the twin
#                    comparison, the servo calibration, the systemd units
#   hexapod-sim      the ODE simulator and its settings
#   hexapod-station  the operator's machine: teleop, viewer, hexapod-spy, the gamepad mapping
#   hexapod-dev      message headers, channel names, the types jar and find_package(hexapod)
#
# Only the parts the build has are packaged (HEXAPOD_BUILD_SIM, _STATION, _JAVA). Library
# dependencies come from dpkg-shlibdeps; the programs a package runs are named below.
# Benchmarks, test programs and the picture tools are not installed.

# The CMake package of hexapod-dev.
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hexapodConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_SOURCE_DIR}/cmake/package/hexapodConfig.cmake
              ${PROJECT_BINARY_DIR}/hexapodConfigVersion.cmake
        DESTINATION share/cmake/hexapod COMPONENT dev)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME hexapod)
set(CPACK_PACKAGE_VENDOR "hexapod project")
set(CPACK_PACKAGE_CONTACT "hexapod developers")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # hexapod-robot_0.1.0_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The project's own libraries are in hexapod-common (lib/hexapod, no shlibs file): found here.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${PROJECT_BINARY_DIR}/${HEXAPOD_INSTALL_LIBDIR})
set(CPACK_DEBIAN_ENABLE_COMPONENT_DEPENDS ON)  # hexapod-robot Depends: hexapod-common (= 0.1.0)

set(CPACK_COMPONENTS_ALL common robot dev)
string(CONCAT CPACK_COMPONENT_COMMON_DESCRIPTION
  "hexapod control stack: what every machine of the robot runs\n"
  "The launcher (hexapod-launch) and its profiles, the logger (hexapod-log),\n"
  "hexapod-kin, hexapod-mission-report, the robot description\n"
  "(/usr/share/hexapod/config/tigerbug.toml), the missions and the shared\n"
  "libraries of the six-legged robot's control stack.")
# hexapod-log record runs lcm-logger; plot runs gnuplot.
set(CPACK_DEBIAN_COMMON_PACKAGE_DEPENDS "liblcm-bin")
set(CPACK_DEBIAN_COMMON_PACKAGE_RECOMMENDS "gnuplot-nox")

string(CONCAT CPACK_COMPONENT_ROBOT_DESCRIPTION
  "hexapod control stack: the robot computer's programs\n"
  "The gait controller (hexapod-gait), the DYNAMIXEL Protocol 2.0 servo driver\n"
  "(hexapod-servo) and its bus emulator, hexapod-twin-compare,\n"
  "hexapod-gait-offline, the servo calibration and the systemd units\n"
  "(hexapod-robot.service, hexapod-multicast.service).")
set(CPACK_COMPONENT_ROBOT_DEPENDS common)
set(CPACK_DEBIAN_ROBOT_PACKAGE_DEPENDS "iproute2")  # hexapod-multicast.service

string(CONCAT CPACK_COMPONENT_DEV_DESCRIPTION
  "hexapod control stack: message types for programs that talk to the robot\n"
  "C++ headers of the LCM message types (with bounds-checked decoding) and the\n"
  "channel names, the Java types jar, and a CMake package:\n"
  "find_package(hexapod) gives the target hexapod::lcmtypes.")
set(CPACK_DEBIAN_DEV_PACKAGE_ARCHITECTURE all)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "liblcm-dev")

if(HEXAPOD_BUILD_SIM)
  list(APPEND CPACK_COMPONENTS_ALL sim)
  string(CONCAT CPACK_COMPONENT_SIM_DESCRIPTION
    "hexapod control stack: the simulator\n"
    "hexapod-sim, the TigerBug hexapod as a rigid-body model in ODE with servos,\n"
    "contacts and sensors, and its settings. The sim and sim-mission launch\n"
    "profiles run it with the controller and the teleop.")
  set(CPACK_COMPONENT_SIM_DEPENDS common robot)
  if(HEXAPOD_BUILD_STATION)
    list(APPEND CPACK_COMPONENT_SIM_DEPENDS station)
  endif()
endif()

if(HEXAPOD_BUILD_STATION)
  list(APPEND CPACK_COMPONENTS_ALL station)
  string(CONCAT CPACK_COMPONENT_STATION_DESCRIPTION
    "hexapod control stack: the operator's programs\n"
    "hexapod-teleop (gamepad, keyboard, script), hexapod-view (the robot in 3D\n"
    "from the bus), hexapod-spy (lcm-spy with the hexapod's message types) and\n"
    "the gamepad mapping.")
  set(CPACK_COMPONENT_STATION_DEPENDS common)
  set(CPACK_DEBIAN_STATION_PACKAGE_DEPENDS "fonts-dejavu-core")  # the viewer's overlay text
  if(HEXAPOD_BUILD_JAVA)  # hexapod-spy: Java, lcm-spy, jchart2d and the types jar
    set(CPACK_DEBIAN_STATION_PACKAGE_RECOMMENDS
      "hexapod-dev (= ${PROJECT_VERSION}), default-jre-headless | java-runtime-headless, liblcm-java, libjchart2d-java")
  endif()
endif()

include(CPack)
