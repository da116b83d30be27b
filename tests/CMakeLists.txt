# One GoogleTest executable per module; every *_test.cc in a module's folder belongs to
# it. Test names are discovered so ctest lists each test on its own.
include(GoogleTest)

function(pitchlab_add_test_module module)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cc)
  if(NOT sources)
    return()
  endif()
  add_executable(${module}_tests ${sources})
  pitchlab_layer_links(layers ${ARGN})
  target_link_libraries(${module}_tests PRIVATE ${layers} GTest::gtest GTest::gtest_main)
  target_include_directories(${module}_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${module}_tests PRIVATE
    PITCHLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PITCHLAB_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${module}_tests DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS ${module})
endfunction()

pitchlab_add_test_module(engine pitchlab_engine)
pitchlab_add_test_module(strategies pitchlab_strategies)
pitchlab_add_test_module(optimizer pitchlab_optimizer)
pitchlab_add_test_module(experiments pitchlab_cli)

if(PITCHLAB_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# End-to-end tests run the real command line.
if(TARGET experiments_tests)
  add_dependencies(experiments_tests pitchlab)
endif()

# A SimuroSot-style strategy library of our own (C, the v1.5a interface), built as a
# plain shared object so the tests can load and play it like any old team DLL.
add_library(simurosot_sample_team MODULE ${PROJECT_SOURCE_DIR}/strategies/plugins/sample_team.c)
target_include_directories(simurosot_sample_team PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(simurosot_sample_team PROPERTIES PREFIX "" OUTPUT_NAME sample_team
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
if(TARGET strategies_tests)
  add_dependencies(strategies_tests simurosot_sample_team)
  target_compile_definitions(strategies_tests PRIVATE
    PITCHLAB_SAMPLE_TEAM_SO="$<TARGET_FILE:simurosot_sample_team>")
endif()

add_subdirectory(fuzz)

# Every committed result whose games are committed is verified as fishtest verifies its
# workers: every line's checksum and fields, and 2 games (chosen from the run's seed)
# played again (`pitchlab verify`). A stream written before checksums is refused by
# verify ("predates checksums"); such a test is reported as skipped until the result
# is regenerated.
file(GLOB result_streams CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/results/*/games.jsonl)
foreach(stream IN LISTS result_streams)
  get_filename_component(result_dir ${stream} DIRECTORY)
  get_filename_component(result_name ${result_dir} NAME)
  add_test(NAME verify_results_${result_name}
           COMMAND pitchlab verify ${result_dir} --games 2 --threads 2)
  set_tests_properties(verify_results_${result_name} PROPERTIES
    LABELS verify SKIP_REGULAR_EXPRESSION "predates checksums" TIMEOUT 300)
endforeach()

# The include test: every #include of the code stays within its declared layers
# (cmake/Layers.cmake), and the checker does catch a planted violation.
add_subdirectory(layers)

# The replay viewer's browser test (headless chromium driven by playwright-core).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/viewer/CMakeLists.txt)
  add_subdirectory(viewer)
endif()
