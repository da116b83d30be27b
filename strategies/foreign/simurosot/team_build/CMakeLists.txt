# team_build: `pitchlab simurosot build`, the kit that compiles a SimuroSot team's sources
# unchanged into a library (team_build.h). Knows the base only: it runs compilers.
pitchlab_layer(pitchlab_team_build DIRS strategies/foreign/simurosot/team_build
               LAYERS pitchlab_base LIBS fmt::fmt)

# The sources kit (../sdk/) embedded as the generated header pitchlab_sdk_assets.h.
set(PITCHLAB_SDK_DIR ${PROJECT_SOURCE_DIR}/strategies/foreign/simurosot/sdk)
set(PITCHLAB_SDK_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/pitchlab_sdk_assets.h)
file(GLOB PITCHLAB_SDK_FILES CONFIGURE_DEPENDS ${PITCHLAB_SDK_DIR}/*.h)
add_custom_command(
  OUTPUT ${PITCHLAB_SDK_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PITCHLAB_SDK_HEADER} -DSDK=${PITCHLAB_SDK_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_sdk.cmake
  DEPENDS ${PITCHLAB_SDK_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed_sdk.cmake
  COMMENT "Embedding the SimuroSot sources kit")
target_sources(pitchlab_team_build PRIVATE ${PITCHLAB_SDK_HEADER})
target_include_directories(pitchlab_team_build PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
