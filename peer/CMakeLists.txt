# herbert::peer: Herbert's scene in MuJoCo (Debian's libmujoco-dev, 2.2), the peer engine of
# `herbert bench-peer`. Without the package the rest builds and that command is left out.
# Found by hand: Debian's mujocoConfig.cmake names /usr/include/libqhull_r/, which only the
# unrelated libqhull-dev installs, and so fails to configure without it.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(MUJOCO_LIBRARY mujoco)
if(NOT MUJOCO_INCLUDE_DIR OR NOT MUJOCO_LIBRARY)
  message(WARNING "MuJoCo not found (Debian package libmujoco-dev, in scripts/packages.txt): "
                  "`herbert bench-peer` and its tests are not built")
  return()
endif()
message(STATUS "MuJoCo: ${MUJOCO_LIBRARY}")
add_library(herbert_mujoco INTERFACE)
target_include_directories(herbert_mujoco INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(herbert_mujoco INTERFACE ${MUJOCO_LIBRARY})
add_library(herbert_peer STATIC mujoco_scene.cpp ring_rays.cpp scene_of_trial.cpp)
add_library(herbert::peer ALIAS herbert_peer)
target_include_directories(herbert_peer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(herbert_peer PUBLIC herbert::sim PRIVATE herbert_mujoco PkgConfig::TINYXML PkgConfig::URDFDOM herbert::warnings)
