herbert_test(sim_tests sim
  robot_description_test.cpp
  bad_numbers_test.cpp
  urdf_encoding_test.cpp
  robot_body_test.cpp
  arm_test.cpp
  grasp_test.cpp
  base_drive_test.cpp
  scheduler_test.cpp
  physics_health_test.cpp
  physics_world_test.cpp
  trial_test.cpp
  start_clearance_test.cpp
  sim_fixtures.cpp)
target_link_libraries(sim_tests PRIVATE herbert::sim)

# The committed URDF is exactly what its generator writes from herbert_dims.py.
add_test(NAME HerbertUrdfMatchesItsGenerator
  COMMAND sh -c "python3 ${PROJECT_SOURCE_DIR}/models/tools/make_herbert_urdf.py $1 && cmp $1 ${PROJECT_SOURCE_DIR}/models/herbert.urdf"
          sh ${CMAKE_CURRENT_BINARY_DIR}/herbert.generated.urdf)
set_tests_properties(HerbertUrdfMatchesItsGenerator PROPERTIES LABELS sim)
