# The soak (batch/soak.hpp): its verdict in-process, and its short form through `herbert soak`.
herbert_test(soak_unit_tests soak soak_verdict_test.cpp)
target_link_libraries(soak_unit_tests PRIVATE herbert::batch)
herbert_test(soak_cli_tests soak soak_cli_test.cpp ${PROJECT_SOURCE_DIR}/tests/cli/run_herbert.cpp)
target_link_libraries(soak_cli_tests PRIVATE nlohmann_json::nlohmann_json)
target_include_directories(soak_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(soak_cli_tests PRIVATE HERBERT_CLI="$<TARGET_FILE:herbert>")
add_dependencies(soak_cli_tests herbert)
