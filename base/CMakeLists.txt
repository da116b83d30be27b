# base: what every layer needs and that knows no match: seeds and random numbers,
# did-you-mean, number formatting, text files, JSON/TOML/CSV helpers.
pitchlab_layer(pitchlab_base DIRS base
               LIBS nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus fmt::fmt)
