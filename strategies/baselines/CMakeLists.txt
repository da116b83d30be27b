# baselines: chaser, wall, random, idle.
pitchlab_layer(pitchlab_baselines WHOLE_ARCHIVE DIRS strategies/baselines
               LAYERS pitchlab_skills pitchlab_strategy_core)
