# One GoogleTest executable per module; every *_test.cc in a module's folder belongs to
# it. Test names are discovered so ctest lists each test on its own.
include(GoogleTest)

# The tests mirror the tree: tests/<module>/ (and its subfolders) test <module>/, one
# executable per module. Each module's folder is declared for the include test too
# (cmake/Layers.cmake): a test includes what it tests, and the helpers of tests/ itself.
pitchlab_layer_check(pitchlab_tests DIRS tests)
pitchlab_layer_check(pitchlab_tests_base DIRS tests/base LAYERS pitchlab_base pitchlab_tests)
pitchlab_layer_check(pitchlab_tests_engine DIRS tests/engine LAYERS pitchlab_engine pitchlab_tests)
pitchlab_layer_check(pitchlab_tests_strategies DIRS tests/strategies
                     LAYERS pitchlab_strategies pitchlab_team_build pitchlab_tests)
pitchlab_layer_check(pitchlab_tests_optimizer DIRS tests/optimizer
                     LAYERS pitchlab_optimizer pitchlab_tests)
pitchlab_layer_check(pitchlab_tests_experiments DIRS tests/experiments
                     LAYERS pitchlab_experiment_kinds pitchlab_run_mpi pitchlab_check
                            pitchlab_scripted pitchlab_bench pitchlab_tests_strategies pitchlab_tests_engine
                            pitchlab_tests)
pitchlab_layer_check(pitchlab_tests_cli DIRS tests/cli LAYERS pitchlab_cli pitchlab_tests)
pitchlab_layer_check(pitchlab_tests_viewer DIRS tests/viewer
                     LAYERS pitchlab_viewer pitchlab_run pitchlab_tests)
pitchlab_layer_check(pitchlab_tests_fuzz DIRS tests/fuzz
                     LAYERS pitchlab_cli pitchlab_tests_engine pitchlab_tests)
pitchlab_layer_check(pitchlab_tests_benchmarks DIRS tests/benchmarks LAYERS pitchlab_cli)
function(pitchlab_add_test_module module)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*_test.cc)
  list(FILTER sources EXCLUDE REGEX "/node_modules/")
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

pitchlab_add_test_module(base pitchlab_base)
pitchlab_add_test_module(engine pitchlab_engine)
pitchlab_add_test_module(strategies pitchlab_strategies pitchlab_team_build)
pitchlab_add_test_module(optimizer pitchlab_optimizer)
pitchlab_add_test_module(experiments pitchlab_experiment_kinds pitchlab_run_mpi pitchlab_check
                         pitchlab_scripted pitchlab_bench)
pitchlab_add_test_module(cli pitchlab_cli)
pitchlab_add_test_module(viewer pitchlab_viewer pitchlab_run)

