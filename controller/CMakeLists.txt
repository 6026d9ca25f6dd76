# herbert::controller: the colony architecture of report chapter 2 (wires, packets, modules,
# suppressor and inhibitor nodes, boards, levels of competence) and Herbert's behaviors.
# It sees only the body interface: no Bullet, no OSMesa, no files, no wall clock.
file(GLOB_RECURSE herbert_controller_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(herbert_controller STATIC ${herbert_controller_sources})
add_library(herbert::controller ALIAS herbert_controller)
target_include_directories(herbert_controller PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(herbert_controller PUBLIC herbert::body_interface PRIVATE herbert::warnings)
