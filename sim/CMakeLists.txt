# herbert::body_interface: the plain structs the brain and the body share (no dependencies).
add_library(herbert_body_interface INTERFACE)
target_include_directories(herbert_body_interface INTERFACE ${PROJECT_SOURCE_DIR})
add_library(herbert::body_interface ALIAS herbert_body_interface)

# herbert::sim: the world, the robot's hardware and senses (sensors/), the stepping loop and
# the scenario runner.
file(GLOB herbert_sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${PROJECT_SOURCE_DIR}/sensors/*.cpp)
add_library(herbert_sim STATIC ${herbert_sim_sources})
add_library(herbert::sim ALIAS herbert_sim)
target_include_directories(herbert_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(herbert_sim
  PUBLIC herbert::body_interface herbert::controller Eigen3::Eigen PkgConfig::BULLET yaml-cpp
  PRIVATE PkgConfig::URDFDOM PkgConfig::TINYXML PkgConfig::XXHASH PkgConfig::CAIRO assimp::assimp herbert::warnings)
if(TARGET herbert::render)
  target_link_libraries(herbert_sim PUBLIC herbert::render)
endif()
