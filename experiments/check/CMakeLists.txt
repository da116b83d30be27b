# check: `pitchlab check`, a strategy's conformance checks and match report.
pitchlab_layer(pitchlab_check DIRS experiments/check
               LAYERS pitchlab_run pitchlab_strategies LIBS fmt::fmt)
