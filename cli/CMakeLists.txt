# cli: the `pitchlab` command line, one file per command, on top of everything.
pitchlab_layer(pitchlab_cli WHOLE_ARCHIVE DIRS cli EXCLUDE "/main\\.cc$"
               LAYERS pitchlab_experiment_kinds pitchlab_viewer pitchlab_run_mpi pitchlab_check
                      pitchlab_scripted pitchlab_bench pitchlab_team_build
               LIBS CLI11::CLI11 fmt::fmt)
target_compile_definitions(pitchlab_cli PRIVATE PITCHLAB_VERSION="${PROJECT_VERSION}")

add_executable(pitchlab ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
pitchlab_layer_links(cli_links pitchlab_cli)  # whole: the commands register themselves
target_link_libraries(pitchlab PRIVATE ${cli_links})
set_target_properties(pitchlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS pitchlab RUNTIME DESTINATION bin)  # with pitchlab-team-host beside it
