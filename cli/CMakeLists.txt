# herbert: the command line. `herbert run` runs one scenario and writes its results,
# `herbert check` validates robot, world and scenario files, `herbert batch` runs many (batch/).
file(GLOB herbert_cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# `herbert bench-peer` steps the scene in MuJoCo too (peer/), built only where MuJoCo is.
if(NOT TARGET herbert::peer)
  list(FILTER herbert_cli_sources EXCLUDE REGEX "/bench_peer_[a-z_]+\\.cpp$")
endif()
add_executable(herbert ${herbert_cli_sources})
# cairo (found at the top) draws `herbert sensor-pictures` and `herbert plot`.
target_link_libraries(herbert PRIVATE herbert::sim herbert::batch herbert::controller CLI11::CLI11 nlohmann_json::nlohmann_json PkgConfig::CAIRO herbert::warnings)
if(TARGET herbert::peer)
  target_link_libraries(herbert PRIVATE herbert::peer)
  target_compile_definitions(herbert PRIVATE HERBERT_HAVE_MUJOCO)
endif()
