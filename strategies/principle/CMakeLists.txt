# principle: the paper's team (README.md). Registers itself: linked whole.
pitchlab_layer(pitchlab_principle WHOLE_ARCHIVE DIRS strategies/principle
               LAYERS pitchlab_skills pitchlab_strategy_core)
