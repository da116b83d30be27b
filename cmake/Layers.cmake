# The layers of pitchlab, declared once: each folder of code is one static library that
# names the layers it may use, and the same declaration is what the include test
# (tests/layers/) checks every #include against. So the build graph is the layer graph:
#
#   base <- engine <- strategies;  base <- optimizer;  experiments' parts on top
#
# pitchlab_layer(<target> DIRS <folder>... [LAYERS <layer target>...] [LIBS <lib>...]
#                [EXCLUDE <regex>] [WHOLE_ARCHIVE])
#   DIRS    folders (relative to the source root) whose *.cc make the library and whose
#           headers belong to it; a file belongs to the layer of its deepest folder
#   LAYERS  pitchlab layers this one builds on (their own LAYERS come with them)
#   LIBS    third-party targets
#   WHOLE_ARCHIVE  whatever links this layer links all of it, so that objects that only
#           register themselves (strategies) are not dropped by the linker
function(pitchlab_layer name)
  cmake_parse_arguments(L "WHOLE_ARCHIVE" "EXCLUDE" "DIRS;LAYERS;LIBS" ${ARGN})
  set(sources "")
  foreach(dir IN LISTS L_DIRS)
    file(GLOB found CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.cc)
    list(APPEND sources ${found})
  endforeach()
  if(L_EXCLUDE)
    list(FILTER sources EXCLUDE REGEX "${L_EXCLUDE}")
  endif()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  pitchlab_layer_links(links ${L_LAYERS})
  target_link_libraries(${name} PUBLIC ${links} ${L_LIBS})
  if(L_WHOLE_ARCHIVE)
    set_property(GLOBAL PROPERTY PITCHLAB_LAYER_WHOLE_${name} ON)
  endif()
  set_property(GLOBAL APPEND PROPERTY PITCHLAB_LAYERS ${name})
  set_property(GLOBAL PROPERTY PITCHLAB_LAYER_DIRS_${name} ${L_DIRS})
  set_property(GLOBAL PROPERTY PITCHLAB_LAYER_USES_${name} ${L_LAYERS})
endfunction()

# pitchlab_layer_check(<name> DIRS <folder>... [LAYERS <layer target>...]): folders of
# code that are no library -- tests, examples, test teams -- declared for the include
# test only, so that no folder of code escapes it.
function(pitchlab_layer_check name)
  cmake_parse_arguments(C "" "" "DIRS;LAYERS" ${ARGN})
  set_property(GLOBAL APPEND PROPERTY PITCHLAB_LAYERS ${name})
  set_property(GLOBAL PROPERTY PITCHLAB_LAYER_DIRS_${name} ${C_DIRS})
  set_property(GLOBAL PROPERTY PITCHLAB_LAYER_USES_${name} ${C_LAYERS})
endfunction()

# pitchlab_layer_group(<target> LAYERS <layer target>...): one name for several layers
# (pitchlab_strategies: every team), an INTERFACE library with no code of its own that
# links them all (whole ones whole); what uses the group may use each of them.
function(pitchlab_layer_group name)
  cmake_parse_arguments(G "" "" "LAYERS" ${ARGN})
  add_library(${name} INTERFACE)
  pitchlab_layer_links(links ${G_LAYERS})
  target_link_libraries(${name} INTERFACE ${links})
  set_property(GLOBAL APPEND PROPERTY PITCHLAB_LAYERS ${name})
  set_property(GLOBAL PROPERTY PITCHLAB_LAYER_DIRS_${name} "")
  set_property(GLOBAL PROPERTY PITCHLAB_LAYER_USES_${name} ${G_LAYERS})
endfunction()

# The link items for layers: a WHOLE_ARCHIVE layer as $<LINK_LIBRARY:WHOLE_ARCHIVE,...>.
# Executables and tests link layers through this too.
function(pitchlab_layer_links out)
  set(items "")
  foreach(layer IN LISTS ARGN)
    get_property(whole GLOBAL PROPERTY PITCHLAB_LAYER_WHOLE_${layer})
    if(whole)
      list(APPEND items "$<LINK_LIBRARY:WHOLE_ARCHIVE,${layer}>")
    else()
      list(APPEND items ${layer})
    endif()
  endforeach()
  set(${out} ${items} PARENT_SCOPE)
endfunction()

# Writes the declared layers to FILE, one line per layer:
#   <target>;<folders>;<every layer it may use, transitively>
# (lists joined with ','), the input of cmake/check_layers.cmake.
function(pitchlab_write_layers file)
  get_property(layers GLOBAL PROPERTY PITCHLAB_LAYERS)
  set(text "")
  foreach(layer IN LISTS layers)
    set(todo ${layer})
    set(seen "")
    while(todo)
      list(POP_FRONT todo current)
      get_property(uses GLOBAL PROPERTY PITCHLAB_LAYER_USES_${current})
      foreach(u IN LISTS uses)
        if(NOT u IN_LIST seen)
          list(APPEND seen ${u})
          list(APPEND todo ${u})
        endif()
      endforeach()
    endwhile()
    get_property(dirs GLOBAL PROPERTY PITCHLAB_LAYER_DIRS_${layer})
    string(REPLACE ";" "," dirs "${dirs}")
    string(REPLACE ";" "," seen "${seen}")
    string(APPEND text "${layer}|${dirs}|${seen}\n")
  endforeach()
  file(WRITE ${file} "${text}")
endfunction()
