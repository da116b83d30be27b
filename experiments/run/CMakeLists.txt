# run: the one runner, the only code that plays games: jobs and schedules, the TBB
# batch runner, the game stream and its checkpoint (stream/), kept replays (replays/)
# and progress.
pitchlab_layer(pitchlab_run DIRS experiments/run experiments/run/stream experiments/run/replays
               LAYERS pitchlab_strategies pitchlab_metrics pitchlab_engine pitchlab_base
               LIBS TBB::tbb fmt::fmt nlohmann_json::nlohmann_json ZLIB::ZLIB)
