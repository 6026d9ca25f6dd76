# In-process tests of what the CLI reads and writes: the scenario loader and the CSV trace.
# They need only herbert::sim, so they run even before the whole binary links.
herbert_test(scenario_file_tests cli scenario_def_test.cpp trace_csv_test.cpp)
target_link_libraries(scenario_file_tests PRIVATE herbert::sim)
target_include_directories(scenario_file_tests PRIVATE ${PROJECT_SOURCE_DIR})

# The built `herbert` binary, run as a separate process from the repository root.
herbert_test(cli_tests cli check_test.cpp run_test.cpp usage_test.cpp sense_test.cpp collect_start_test.cpp bench_test.cpp
             run_herbert.cpp)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json herbert::controller)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(cli_tests PRIVATE HERBERT_CLI="$<TARGET_FILE:herbert>")
add_dependencies(cli_tests herbert)

# `herbert run --video` and `herbert plot`, through the built binary; PNGs read back with cairo.
herbert_test(video_plot_tests cli video_plot_test.cpp run_herbert.cpp)
target_link_libraries(video_plot_tests PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO)
target_include_directories(video_plot_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(video_plot_tests PRIVATE HERBERT_CLI="$<TARGET_FILE:herbert>")
add_dependencies(video_plot_tests herbert)

# The MuJoCo peer (peer/) and `herbert bench-peer`, where MuJoCo is built: label bench.
if(TARGET herbert::peer)
  herbert_test(mujoco_scene_tests bench mujoco_scene_test.cpp)
  target_link_libraries(mujoco_scene_tests PRIVATE herbert::peer herbert::sim PkgConfig::URDFDOM)
  target_include_directories(mujoco_scene_tests PRIVATE ${PROJECT_SOURCE_DIR})

  herbert_test(bench_peer_tests bench bench_peer_test.cpp run_herbert.cpp)
  target_link_libraries(bench_peer_tests PRIVATE nlohmann_json::nlohmann_json)
  target_include_directories(bench_peer_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(bench_peer_tests PRIVATE HERBERT_CLI="$<TARGET_FILE:herbert>")
  add_dependencies(bench_peer_tests herbert)
endif()
