# The colony architecture and the behaviors: timing diagrams of the report's figures as
# tick-by-tick assertions, and synthetic sensor streams for each behavior.
file(GLOB_RECURSE controller_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
herbert_test(controller_tests controller ${controller_test_sources})
target_link_libraries(controller_tests PRIVATE herbert::controller)
