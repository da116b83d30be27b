#include "experiments/run/replays/kept_replays.h"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <filesystem>
#include <optional>
#include <stdexcept>

#include "base/parse_number.h"
#include "experiments/run/play_game.h"

namespace pitchlab {

std::string KeptReplayPath(const std::string& dir, std::int64_t job_index) {
  return fmt::format("{}/job-{}.pitchreplay", dir, job_index);
}

void WriteKeptReplay(const Replay& replay, const Job& job, std::uint64_t expected_hash,
                     const std::string& dir) {
  if (replay.match_hash != expected_hash) {
    throw std::logic_error(fmt::format(
        "job {} ({} vs {}, seed {}): the replay's match hash {:016x} differs from the "
        "game's {:016x}; the game is not reproducible (a determinism bug)",
        job.index, job.home_spec(), job.away_spec(), job.seed, replay.match_hash,
        expected_hash));
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    throw std::runtime_error("cannot create the replay folder '" + dir +
                             "': " + ec.message());
  }
  WriteReplay(replay, KeptReplayPath(dir, job.index));
}

void WriteKeptReplay(const Job& job, std::uint64_t expected_hash,
                     const std::string& dir) {
  WriteKeptReplay(RecordGame(job, expected_hash), job, expected_hash, dir);
}

std::uint64_t GameHash(const nlohmann::ordered_json& game) {
  const std::string hex = game.at("hash").get<std::string>();
  const std::optional<std::uint64_t> v =
      hex.size() == 16 ? ParseHex64(hex) : std::nullopt;
  if (!v) {
    throw std::invalid_argument("game line: 'hash' must be 16 hex digits; got '" + hex +
                                "'");
  }
  return *v;
}

void MissingReplays::Visit(const Job& job, const nlohmann::ordered_json& game) {
  if (!selection_.Selects(job.index, FactsOf(game))) return;
  std::error_code ec;
  if (std::filesystem::exists(KeptReplayPath(dir_, job.index), ec)) return;
  jobs_.emplace_back(job, GameHash(game));
}

void MissingReplays::Write(int threads) const {
  if (jobs_.empty()) return;
  tbb::task_arena arena(threads > 0 ? threads : tbb::info::default_concurrency());
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, jobs_.size(), [&](std::size_t i) {
      WriteKeptReplay(jobs_[i].first, jobs_[i].second, dir_);
    });
  });
}

}  // namespace pitchlab
