# kind = "sprt" (experiment_config.h, kind.h): registers itself, so it is linked whole.
pitchlab_layer(pitchlab_kind_sprt WHOLE_ARCHIVE DIRS experiments/kinds/sprt
               LAYERS pitchlab_kinds LIBS fmt::fmt)
