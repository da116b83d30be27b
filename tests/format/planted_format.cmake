# Shows that the format check fails on a difference: a copy of a formatted file with its
# layout spoiled, in a folder of its own, must make cmake/check_format.cmake fail and
# name it; the unspoiled copy must pass.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(COPY ${SOURCE}/.clang-format ${SOURCE}/base/rng.h DESTINATION ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE=${WORK} -DCLANG_FORMAT=${CLANG_FORMAT}
                        -P ${CHECKER}
                RESULT_VARIABLE clean_rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT clean_rc EQUAL 0)
  message(FATAL_ERROR "the unchanged copy should pass:\n${out}${err}")
endif()
file(READ ${WORK}/rng.h text)
string(REPLACE "  void Seed(" "void   Seed(" text "${text}")
file(WRITE ${WORK}/rng.h "${text}")
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE=${WORK} -DCLANG_FORMAT=${CLANG_FORMAT}
                        -P ${CHECKER}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR NOT "${out}${err}" MATCHES "rng.h")
  message(FATAL_ERROR "the check passed a spoiled file, or did not name it:\n${out}${err}")
endif()
message("planted format difference caught")
