# The colony architecture: timing diagrams of the report's figures as tick-by-tick assertions.
herbert_test(controller_tests controller
  board_clock_test.cpp
  colony_test.cpp
  hand_test.cpp
  module_test.cpp
  monostable_test.cpp
  nodes_test.cpp
  two_wire_test.cpp
  wire_test.cpp
  wiring_print_test.cpp
  wiring_test.cpp)
target_link_libraries(controller_tests PRIVATE herbert::controller)
