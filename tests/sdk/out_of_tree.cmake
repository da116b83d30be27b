# The SDK end to end, as a user would use it (tests/CMakeLists.txt, sdk_out_of_tree):
#   cmake --install BUILD_DIR --prefix WORK_DIR/prefix
#   cmake -S EXAMPLE_DIR -B WORK_DIR/build -DCMAKE_PREFIX_PATH=WORK_DIR/prefix; build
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
