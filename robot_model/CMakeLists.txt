# hexapod_robot: the robot description and the Table I kinematics, shared by every process.
# Pure: no clock, no socket, no global state.
# toml_reader.cpp: typed TOML getters whose errors name the file, key and value (robot
# description, sim config, teleop mapping); the only file here that includes toml++.
# data_files.cpp: where the shipped data files are (next to the program, share/hexapod/).
# urdf.cpp: the description as URDF (hexapod-kin urdf).
add_library(hexapod_robot SHARED description.cpp kinematics.cpp toml_reader.cpp data_files.cpp
  urdf.cpp)
target_include_directories(hexapod_robot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_robot PUBLIC Eigen3::Eigen PRIVATE tomlplusplus::tomlplusplus)
install(TARGETS hexapod_robot LIBRARY DESTINATION ${HEXAPOD_INSTALL_LIBDIR} COMPONENT common)

if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME description_test SOURCES test/description_test.cpp LIBS hexapod_robot)
  hexapod_add_test(NAME kinematics_test SOURCES test/kinematics_test.cpp LIBS hexapod_robot)
  hexapod_add_test(NAME toml_reader_test SOURCES test/toml_reader_test.cpp LIBS hexapod_robot)
  hexapod_add_test(NAME number_text_test SOURCES test/number_text_test.cpp LIBS hexapod_robot)
endif()

# hexapod-kin urdf against urdfdom (check_urdf, the C++ parser) and orocos-kdl's FK.
if(HEXAPOD_BUILD_TESTS)
  find_package(urdfdom REQUIRED)
  find_package(orocos_kdl REQUIRED)
  hexapod_add_test(NAME urdf_test SOURCES test/urdf_test.cpp
    LIBS hexapod_robot urdfdom::urdfdom_model ${orocos_kdl_LIBRARIES} nlohmann_json::nlohmann_json)
  target_include_directories(urdf_test SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS} ${orocos_kdl_INCLUDE_DIRS})
  add_dependencies(urdf_test hexapod-kin)
endif()
