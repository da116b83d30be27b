# kinds: what `pitchlab run` runs. The kinds' registry and what every kind shares (the
# config's shared keys, the resolved config, the result folder) here; each kind in its
# own folder, a layer of its own that registers itself (kind.h). pitchlab_experiment_kinds
# is every kind.
pitchlab_layer(pitchlab_kinds DIRS experiments/kinds
               LAYERS pitchlab_config pitchlab_tune pitchlab_tournament pitchlab_paper
                      pitchlab_report pitchlab_plot
               LIBS fmt::fmt)
foreach(kind series tournament sweep tune sprt)
  add_subdirectory(${kind})
endforeach()
pitchlab_layer_group(pitchlab_experiment_kinds
                     LAYERS pitchlab_kind_series pitchlab_kind_tournament pitchlab_kind_sweep
                            pitchlab_kind_tune pitchlab_kind_sprt pitchlab_kinds)
