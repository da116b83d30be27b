# viewer: the replay viewer page, its localhost server and clip export. Knows the engine,
# and report for driving Debian's tools (rsvg-convert, ffmpeg: report/external_tool.h).
pitchlab_layer(pitchlab_viewer DIRS viewer LAYERS pitchlab_engine pitchlab_report pitchlab_plot
               LIBS fmt::fmt nlohmann_json::nlohmann_json TBB::tbb)

# The page (viewer.html, viewer.css and the scripts, in the order viewer.html loads them)
# embedded into the binary as a generated header, pitchlab_viewer_assets.h in the build
# tree.
set(PITCHLAB_VIEWER_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(PITCHLAB_VIEWER_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/pitchlab_viewer_assets.h)
set(PITCHLAB_VIEWER_JS ${PITCHLAB_VIEWER_DIR}/viewer_replay.js
    ${PITCHLAB_VIEWER_DIR}/viewer_field.js ${PITCHLAB_VIEWER_DIR}/viewer.js)
add_custom_command(
  OUTPUT ${PITCHLAB_VIEWER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PITCHLAB_VIEWER_HEADER}
          -DHTML=${PITCHLAB_VIEWER_DIR}/viewer.html -DCSS=${PITCHLAB_VIEWER_DIR}/viewer.css
          "-DJS=${PITCHLAB_VIEWER_JS}" -P ${PITCHLAB_VIEWER_DIR}/embed_viewer.cmake
  DEPENDS ${PITCHLAB_VIEWER_DIR}/viewer.html ${PITCHLAB_VIEWER_DIR}/viewer.css
          ${PITCHLAB_VIEWER_JS} ${PITCHLAB_VIEWER_DIR}/embed_viewer.cmake
  COMMENT "Embedding the replay viewer page"
  VERBATIM)
target_sources(pitchlab_viewer PRIVATE ${PITCHLAB_VIEWER_HEADER})
target_include_directories(pitchlab_viewer PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
