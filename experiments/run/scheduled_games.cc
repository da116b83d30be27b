#include "experiments/run/scheduled_games.h"

#include <filesystem>
#include <memory>

#include "experiments/progress.h"
#include "experiments/runner/batch_runner.h"
#include "experiments/runner/game_stream.h"

namespace pitchlab {

ScheduledGames PlayScheduledGames(
    const MatchConfig& match, const Schedule& schedule, const nlohmann::ordered_json& run,
    const std::string& out_dir, int threads, bool progress, const std::string& label,
    const std::function<void(const Job&, const nlohmann::ordered_json&)>& sink) {
  std::filesystem::create_directories(out_dir);
  ScheduledGames r;
  GameStream stream(out_dir + "/games.jsonl", run, [&](const nlohmann::ordered_json& g) {
    const std::int64_t job = g.at("job").get<std::int64_t>();
    if (job < schedule.size()) sink(schedule.At(job), g);
  });
  r.resumed = std::min(stream.existing_games(), schedule.size());
  BatchOptions options;
  options.threads = threads;
  Progress bar(label, schedule.size() - r.resumed, progress);
  r.played = RunBatch(
      match, schedule, r.resumed, &stream,
      [&](const Job& job, const nlohmann::ordered_json& game) {
        sink(job, game);
        return true;
      },
      options, &bar);
  bar.Finish();
  return r;
}

}  // namespace pitchlab
