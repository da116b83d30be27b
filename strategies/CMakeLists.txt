# strategies: everything that plays. Each strategy registers itself by name in its own
# .cc file; the library is linked whole (WHOLE_ARCHIVE) so the linker cannot drop those
# self-registration objects (the trap OpenSpiel avoids with OBJECT libraries).
pitchlab_layer(pitchlab_strategies WHOLE_ARCHIVE
               DIRS strategies strategies/skills strategies/principle strategies/baselines
                    strategies/simurosot strategies/simurosot_default
               EXCLUDE "/team_host_main\\.cc$"
               LAYERS pitchlab_engine pitchlab_base
               LIBS tomlplusplus::tomlplusplus ${CMAKE_DL_LIBS})

# pitchlab-team-host: runs one SimuroSot library per process (strategies/simurosot/
# host_protocol.h), beside `pitchlab` in the build folder and when installed, where
# the loader looks for it. It links nothing of pitchlab, so its memory limit is spent
# on the library.
add_executable(pitchlab-team-host ${CMAKE_CURRENT_SOURCE_DIR}/simurosot/team_host_main.cc)
target_include_directories(pitchlab-team-host PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(pitchlab-team-host PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(pitchlab-team-host PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Whatever plays SimuroSot libraries needs the host built.
add_dependencies(pitchlab_strategies pitchlab-team-host)
install(TARGETS pitchlab-team-host RUNTIME DESTINATION bin)
