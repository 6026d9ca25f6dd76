# herbert: the command line. `herbert run` runs one scenario and writes its results,
# `herbert check` validates robot, world and scenario files.
file(GLOB herbert_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(herbert ${herbert_cli_sources})
target_link_libraries(herbert PRIVATE herbert::sim CLI11::CLI11 nlohmann_json::nlohmann_json herbert::warnings)
