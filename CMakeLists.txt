cmake_minimum_required(VERSION 3.25)
project(herbert VERSION 0.1 LANGUAGES C CXX)

# Herbert: a physics simulation of Connell's can-collecting robot (MIT AI-TR 1151, 1989).

option(HERBERT_WERROR "Treat compiler warnings as errors (the test build)" OFF)
option(HERBERT_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

find_package(PkgConfig REQUIRED)
# Double-precision Bullet: ray casts within 0.6 mm of exact (see shared/bullet-notes.md).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# cairo draws pictures, plots and video overlays (libcairo2-dev).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
# Debian's ffmpeg libraries write `herbert run --video` (H.264 through libx264).
pkg_check_modules(AVFORMAT REQUIRED IMPORTED_TARGET libavformat)
pkg_check_modules(AVCODEC REQUIRED IMPORTED_TARGET libavcodec)
pkg_check_modules(SWSCALE REQUIRED IMPORTED_TARGET libswscale)
pkg_check_modules(AVUTIL REQUIRED IMPORTED_TARGET libavutil)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)

# Warnings for every project target; no FMA contraction so traces are bit-identical across builds.
# GCC 12's -Wrestrict misfires on std::string concatenation at -O2 (GCC bug 105329), so it is off.
add_library(herbert_warnings INTERFACE)
target_compile_options(herbert_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict> -ffp-contract=off
  $<$<BOOL:${HERBERT_WERROR}>:-Werror>)
add_library(herbert::warnings ALIAS herbert_warnings)

# ASan + UBSan on everything built here (scripts/sanitize.sh: clang, build-asan/). Under clang
# the code is also coverage-instrumented so the libFuzzer targets of tests/fuzz can steer.
option(HERBERT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(HERBERT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
                      $<$<CXX_COMPILER_ID:Clang>:-fsanitize=fuzzer-no-link>)
  add_link_options(-fsanitize=address,undefined)
endif()

if(EXISTS ${PROJECT_SOURCE_DIR}/render/CMakeLists.txt)
  add_subdirectory(render)
endif()
# The brain first: the world (sim/) drives it through the body interface.
add_subdirectory(controller)
add_subdirectory(sim)
# batch/ (many trials in worker processes or MPI ranks) and peer/ (the scene in MuJoCo, for
# `herbert bench-peer`) before the command line that runs them.
foreach(part batch peer cli)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

if(HERBERT_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
