# base: what every layer needs and that knows no match: seeds, the table of random
# streams and random numbers, did-you-mean, numbers to text and back, base folders of
# paths, text files, JSON/TOML/CSV helpers.
pitchlab_layer(pitchlab_base DIRS base
               LIBS nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus fmt::fmt)
