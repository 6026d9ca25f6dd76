herbert_test(render_tests render render_test.cpp view_volume_test.cpp)
target_link_libraries(render_tests PRIVATE herbert::render)

# The H.264 writer and the trial's video recorder, checked by decoding what they wrote; two GL
# contexts on one thread.
herbert_test(video_tests render video_encoder_test.cpp video_recorder_test.cpp video_decode.cpp gl_context_test.cpp)
target_link_libraries(video_tests PRIVATE herbert::sim PkgConfig::AVFORMAT PkgConfig::AVCODEC PkgConfig::SWSCALE
                      PkgConfig::AVUTIL)
target_include_directories(video_tests PRIVATE ${PROJECT_SOURCE_DIR})

# The benchmark (not a test): frames rendered per wall second per camera, and how much a
# filmed smoke run slows down.
add_executable(video_bench video_bench.cpp)
target_compile_definitions(video_bench PRIVATE HERBERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(video_bench PRIVATE herbert::sim herbert::warnings)
