# The SDK end to end, as a user would use it (tests/CMakeLists.txt, sdk_out_of_tree):
#   cmake --install BUILD_DIR --prefix WORK_DIR/prefix
#   cmake -S EXAMPLE_DIR -B WORK_DIR/build -DCMAKE_PREFIX_PATH=WORK_DIR/prefix; build
#   a file with the header's documented #include <pitchlab/...> compiles against it
#   prefix/bin/pitchlab strategies --lib keeper_striker.so | check | match | tune
# Each step must succeed and say what it should; any failure fails the test with the
# step's output.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)

function(step name expect)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${WORK_DIR})
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (exit ${rc}):\n${out}\n${err}")
  endif()
  if(NOT expect STREQUAL "" AND NOT out MATCHES "${expect}")
    message(FATAL_ERROR "${name}: the output does not match '${expect}':\n${out}\n${err}")
  endif()
  message(STATUS "${name}: ok\n${out}")
endfunction()

file(MAKE_DIRECTORY ${WORK_DIR})
step("install" "" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
step("configure the example" "" ${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${build} -G ${GENERATOR}
     -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
step("build the example" "" ${CMAKE_COMMAND} --build ${build})
# The include the SDK header documents, <pitchlab/strategies/foreign/plugin/plugin_sdk.h>,
# compiles against the installed package (the example includes it by its path in the
# tree, which the build tree has too).
set(include_check ${WORK_DIR}/include_check)
file(WRITE ${include_check}/CMakeLists.txt
     "cmake_minimum_required(VERSION 3.25)\nproject(include_check LANGUAGES CXX)\n"
     "find_package(pitchlab 0.1 REQUIRED)\n"
     "add_library(include_check OBJECT team.cc)\n"
     "target_link_libraries(include_check PRIVATE pitchlab::sdk)\n")
file(WRITE ${include_check}/team.cc
     "#include <pitchlab/strategies/foreign/plugin/plugin_sdk.h>\n"
     "const pitchlab::ParamTable& Table() { static const pitchlab::ParamTable t; return t; }\n")
step("configure the documented include" "" ${CMAKE_COMMAND} -S ${include_check}
     -B ${include_check}/build -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
     -DCMAKE_PREFIX_PATH=${prefix})
step("compile the documented include" "" ${CMAKE_COMMAND} --build ${include_check}/build)
set(lib ${build}/keeper_striker.so)
set(pitchlab ${prefix}/bin/pitchlab)
step("strategies --lib" "approach +double .* yes" ${pitchlab} strategies --lib ${lib})
step("check" "result: passed" ${pitchlab} check --strategy "plugin(lib=${lib})" --games 2
     --minutes 0.5)
step("match" "plugin" ${pitchlab} match --home "plugin(lib=${lib},speed=2)" --away chaser
     --games 2 --minutes 0.5)
step("tune" "" ${pitchlab} tune --strategy "plugin(lib=${lib})" --tune speed,approach
     --against chaser --budget-games 24 --pairs-per-candidate 1 --validation-pairs 0
     --minutes 0.25 --threads 2 --quiet --out ${WORK_DIR}/tune)
if(NOT EXISTS ${WORK_DIR}/tune/best.toml)
  message(FATAL_ERROR "tune wrote no best.toml in ${WORK_DIR}/tune")
endif()
