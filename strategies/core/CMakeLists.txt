# core: the strategy interface, the registry by name, spec strings, parameter tables and
# files, display names, the audited team. Knows the engine only; no team.
pitchlab_layer(pitchlab_strategy_core DIRS strategies/core
               LAYERS pitchlab_engine pitchlab_base LIBS tomlplusplus::tomlplusplus)
