# experiments: wires everything together: the batch runner (TBB), tournaments,
# statistics, configs, result files and the `pitchlab` command line.
file(GLOB_RECURSE PITCHLAB_EXPERIMENT_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
list(FILTER PITCHLAB_EXPERIMENT_SOURCES EXCLUDE REGEX "/main\\.cc$")
if(NOT PITCHLAB_EXPERIMENT_SOURCES)
  set(PITCHLAB_EXPERIMENT_SOURCES ${PROJECT_SOURCE_DIR}/cmake/empty.cc)
endif()
add_library(pitchlab_experiments STATIC ${PITCHLAB_EXPERIMENT_SOURCES})
target_include_directories(pitchlab_experiments PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(pitchlab_experiments PUBLIC pitchlab_optimizer pitchlab_strategies
                      pitchlab_engine TBB::tbb nlohmann_json::nlohmann_json fmt::fmt
                      CLI11::CLI11 tomlplusplus::tomlplusplus)

# The replay viewer's page (experiments/viewer/viewer.{html,css,js}) embedded into the
# binary as a generated header, pitchlab_viewer_assets.h in the build tree.
set(PITCHLAB_VIEWER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
set(PITCHLAB_VIEWER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/pitchlab_viewer_assets.h)
add_custom_command(
  OUTPUT ${PITCHLAB_VIEWER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PITCHLAB_VIEWER_HEADER}
          -DHTML=${PITCHLAB_VIEWER_DIR}/viewer.html -DCSS=${PITCHLAB_VIEWER_DIR}/viewer.css
          -DJS=${PITCHLAB_VIEWER_DIR}/viewer.js -P ${PITCHLAB_VIEWER_DIR}/embed_viewer.cmake
  DEPENDS ${PITCHLAB_VIEWER_DIR}/viewer.html ${PITCHLAB_VIEWER_DIR}/viewer.css
          ${PITCHLAB_VIEWER_DIR}/viewer.js ${PITCHLAB_VIEWER_DIR}/embed_viewer.cmake
  COMMENT "Embedding the replay viewer page")
target_sources(pitchlab_experiments PRIVATE ${PITCHLAB_VIEWER_HEADER})
target_include_directories(pitchlab_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(pitchlab ${CMAKE_CURRENT_SOURCE_DIR}/main.cc)
target_link_libraries(pitchlab PRIVATE pitchlab_experiments)
set_target_properties(pitchlab PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
