# Herbert's senses (issue 3): the numbers behind the report's sensor figures, each with its
# expected value and tolerance beside it.
herbert_test(sensors_tests sensors
  ir_ring_test.cpp
  hand_sensors_test.cpp
  compass_test.cpp
  sensor_set_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/sim/sim_fixtures.cpp)
target_link_libraries(sensors_tests PRIVATE herbert::sim)
target_include_directories(sensors_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim)
