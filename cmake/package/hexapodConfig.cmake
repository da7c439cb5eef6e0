# find_package(hexapod): the hexapod's message types for a program of your own that talks to
# the robot over LCM (Debian package hexapod-dev).
#
#   find_package(hexapod REQUIRED)
#   target_link_libraries(my_program PRIVATE hexapod::lcmtypes)   # LCM itself comes along
#
#   #include <hexapod/channels.h>      // hexapod::channels::kJointCmd, ... (the channel names)
#   #include <hexapod/joint_cmd_t.hpp> // one header per message type (lcm-gen, with bounds checks)
#
# HEXAPOD_TYPES_JAR names the same types for Java (lcm-spy, your own Java programs), when
# installed.
include(CMakeFindDependencyMacro)
find_dependency(PkgConfig)
pkg_check_modules(HEXAPOD_LCM REQUIRED IMPORTED_TARGET lcm)

get_filename_component(_hexapod_prefix "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)
if(NOT TARGET hexapod::lcmtypes)
  add_library(hexapod::lcmtypes INTERFACE IMPORTED)
  set_target_properties(hexapod::lcmtypes PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${_hexapod_prefix}/include"
    INTERFACE_LINK_LIBRARIES PkgConfig::HEXAPOD_LCM)
endif()
if(EXISTS "${_hexapod_prefix}/share/java/hexapod_lcmtypes.jar")
  set(HEXAPOD_TYPES_JAR "${_hexapod_prefix}/share/java/hexapod_lcmtypes.jar")
endif()
unset(_hexapod_prefix)
