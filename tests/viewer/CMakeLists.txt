# The replay viewer's browser test: node drives Debian's headless chromium with
# playwright-core (tests/viewer/node_modules, from `npm ci` here; .ci/install-deps.sh
# installs both). ctest runs it as `viewer_browser` (label viewer); it fails, saying how
# to install, when node, chromium or node_modules are missing: it never skips.
find_program(PITCHLAB_NODE NAMES node nodejs)
set(PITCHLAB_VIEWER_TEST_OUT ${CMAKE_CURRENT_BINARY_DIR}/out)
if(PITCHLAB_NODE)
  add_test(NAME viewer_browser
           COMMAND ${PITCHLAB_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer_test.mjs
                   --pitchlab $<TARGET_FILE:pitchlab> --out ${PITCHLAB_VIEWER_TEST_OUT}
                   --chromium /usr/bin/chromium)
else()
  add_test(NAME viewer_browser
           COMMAND ${CMAKE_COMMAND}
                   "-DMESSAGE=node (Node.js) was not found when CMake configured: install the Debian packages nodejs, npm and chromium and run `npm ci` in tests/viewer (bash .ci/install-deps.sh, as root, does all of it), then re-run cmake --preset release"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/fail.cmake)
endif()
# Never download a browser; playwright uses /usr/bin/chromium.
set_tests_properties(viewer_browser PROPERTIES
  LABELS viewer
  TIMEOUT 180
  ENVIRONMENT "PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1")
