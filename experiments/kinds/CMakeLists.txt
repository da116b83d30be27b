# kinds: what `pitchlab run` runs. The kinds' registry and what every kind shares (the
# config's shared keys, the resolved config, the result folder) here; each kind in a
# folder of its own below, a layer that registers itself (kind.h), found by its
# CMakeLists.txt: adding a kind is adding its folder. pitchlab_experiment_kinds is every
# kind.
pitchlab_layer(pitchlab_kinds DIRS experiments/kinds
               LAYERS pitchlab_config pitchlab_tune pitchlab_tournament pitchlab_paper
                      pitchlab_report pitchlab_plot
               LIBS fmt::fmt)

# pitchlab_kind(<name> [LAYERS ...] [LIBS ...]): the layer of kind <name>, its folder's
# sources, linked whole (it registers itself), building on pitchlab_kinds.
function(pitchlab_kind name)
  cmake_parse_arguments(K "" "" "LAYERS;LIBS" ${ARGN})
  pitchlab_layer(pitchlab_kind_${name} WHOLE_ARCHIVE DIRS experiments/kinds/${name}
                 LAYERS pitchlab_kinds ${K_LAYERS} LIBS fmt::fmt ${K_LIBS})
  set_property(GLOBAL APPEND PROPERTY PITCHLAB_KIND_LAYERS pitchlab_kind_${name})
endfunction()

file(GLOB kind_lists CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list IN LISTS kind_lists)
  get_filename_component(dir ${list} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
get_property(kind_layers GLOBAL PROPERTY PITCHLAB_KIND_LAYERS)
pitchlab_layer_group(pitchlab_experiment_kinds LAYERS ${kind_layers} pitchlab_kinds)
