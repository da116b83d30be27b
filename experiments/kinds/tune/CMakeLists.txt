# kind = "tune" (experiment_config.h, kind.h): registers itself, so it is linked whole.
pitchlab_layer(pitchlab_kind_tune WHOLE_ARCHIVE DIRS experiments/kinds/tune
               LAYERS pitchlab_kinds LIBS fmt::fmt)
