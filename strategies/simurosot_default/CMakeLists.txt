# simurosot_default: the SimuroSot simulator's sample team, in the simulator's own
# coordinates (foreign/simurosot/coordinates.h).
pitchlab_layer(pitchlab_simurosot_default WHOLE_ARCHIVE DIRS strategies/simurosot_default
               LAYERS pitchlab_foreign pitchlab_strategy_core)
