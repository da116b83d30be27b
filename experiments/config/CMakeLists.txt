# config: experiment configs (TOML), validated before any game.
pitchlab_layer(pitchlab_config DIRS experiments/config
               LAYERS pitchlab_tune pitchlab_run pitchlab_optimizer pitchlab_strategies
               LIBS tomlplusplus::tomlplusplus fmt::fmt)
