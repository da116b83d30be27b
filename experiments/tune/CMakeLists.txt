# tune: the tuning driver on the optimizer and the runner.
pitchlab_layer(pitchlab_tune DIRS experiments/tune
               LAYERS pitchlab_tournament pitchlab_run pitchlab_optimizer pitchlab_stats
                      pitchlab_plot
               LIBS fmt::fmt)
