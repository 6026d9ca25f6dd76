# The report's experiments as seeded batches of the built `herbert` (label regression): each
# asserts the report's success rate lies within the simulated rate's Wilson 95% interval or
# below it.
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
herbert_test(regression_tests regression experiment_regression_test.cpp
             ${PROJECT_SOURCE_DIR}/tests/batch/batch_cli.cpp ${PROJECT_SOURCE_DIR}/tests/cli/run_herbert.cpp)
target_link_libraries(regression_tests PRIVATE PkgConfig::SQLITE3 herbert::batch)
target_include_directories(regression_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(regression_tests PRIVATE HERBERT_CLI="$<TARGET_FILE:herbert>")
add_dependencies(regression_tests herbert)
