# config: what experiment configs are made of, validated before any game: key tables
# (a section declared key by key), the [match] table and --match flags, opponent pools.
pitchlab_layer(pitchlab_config DIRS experiments/config
               LAYERS pitchlab_strategies pitchlab_engine pitchlab_base
               LIBS tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json)