if(PITCHLAB_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# End-to-end tests run the real command line.
foreach(module experiments strategies cli viewer)
  if(TARGET ${module}_tests)
    add_dependencies(${module}_tests pitchlab)
  endif()
endforeach()

# A SimuroSot-style strategy library of our own (C, the v1.5a interface), built as a
# plain shared object so the tests can load and play it like any old team DLL.
add_library(simurosot_sample_team MODULE ${PROJECT_SOURCE_DIR}/strategies/examples/sample_team/sample_team.c)
target_include_directories(simurosot_sample_team PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(simurosot_sample_team PROPERTIES PREFIX "" OUTPUT_NAME sample_team
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The worked example of strategies/examples/ (a C++ team against the SDK), built in the
# tree too, so that the unit tests play a plugin (the out-of-tree build: below).
add_library(example_keeper_striker MODULE
            ${PROJECT_SOURCE_DIR}/strategies/examples/keeper_striker/keeper_striker.cc)
target_link_libraries(example_keeper_striker PRIVATE pitchlab::sdk)
set_target_properties(example_keeper_striker PROPERTIES PREFIX "" OUTPUT_NAME keeper_striker
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# Test teams for the loader's isolation (tests/strategies/foreign/libs/test_team.c): one small
# library per behaviour, chosen by one constant, in <build>/test_teams/team_<name>.so;
# and team_not_a_library.so, a text file. Built without sanitizers, so that a crash is
# the crash it is (a sanitizer would turn a null write into an abort).
set(PITCHLAB_TEST_TEAMS_DIR ${PROJECT_BINARY_DIR}/test_teams)
set(test_team_behaviours
    plain NONE global TEAM_GLOBAL segfault TEAM_SEGFAULT segfault_create TEAM_SEGFAULT_CREATE
    abort TEAM_ABORT exit TEAM_EXIT stack TEAM_STACK loop TEAM_LOOP slow TEAM_SLOW
    slow_segfault TEAM_SLOW_SEGFAULT
    nan TEAM_NAN no_strategy TEAM_NO_STRATEGY destroy_fclose_null TEAM_DESTROY_FCLOSE_NULL
    hog TEAM_HOG files TEAM_FILES)
set(test_team_targets "")
while(test_team_behaviours)
  list(POP_FRONT test_team_behaviours name define)
  add_library(pitchlab_test_team_${name} MODULE
              ${CMAKE_CURRENT_SOURCE_DIR}/strategies/foreign/libs/test_team.c)
  if(NOT define STREQUAL "NONE")
    target_compile_definitions(pitchlab_test_team_${name} PRIVATE ${define})
  endif()
  list(APPEND test_team_targets pitchlab_test_team_${name})
endwhile()
add_library(pitchlab_test_team_throw MODULE
            ${CMAKE_CURRENT_SOURCE_DIR}/strategies/foreign/libs/test_team_throw.cc)
list(APPEND test_team_targets pitchlab_test_team_throw)
# C++ plugins that fail (tests/strategies/foreign/libs/test_plugin.cc): plugin_<name>.so.
set(test_plugin_targets "")
foreach(behaviour plain NONE segfault PLUGIN_SEGFAULT throw PLUGIN_THROW loop PLUGIN_LOOP nan PLUGIN_NAN)
  if(behaviour MATCHES "^[a-z]")
    set(name ${behaviour})
    continue()
  endif()
  add_library(pitchlab_test_plugin_${name} MODULE
              ${CMAKE_CURRENT_SOURCE_DIR}/strategies/foreign/libs/test_plugin.cc)
  target_link_libraries(pitchlab_test_plugin_${name} PRIVATE pitchlab::sdk)
  if(NOT behaviour STREQUAL "NONE")
    target_compile_definitions(pitchlab_test_plugin_${name} PRIVATE ${behaviour})
  endif()
  # Without sanitizers, so that a crash is the crash it is (as the test teams below).
  target_compile_options(pitchlab_test_plugin_${name} PRIVATE -fno-sanitize=all)
  target_link_options(pitchlab_test_plugin_${name} PRIVATE -fno-sanitize=all)
  set_target_properties(pitchlab_test_plugin_${name} PROPERTIES PREFIX ""
                        OUTPUT_NAME plugin_${name}
                        LIBRARY_OUTPUT_DIRECTORY ${PITCHLAB_TEST_TEAMS_DIR})
  list(APPEND test_plugin_targets pitchlab_test_plugin_${name})
endforeach()
foreach(target IN LISTS test_team_targets)
  string(REPLACE "pitchlab_test_team_" "team_" output ${target})
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${target} PRIVATE -fno-sanitize=all)
  target_link_options(${target} PRIVATE -fno-sanitize=all)
  set_target_properties(${target} PROPERTIES PREFIX "" OUTPUT_NAME ${output}
                        LIBRARY_OUTPUT_DIRECTORY ${PITCHLAB_TEST_TEAMS_DIR})
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/strategies/foreign/libs/not_a_library.so.txt
               ${PITCHLAB_TEST_TEAMS_DIR}/team_not_a_library.so COPYONLY)
if(TARGET isolation_bench)
  add_dependencies(isolation_bench simurosot_sample_team example_keeper_striker)
  target_compile_definitions(isolation_bench PRIVATE
    PITCHLAB_SAMPLE_TEAM_SO="$<TARGET_FILE:simurosot_sample_team>"
    PITCHLAB_EXAMPLE_PLUGIN_SO="$<TARGET_FILE:example_keeper_striker>")
endif()
foreach(module strategies experiments cli viewer)
  if(TARGET ${module}_tests)
    add_dependencies(${module}_tests ${test_team_targets} ${test_plugin_targets}
                     simurosot_sample_team example_keeper_striker)
    target_compile_definitions(${module}_tests PRIVATE
      PITCHLAB_TEST_TEAMS_DIR="${PITCHLAB_TEST_TEAMS_DIR}"
      PITCHLAB_EXAMPLE_PLUGIN_SO="$<TARGET_FILE:example_keeper_striker>"
      PITCHLAB_SAMPLE_TEAM_SO="$<TARGET_FILE:simurosot_sample_team>")
  endif()
endforeach()

# The SDK as a user meets it: install this build into a temporary prefix, build the
# example team out of tree against it (find_package(pitchlab)), then check, play and
# tune the .so with the installed pitchlab (tests/sdk/out_of_tree.cmake).
add_test(NAME sdk_out_of_tree
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/strategies/examples/keeper_striker
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/sdk_out_of_tree
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/sdk/out_of_tree.cmake)
set_tests_properties(sdk_out_of_tree PROPERTIES TIMEOUT 120 LABELS sdk)

add_subdirectory(fuzz)
add_subdirectory(experiments/run/mpi)

# Every committed result (every results/*/ with a manifest) is verified as fishtest
# verifies its workers: every line's checksum and fields, every game's teams and seed
# against the run's schedule, and 2 games (chosen from the run's seed) played again
# (`pitchlab verify`, bounded by --games: a full replay of the largest takes minutes).
# Its games are its games.jsonl, or the games.jsonl.gz of one too large to commit plain
# (`pitchlab compress`); a folder with neither fails, saying so. A stream written before
# checksums is refused by verify ("predates checksums"); such a test is reported as
# skipped until the result is regenerated.
file(GLOB result_manifests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/results/*/manifest.json)
foreach(manifest IN LISTS result_manifests)
  get_filename_component(result_dir ${manifest} DIRECTORY)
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

# The Python package's tests (tests/python/, pytest), one ctest per file, against the
# module in the build tree. Only where the module is built (not under the sanitizers:
# cmake/Python.cmake) and pytest is installed (Debian python3-pytest).
if(PITCHLAB_PYTHON)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest"
                  RESULT_VARIABLE pytest_missing OUTPUT_QUIET ERROR_QUIET)
  if(pytest_missing)
    message(STATUS "pitchlab: Python tests not registered (apt-get install python3-pytest)")
  else()
    file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
    foreach(test_file IN LISTS python_tests)
      get_filename_component(test_name ${test_file} NAME_WE)
      add_test(NAME python_${test_name}
               COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
               WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
      set_tests_properties(python_${test_name} PROPERTIES
        LABELS python TIMEOUT 300
        ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
    endforeach()
  endif()
endif()

# Every path named in a comment or a document exists, and none is outside the
# repository (tests/docs/check_paths.py).
find_program(PITCHLAB_PYTHON3 NAMES python3)
add_test(NAME docs_paths_exist
         COMMAND ${PITCHLAB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_paths.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_paths_exist PROPERTIES LABELS docs)
# The README's main-job and test commands, .ci/run and .ci/install-deps.sh agree
# (tests/docs/check_readme_commands.py; nothing is installed).
add_test(NAME readme_commands
         COMMAND ${PITCHLAB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_readme_commands.py
                 ${PROJECT_SOURCE_DIR})
set_tests_properties(readme_commands PROPERTIES LABELS docs)

# Every C and C++ file is formatted as .clang-format says (cmake/check_format.cmake): a
# difference fails the suite, so CI fails on it.
find_program(PITCHLAB_CLANG_FORMAT NAMES clang-format clang-format-14)
add_test(NAME format_check
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DCLANG_FORMAT=${PITCHLAB_CLANG_FORMAT}
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_format.cmake)
add_test(NAME format_planted_difference
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DCLANG_FORMAT=${PITCHLAB_CLANG_FORMAT} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/format
                 -DCHECKER=${PROJECT_SOURCE_DIR}/cmake/check_format.cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/format/planted_format.cmake)
set_tests_properties(format_check format_planted_difference PROPERTIES LABELS format)
