herbert_test(striper_tests striper
  striper_rig.cpp
  lovp_test.cpp
  striper_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/sim/sim_fixtures.cpp)
target_include_directories(striper_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim)
target_link_libraries(striper_tests PRIVATE herbert::sim herbert::controller)

# The benchmark (not a test): cost of one sweep, real-time factor with the striper on and off.
add_executable(striper_bench striper_bench.cpp striper_rig.cpp ${PROJECT_SOURCE_DIR}/tests/sim/sim_fixtures.cpp)
target_include_directories(striper_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim)
target_compile_definitions(striper_bench PRIVATE HERBERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(striper_bench PRIVATE herbert::sim herbert::controller herbert::warnings)
