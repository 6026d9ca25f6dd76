herbert_test(render_tests render render_test.cpp)
target_link_libraries(render_tests PRIVATE herbert::render)
