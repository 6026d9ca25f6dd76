include(GoogleTest)

# herbert_test(NAME LABEL src...): one GoogleTest executable whose tests run from the repo root.
function(herbert_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main GTest::gmock herbert::warnings)
  target_compile_definitions(${name} PRIVATE HERBERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             HERBERT_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} PROPERTIES LABELS ${label}
                       DISCOVERY_TIMEOUT 60)
endfunction()

# Which tests/ folders to build: every one unless -DHERBERT_TEST_AREAS=... says otherwise (not a
# cached default, so that a build directory made before a folder was added still builds it).
if(NOT HERBERT_TEST_AREAS)
  set(HERBERT_TEST_AREAS "sim;world;cli;controller;sensors;striper;render;colony;fuzz;batch;report;regression;determinism;soak;faults")
endif()
foreach(area ${HERBERT_TEST_AREAS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
