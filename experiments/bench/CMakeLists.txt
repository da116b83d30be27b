# bench: `pitchlab bench`, the build's signature (the hash of a fixed suite's match
# hashes) and its speed against a Box2D-only floor, every game played on the runner.
pitchlab_layer(pitchlab_bench DIRS experiments/bench
               LAYERS pitchlab_run pitchlab_strategies pitchlab_engine pitchlab_base
               LIBS TBB::tbb fmt::fmt nlohmann_json::nlohmann_json)
