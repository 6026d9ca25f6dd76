herbert_test(sim_tests sim
  robot_description_test.cpp
  robot_body_test.cpp
  arm_test.cpp
  grasp_test.cpp
  base_drive_test.cpp
  scheduler_test.cpp
  physics_health_test.cpp
  trial_test.cpp
  sim_fixtures.cpp)
target_link_libraries(sim_tests PRIVATE herbert::sim)
