# cli: the `pitchlab` command line, one file per command, on top of everything.
pitchlab_layer(pitchlab_cli DIRS experiments/commands EXCLUDE "/main\\.cc$"
               LAYERS pitchlab_kinds pitchlab_viewer pitchlab_cluster LIBS CLI11::CLI11 fmt::fmt)

# The SimuroSot sources kit (strategies/simurosot/sdk/) embedded for `pitchlab simurosot
# build`, as the generated header pitchlab_sdk_assets.h in the build tree.
set(PITCHLAB_SDK_DIR ${PROJECT_SOURCE_DIR}/strategies/simurosot/sdk)
set(PITCHLAB_SDK_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/pitchlab_sdk_assets.h)
file(GLOB PITCHLAB_SDK_FILES CONFIGURE_DEPENDS ${PITCHLAB_SDK_DIR}/*.h)
add_custom_command(
  OUTPUT ${PITCHLAB_SDK_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PITCHLAB_SDK_HEADER} -DSDK=${PITCHLAB_SDK_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_sdk.cmake
  DEPENDS ${PITCHLAB_SDK_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_sdk.cmake
  COMMENT "Embedding the SimuroSot sources kit")
target_sources(pitchlab_cli PRIVATE ${PITCHLAB_SDK_HEADER})
target_compile_definitions(pitchlab_cli PRIVATE PITCHLAB_VERSION="${PROJECT_VERSION}")
target_include_directories(pitchlab_cli PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(pitchlab ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
target_link_libraries(pitchlab PRIVATE pitchlab_cli)
set_target_properties(pitchlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS pitchlab RUNTIME DESTINATION bin)  # with pitchlab-team-host beside it
