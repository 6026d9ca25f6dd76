# Issue 9's determinism matrix through the built `herbert` binary: the whole loop's trace across
# processes, worker counts, Open MPI ranks, replays alone and filming.
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
herbert_test(determinism_tests determinism determinism_matrix_test.cpp ${PROJECT_SOURCE_DIR}/tests/batch/batch_cli.cpp
             ${PROJECT_SOURCE_DIR}/tests/cli/run_herbert.cpp)
target_link_libraries(determinism_tests PRIVATE PkgConfig::SQLITE3 nlohmann_json::nlohmann_json)
target_include_directories(determinism_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(determinism_tests PRIVATE HERBERT_CLI="$<TARGET_FILE:herbert>")
add_dependencies(determinism_tests herbert)
