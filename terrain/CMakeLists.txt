# terrain: the ground of the simulated world beyond the plane z = 0 (boxes, a slope, rough
# ground) from a TOML file, and its heights. Pure: hexapod-sim builds ODE geoms from it
# (sim_ode/terrain_geoms.h), hexapod-view draws it (viewer/terrain_mesh.h).
add_library(hexapod_terrain STATIC terrain.cpp)
target_include_directories(hexapod_terrain PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hexapod_terrain PUBLIC hexapod_robot)

if(HEXAPOD_BUILD_TESTS)
  hexapod_add_test(NAME terrain_test SOURCES test/terrain_test.cpp LIBS hexapod_terrain)
endif()
