# herbert: the command line. `herbert run` runs one scenario and writes its results,
# `herbert check` validates robot, world and scenario files.
add_executable(herbert main.cpp run_command.cpp check_command.cpp)
target_link_libraries(herbert PRIVATE herbert::sim CLI11::CLI11 nlohmann_json::nlohmann_json herbert::warnings)
