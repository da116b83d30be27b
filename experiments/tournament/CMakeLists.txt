# tournament: encounters, tallies, standings, crosstables and ratings on the runner.
pitchlab_layer(pitchlab_tournament DIRS experiments/tournament
               LAYERS pitchlab_run pitchlab_stats LIBS fmt::fmt)
