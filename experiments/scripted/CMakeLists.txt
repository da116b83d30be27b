# scripted: scenario files (experiments/scenarios/) and how they are played.
pitchlab_layer(pitchlab_scripted DIRS experiments/scripted
               LAYERS pitchlab_run pitchlab_config pitchlab_strategies LIBS tomlplusplus::tomlplusplus fmt::fmt)
