# foreign: teams whose code pitchlab did not compile -- SimuroSot libraries (simurosot/)
# and pitchlab's own C++ plugins (plugin/) -- each in a helper process of its own
# (host_protocol.h) or a private in-process copy. One layer over the three folders: the
# host and the loaders serve both kinds of library.
pitchlab_layer(pitchlab_foreign WHOLE_ARCHIVE
               DIRS strategies/foreign strategies/foreign/simurosot strategies/foreign/plugin
               EXCLUDE "/team_host_main\\.cc$"
               LAYERS pitchlab_strategy_core LIBS ${CMAKE_DL_LIBS})

# pitchlab-team-host: runs one team library per process (host_protocol.h), beside
# `pitchlab` in the build folder and when installed, where the loader looks for it. It
# links nothing of pitchlab but the number parser (base/parse_number.cc, no
# dependencies), so its memory limit is spent on the library.
add_executable(pitchlab-team-host ${CMAKE_CURRENT_SOURCE_DIR}/team_host_main.cc
                                  ${CMAKE_CURRENT_SOURCE_DIR}/library_entry.cc
                                  ${PROJECT_SOURCE_DIR}/base/parse_number.cc)
target_include_directories(pitchlab-team-host PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(pitchlab-team-host PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(pitchlab-team-host PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# Whatever plays team libraries needs the host built.
add_dependencies(pitchlab_foreign pitchlab-team-host)
install(TARGETS pitchlab-team-host RUNTIME DESTINATION bin)

add_subdirectory(simurosot/team_build)
