# kind = "sweep" (experiment_config.h, kind.h): registers itself, so it is linked whole.
pitchlab_layer(pitchlab_kind_sweep WHOLE_ARCHIVE DIRS experiments/kinds/sweep
               LAYERS pitchlab_kinds LIBS fmt::fmt)
