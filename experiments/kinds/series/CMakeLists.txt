# kind = "series" (experiment_config.h, kind.h): registers itself, so it is linked whole.
pitchlab_layer(pitchlab_kind_series WHOLE_ARCHIVE DIRS experiments/kinds/series
               LAYERS pitchlab_kinds LIBS fmt::fmt)
