# The world files: loading and checking (world_def), walls and doorways, drawn placements,
# and the Bullet world built from them (world_build).
herbert_test(world_tests world
  world_files_test.cpp
  wall_plan_test.cpp
  world_errors_test.cpp
  placement_test.cpp
  world_build_test.cpp
  mesh_files_test.cpp)
target_link_libraries(world_tests PRIVATE herbert::sim)
