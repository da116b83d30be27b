# kinds: what `pitchlab run` runs, one folder per experiment kind, and the result folder.
pitchlab_layer(pitchlab_kinds
               DIRS experiments/kinds experiments/kinds/series experiments/kinds/tournament
                    experiments/kinds/sweep experiments/kinds/tune experiments/kinds/sprt
               LAYERS pitchlab_config pitchlab_tune pitchlab_tournament pitchlab_paper
                      pitchlab_report pitchlab_plot
               LIBS fmt::fmt)
