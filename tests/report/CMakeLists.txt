# The built `herbert` binary's batch figures (plot-batch) and report page (report --html) on
# small batches of tests/data/report/; PNGs read back with cairo, the page opened in headless
# Chromium (Debian's chromium package).
herbert_test(report_cli_tests report plot_batch_test.cpp report_html_test.cpp report_support.cpp
             ${PROJECT_SOURCE_DIR}/tests/cli/run_herbert.cpp)
target_link_libraries(report_cli_tests PRIVATE nlohmann_json::nlohmann_json PkgConfig::CAIRO)
target_include_directories(report_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(report_cli_tests PRIVATE HERBERT_CLI="$<TARGET_FILE:herbert>")
add_dependencies(report_cli_tests herbert)
