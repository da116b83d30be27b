# The input fuzzer: mutated configs, strategy specs, params files, replays and stream
# records, each of which must give a result or a clean error (never a crash, a hang or
# a raw library exception). ctest runs it for a fixed count with a fixed seed, so it is
# deterministic and bounded; run it by hand with more iterations to search further:
#   build/release/tests/fuzz/input_fuzz --iterations 100000 --seed 7
add_executable(input_fuzz input_fuzz.cc fuzz_targets.cc)
pitchlab_layer_links(fuzz_layers pitchlab_cli)
target_link_libraries(input_fuzz PRIVATE ${fuzz_layers})
target_include_directories(input_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(input_fuzz PRIVATE PITCHLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              PITCHLAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
add_test(NAME fuzz_inputs
         COMMAND input_fuzz --iterations 1500 --seed 1 --work ${PROJECT_BINARY_DIR}/test_tmp/fuzz)
set_tests_properties(fuzz_inputs PROPERTIES LABELS fuzz TIMEOUT 120)
