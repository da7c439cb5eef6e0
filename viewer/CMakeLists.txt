# viewer: hexapod-view, the robot in 3D from the bus (see README.md).
find_package(OpenGL REQUIRED COMPONENTS OpenGL)
pkg_check_modules(SDL2_TTF REQUIRED IMPORTED_TARGET SDL2_ttf)
pkg_check_modules(LIBPNG REQUIRED IMPORTED_TARGET libpng)

# Pure core: state fed by decoded messages, scene, camera, overlay, keys, kinematic previews.
add_library(hexapod_viewer_core STATIC
  viewer_state.cpp scene.cpp camera.cpp overlay.cpp controls.cpp preview.cpp terrain_mesh.cpp)
target_link_libraries(hexapod_viewer_core PUBLIC hexapod_robot hexapod_terrain hexapod_lcmtypes)

# PNG files (libpng) and image measures, for screenshots and their tests.
add_library(hexapod_viewer_image STATIC image.cpp)
target_include_directories(hexapod_viewer_image PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_viewer_image PUBLIC PkgConfig::LIBPNG)

add_executable(hexapod-view main.cpp viewer_app.cpp viewer_lcm.cpp renderer.cpp text_renderer.cpp)
target_link_libraries(hexapod-view PRIVATE hexapod_viewer_core hexapod_viewer_image hexapod_bus
  CLI11::CLI11 SDL2::SDL2 PkgConfig::SDL2_TTF OpenGL::GL OpenGL::GLU)
install(TARGETS hexapod-view COMPONENT station)

# Puts the robot into a preview pose through HEXAPOD_JOINT_CMD (a documentation tool).
add_executable(hexapod-pose-cmd pose_cmd_main.cpp)
target_link_libraries(hexapod-pose-cmd PRIVATE hexapod_viewer_core hexapod_bus CLI11::CLI11)

if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME viewer_state_test SOURCES test/viewer_state_test.cpp LIBS hexapod_viewer_core)
  hexapod_add_test(NAME scene_test SOURCES test/scene_test.cpp LIBS hexapod_viewer_core)
  hexapod_add_test(NAME terrain_mesh_test SOURCES test/terrain_mesh_test.cpp LIBS hexapod_viewer_core)
  hexapod_add_test(NAME camera_test SOURCES test/camera_test.cpp LIBS hexapod_viewer_core)
  hexapod_add_test(NAME overlay_test SOURCES test/overlay_test.cpp LIBS hexapod_viewer_core)
  hexapod_add_test(NAME controls_test SOURCES test/controls_test.cpp LIBS hexapod_viewer_core)
  hexapod_add_test(NAME preview_test SOURCES test/preview_test.cpp LIBS hexapod_viewer_core)
  hexapod_add_test(NAME image_test SOURCES test/image_test.cpp LIBS hexapod_viewer_image)
  # The real binary under Xvfb against messages published on the bus.
  hexapod_add_test(NAME hexapod_view_test SOURCES test/hexapod_view_test.cpp
    LIBS hexapod_viewer_core hexapod_viewer_image hexapod_bus hexapod_test_support NETNS TIMEOUT 240)
  add_dependencies(hexapod_view_test hexapod-view)
  hexapod_add_test(NAME pose_cmd_test SOURCES test/pose_cmd_test.cpp
    LIBS hexapod_viewer_core hexapod_bus NETNS TIMEOUT 60)
  add_dependencies(pose_cmd_test hexapod-pose-cmd)
  # The player drives the real controller and simulator (lockstep) into a tilt.
endif()
