# Fuzzing the loaders (issue 9): the URDF, world, scenario and mesh inputs a user hands us.
# Every build replays the committed corpora (tests/data/fuzz/<target>/, the seeds, and
# tests/data/fuzz/regressions/<target>/, every crash the fuzzers found) through the loaders.
# A clang build with HERBERT_SANITIZE (scripts/sanitize.sh) also builds one libFuzzer target
# per loader and runs each for a bounded time under ASan and UBSan (CTest label `fuzz`).
add_library(herbert_fuzz_inputs STATIC fuzz_inputs.cpp)
target_link_libraries(herbert_fuzz_inputs PUBLIC herbert::sim herbert::render PRIVATE herbert::warnings)
target_include_directories(herbert_fuzz_inputs PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(herbert_fuzz_inputs PRIVATE HERBERT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

herbert_test(fuzz_corpus_tests fuzz corpus_replay_test.cpp)
target_link_libraries(fuzz_corpus_tests PRIVATE herbert_fuzz_inputs)

# Seconds and inputs each fuzz run may take: bounded so the label fits in CI (chosen: 20 s
# each, 4 targets, about 40 s on 2 cores). Override for a longer hunt.
set(HERBERT_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under ctest -L fuzz")
set(HERBERT_FUZZ_RUNS 200000 CACHE STRING "Inputs each fuzz target tries at most under ctest -L fuzz")
# libFuzzer's random seed (chosen: 1). Fixed, so that the suite's fuzz runs try inputs in the same
# order on every machine (how many they reach in the time still depends on its speed); set 0 for
# a hunt seeded from the clock.
set(HERBERT_FUZZ_SEED 1 CACHE STRING "libFuzzer -seed for ctest -L fuzz (0: from the clock)")

if(HERBERT_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  foreach(target urdf world scenario mesh)
    string(SUBSTRING ${target} 0 1 first)
    string(TOUPPER ${first} first)
    string(SUBSTRING ${target} 1 -1 rest)
    add_executable(fuzz_${target} fuzz_target.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE HERBERT_FUZZ_TARGET=${first}${rest})
    target_link_libraries(fuzz_${target} PRIVATE herbert_fuzz_inputs herbert::warnings)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    # New inputs go to the build tree's corpus (the first directory); the committed ones are
    # only read. A crash leaves its input in fuzz-artifacts/<target>/ to be added to the
    # regressions.
    set(work ${PROJECT_BINARY_DIR}/fuzz-corpus/${target})
    set(artifacts ${PROJECT_BINARY_DIR}/fuzz-artifacts/${target}/)
    file(MAKE_DIRECTORY ${work} ${artifacts})
    set(corpora ${work} ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${target})
    if(EXISTS ${PROJECT_SOURCE_DIR}/tests/data/fuzz/regressions/${target})
      list(APPEND corpora ${PROJECT_SOURCE_DIR}/tests/data/fuzz/regressions/${target})
    endif()
    add_test(NAME fuzz_${target}
             COMMAND fuzz_${target} -seed=${HERBERT_FUZZ_SEED} -max_total_time=${HERBERT_FUZZ_SECONDS} -runs=${HERBERT_FUZZ_RUNS}
                     -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix=${artifacts}
                     ${corpora})
    set_tests_properties(fuzz_${target} PROPERTIES LABELS fuzz TIMEOUT 300)
  endforeach()
endif()
