add_library(lc3sim_fuzz_targets STATIC fuzz_targets.cpp)
target_link_libraries(lc3sim_fuzz_targets PUBLIC lc3sim::scenario lc3sim::sim lc3sim::urdf
  lc3sim::metrics lc3sim::batch lc3sim::gate)
target_include_directories(lc3sim_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR}/test)
target_compile_definitions(lc3sim_fuzz_targets PRIVATE LC3SIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
lc3sim_warnings(lc3sim_fuzz_targets)

lc3sim_test(fuzz_corpus_test
  SOURCES fuzz_corpus_test.cpp
  DEPENDS lc3sim_fuzz_targets)

# libFuzzer executables (clang only): scripts/fuzz.sh configures build-fuzz with them.
if(LC3SIM_BUILD_FUZZERS)
  foreach(target Scenario Urdf MetricsJson BatchJson BaselineJson)
    string(TOLOWER ${target} name)
    add_executable(${name}_fuzzer libfuzzer_main.cpp)
    target_compile_definitions(${name}_fuzzer PRIVATE LC3SIM_FUZZ_TARGET=Fuzz${target})
    target_link_libraries(${name}_fuzzer PRIVATE lc3sim_fuzz_targets)
    target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
