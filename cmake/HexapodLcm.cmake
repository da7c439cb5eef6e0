# hexapod_lcm_cpp(TARGET name PACKAGE pkg FILES a.lcm ...)
#
# Generates C++ headers from LCM types with lcm-gen and adds bounds checks to their decode
# functions (lcmtypes/guard_decode.pl: lcm-gen trusts string lengths and array counts).
# Makes two INTERFACE libraries:
#   <name>      the guarded headers: what every program includes;
#   <name>_raw  lcm-gen's output as it is, only for the test that shows why the guard exists.
# Sets <name>_HEADERS in the caller's scope: the guarded headers (what hexapod-dev installs).
find_program(HEXAPOD_PERL perl REQUIRED)
set(HEXAPOD_GUARD_DECODE ${CMAKE_CURRENT_LIST_DIR}/../lcmtypes/guard_decode.pl)

function(hexapod_lcm_cpp)
  cmake_parse_arguments(L "" "TARGET;PACKAGE" "FILES" ${ARGN})
  set(raw_dir ${CMAKE_CURRENT_BINARY_DIR}/${L_TARGET}_raw)
  set(guarded_dir ${CMAKE_CURRENT_BINARY_DIR}/${L_TARGET}_cpp)
  set(raw_headers "")
  set(guarded_headers "")
  foreach(lcm_file ${L_FILES})
    get_filename_component(type ${lcm_file} NAME_WE)
    list(APPEND raw_headers ${raw_dir}/${L_PACKAGE}/${type}.hpp)
    list(APPEND guarded_headers ${guarded_dir}/${L_PACKAGE}/${type}.hpp)
  endforeach()
  add_custom_command(
    OUTPUT ${raw_headers}
    COMMAND ${LCM_GEN} --cpp --cpp-std=c++11 --cpp-hpath ${raw_dir} ${L_FILES}
    DEPENDS ${L_FILES}
    COMMENT "lcm-gen: C++ types of ${L_PACKAGE}")
  add_custom_command(
    OUTPUT ${guarded_headers}
    COMMAND ${HEXAPOD_PERL} ${HEXAPOD_GUARD_DECODE} ${raw_dir} ${guarded_dir}
    DEPENDS ${raw_headers} ${HEXAPOD_GUARD_DECODE}
    COMMENT "guard_decode.pl: bounds checks in the decoders of ${L_PACKAGE}")
  add_custom_target(${L_TARGET}_headers DEPENDS ${guarded_headers} ${raw_headers})

  add_library(${L_TARGET} INTERFACE)
  add_dependencies(${L_TARGET} ${L_TARGET}_headers)
  target_include_directories(${L_TARGET} SYSTEM INTERFACE ${guarded_dir})
  add_library(${L_TARGET}_raw INTERFACE)
  add_dependencies(${L_TARGET}_raw ${L_TARGET}_headers)
  target_include_directories(${L_TARGET}_raw SYSTEM INTERFACE ${raw_dir})
  set(${L_TARGET}_HEADERS ${guarded_headers} PARENT_SCOPE)
endfunction()
