# herbert::batch in-process: the Wilson interval and the results database.
herbert_test(batch_unit_tests batch wilson_interval_test.cpp results_db_test.cpp path_spread_test.cpp)
target_link_libraries(batch_unit_tests PRIVATE herbert::batch)

# The built `herbert` binary's batch, merge, report and ablate commands, and mpirun on localhost;
# the databases they write are read back with SQLite.
pkg_check_modules(SQLITE3 REQUIRED IMPORTED_TARGET sqlite3)
herbert_test(batch_cli_tests batch batch_test.cpp batch_faults_test.cpp shard_mpi_test.cpp report_ablate_test.cpp
             batch_cli.cpp ${PROJECT_SOURCE_DIR}/tests/cli/run_herbert.cpp)
# herbert::batch for the Wilson interval the summary and report must state.
target_link_libraries(batch_cli_tests PRIVATE PkgConfig::SQLITE3 herbert::batch)
target_include_directories(batch_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(batch_cli_tests PRIVATE HERBERT_CLI="$<TARGET_FILE:herbert>")
add_dependencies(batch_cli_tests herbert)
