# herbert::render: a small off-screen renderer on OSMesa (no display, no GPU): meshes, materials,
# pinhole cameras; reads back colour, depth and per-pixel world position, normal and object.
# It draws a plain scene description and knows nothing of Bullet (the striper mirrors the world
# into it, sensors/striper_scene.hpp). The GL is 2.1-level (VBOs, GLSL 1.20, FBOs) so it can move
# to EGL surfaceless later (shared/bullet-notes.md: OSMesa is gone from recent Mesa).
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET libpng)
file(GLOB herbert_render_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(herbert_render STATIC ${herbert_render_sources})
add_library(herbert::render ALIAS herbert_render)
target_include_directories(herbert_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(herbert_render PUBLIC Eigen3::Eigen PRIVATE PkgConfig::OSMESA PkgConfig::PNG assimp::assimp herbert::warnings
  PkgConfig::AVFORMAT PkgConfig::AVCODEC PkgConfig::SWSCALE PkgConfig::AVUTIL)
