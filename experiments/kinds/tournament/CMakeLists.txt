# kind = "tournament" (experiment_config.h, kind.h): registers itself, so it is linked whole.
pitchlab_layer(pitchlab_kind_tournament WHOLE_ARCHIVE DIRS experiments/kinds/tournament
               LAYERS pitchlab_kinds LIBS fmt::fmt)
