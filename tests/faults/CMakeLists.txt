# Injected faults (a scenario's `faults:` block): each kind has its effect, and a trial with it
# still ends cleanly with a recorded outcome (the built `herbert run`, result.json read back).
herbert_test(fault_tests faults
  sensor_fault_test.cpp
  wire_noise_test.cpp
  fault_trial_test.cpp
  fault_scenario_test.cpp
  fault_run_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/sim/sim_fixtures.cpp
  ${PROJECT_SOURCE_DIR}/tests/cli/run_herbert.cpp)
target_include_directories(fault_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim ${PROJECT_SOURCE_DIR})
target_link_libraries(fault_tests PRIVATE herbert::sim herbert::controller nlohmann_json::nlohmann_json)
target_compile_definitions(fault_tests PRIVATE HERBERT_CLI="$<TARGET_FILE:herbert>")
add_dependencies(fault_tests herbert)
