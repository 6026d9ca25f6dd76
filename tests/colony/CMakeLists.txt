# The colony driving the simulated body: the striper's space tables measured on the robot, and
# the closed loops of issue 5 (label controller, as the issue names them).
herbert_test(colony_tests controller
  closed_loop_test.cpp
  trial_judge_test.cpp
  sensor_adapter_test.cpp
  workspace_calibration_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/striper/striper_rig.cpp
  ${PROJECT_SOURCE_DIR}/tests/sim/sim_fixtures.cpp)
target_include_directories(colony_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim ${PROJECT_SOURCE_DIR}/tests/striper)
target_link_libraries(colony_tests PRIVATE herbert::sim herbert::controller)
