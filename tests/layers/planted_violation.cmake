# Copies the code folders to WORK, plants `#include "experiments/tune/tune.h"` in
# engine/match.cc (the engine may use the base only), "strategies/core/registry.h" in
# optimizer/optimizer.cc and a source file in a folder no layer declares, runs the layer
# checker on the copy and passes only when it fails naming all three; the unchanged copy
# must pass first.
file(REMOVE_RECURSE ${WORK})
foreach(dir base engine strategies optimizer experiments cli viewer python tests)
  file(COPY ${SOURCE}/${dir} DESTINATION ${WORK} PATTERN node_modules EXCLUDE)
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -DLAYERS=${LAYERS} -DSOURCE=${WORK} -P ${CHECKER}
                RESULT_VARIABLE clean_rc OUTPUT_VARIABLE clean_out ERROR_VARIABLE clean_err)
if(NOT clean_rc EQUAL 0)
  message(FATAL_ERROR "the unchanged copy should pass:\n${clean_out}${clean_err}")
endif()
file(APPEND ${WORK}/engine/match.cc "\n#include \"experiments/tune/tune.h\"\n")
file(APPEND ${WORK}/optimizer/optimizer.cc "\n#include \"strategies/core/registry.h\"\n")
file(WRITE ${WORK}/experiments/stray/stray.cc "// in no layer\n")
execute_process(COMMAND ${CMAKE_COMMAND} -DLAYERS=${LAYERS} -DSOURCE=${WORK} -P ${CHECKER}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(all "${out}${err}")
if(rc EQUAL 0)
  message(FATAL_ERROR "the checker passed a tree with planted violations:\n${all}")
endif()
foreach(expected
        "engine/match.cc: pitchlab_engine may not include \"experiments/tune/tune.h\""
        "optimizer/optimizer.cc: pitchlab_optimizer may not include \"strategies/core/registry.h\""
        "experiments/stray: code in no declared layer")
  string(FIND "${all}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "expected the checker to report\n  ${expected}\ngot:\n${all}")
  endif()
endforeach()
message("planted violations caught:\n${all}")
