// The batch runner with remote slots (experiments/run/remote_play.h), as an MPI run
// installs them, here played in this process: the games and their order are those of
// the local threads alone, a kept replay of a remotely played game is recorded here, a
// job that cannot travel stays here, a stopped run cancels the remote slots and
// reports nothing after the stop, and a remote failure is the run's error.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "experiments/run/batch_runner.h"
#include "experiments/run/remote_play.h"
#include "experiments/run/replays/kept_replays.h"
#include "experiments/run/stream/game_stream.h"

namespace pitchlab {
namespace {

// Other "ranks" that play each job on the calling thread, one job per slot at a time.
class FakeRanks : public RemoteSlots {
 public:
  static constexpr int kSlots = 3;

  int Open(int threads) override {
    ++opened;
    threads_asked = threads;
    cancelled = false;
    return kSlots;
  }
  bool Travels(const Job& job) const override { return job.start == nullptr; }
  std::optional<PlayedGame> Play(int slot, const Job& job) override {
    ++started;
    {
      std::lock_guard<std::mutex> lock(mu);
      EXPECT_TRUE(slot >= 0 && slot < kSlots) << slot;
      EXPECT_FALSE(busy[slot]) << "slot " << slot << " given two jobs at once";
      busy[slot] = true;
      EXPECT_EQ(job.start, nullptr) << "a job that does not travel went remote";
    }
    if (fail_all) {
      std::lock_guard<std::mutex> lock(mu);
      busy[slot] = false;
      throw std::runtime_error("rank 1 failed to play game " + std::to_string(job.index));
    }
    PlayedGame game = PlayGame(job, false);
    std::lock_guard<std::mutex> lock(mu);
    busy[slot] = false;
    ++played;
    if (cancelled) return std::nullopt;
    return game;
  }
  void Cancel() override { cancelled = true; }
  void Close(const BatchTally& tally) override {
    ++closed;
    local_games = tally.local_games;
  }

  std::mutex mu;
  std::atomic<int> started{0};
  bool busy[kSlots] = {false, false, false};
  std::atomic<bool> cancelled{false};
  int opened = 0, closed = 0, threads_asked = -1;
  std::int64_t played = 0, local_games = 0;
  bool fail_all = false;  // every remote play fails
};

class Installed {
 public:
  explicit Installed(RemoteSlots* slots) : previous_(SetRemoteSlots(slots)) {}
  ~Installed() { SetRemoteSlots(previous_); }

 private:
  RemoteSlots* previous_;
};

// Games of about 20 ms: long enough that the one local slot is busy when the
// pipeline's other threads come for a slot.
Schedule Small() {
  MatchConfig m;
  m.half_duration = 30.0;
  return Schedule(MakeEntrants({"chaser", "wall", "idle"}), RoundRobin(3), 2, 5,
                  std::make_shared<const MatchConfig>(m));
}

// The games' lines as the sink sees them; false from the sink after `stop_after` games.
// With `ranks`, the sink holds the first game until a remote slot has been given a job
// (a free local slot is always taken first): the pipeline's other threads play on
// meanwhile, finding the local slot busy, which also shows that slots have threads.
std::vector<std::string> Lines(const Schedule& s, const BatchOptions& options,
                               std::int64_t stop_after = -1, FakeRanks* ranks = nullptr) {
  std::vector<std::string> lines;
  RunBatch(
      s.size(), [&](std::int64_t i) { return s.At(i); }, options,
      [&](const Job& job, const PlayedGame& game) {
        for (int ms = 0; ranks != nullptr && lines.empty() && ranks->started == 0; ++ms) {
          if (ms == 30000) ADD_FAILURE() << "no remote slot was given a job in 30 s";
          if (ms >= 30000) break;
          std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        lines.push_back(GameJson(job, game.result).dump());
        return static_cast<std::int64_t>(lines.size()) != stop_after;
      });
  return lines;
}

TEST(RemoteSlots, TheSameGamesInTheSameOrderAsOnLocalThreadsAlone) {
  const Schedule s = Small();
  const std::vector<std::string> alone = Lines(s, BatchOptions{2, {}, ""});
  FakeRanks ranks;
  std::vector<std::string> with;
  {
    Installed installed(&ranks);
    with = Lines(s, BatchOptions{1, {}, ""}, -1, &ranks);
  }
  EXPECT_EQ(with, alone);
  EXPECT_EQ(ranks.opened, 1);
  EXPECT_EQ(ranks.closed, 1);
  EXPECT_EQ(ranks.threads_asked, 1);
  EXPECT_EQ(ranks.played + ranks.local_games, s.size());
  EXPECT_GT(ranks.played, 0);
}

TEST(RemoteSlots, AKeptReplayOfARemoteGameIsRecordedHere) {
  const Schedule s = Small();
  const std::string dir = ::testing::TempDir() + "/pitchlab_remote_replays";
  std::filesystem::remove_all(dir);
  FakeRanks ranks;
  Installed installed(&ranks);
  BatchOptions options{1, ReplaySelection::Parse("all"), dir};
  const std::vector<std::string> lines = Lines(s, options, -1, &ranks);
  ASSERT_EQ(static_cast<std::int64_t>(lines.size()), s.size());
  EXPECT_GT(ranks.played, 0);
  for (std::int64_t i = 0; i < s.size(); ++i) {
    const Replay r = ReadReplay(KeptReplayPath(dir, i));
    EXPECT_EQ(r.match_hash, PlayGame(s.At(i)).result.hash) << i;
  }
  std::filesystem::remove_all(dir);
}

TEST(RemoteSlots, AJobThatCannotTravelIsPlayedHere) {
  const Schedule s = Small();
  FakeRanks ranks;
  Installed installed(&ranks);
  std::int64_t reported = 0;
  RunBatch(
      s.size(),
      [&](std::int64_t i) {
        Job job = s.At(i);
        job.start = std::make_shared<const ScriptedStart>();
        job.tick_limit = 5;
        return job;
      },
      BatchOptions{1, {}, ""},
      [&](const Job&, const PlayedGame& game) {
        EXPECT_EQ(game.result.ticks, 5);
        ++reported;
        return true;
      });
  EXPECT_EQ(reported, s.size());
  EXPECT_EQ(ranks.played, 0);  // Play's own check fails the test otherwise
  EXPECT_EQ(ranks.local_games, s.size());
}

TEST(RemoteSlots, AStoppedRunCancelsThemAndReportsNothingAfterTheStop) {
  const Schedule s = Small();
  const std::vector<std::string> alone = Lines(s, BatchOptions{2, {}, ""});
  FakeRanks ranks;
  Installed installed(&ranks);
  const std::vector<std::string> stopped = Lines(s, BatchOptions{1, {}, ""}, 4, &ranks);
  ASSERT_EQ(stopped.size(), 4u);
  EXPECT_EQ(stopped, std::vector<std::string>(alone.begin(), alone.begin() + 4));
  EXPECT_TRUE(ranks.cancelled.load());
  EXPECT_EQ(ranks.closed, 1);
}

TEST(RemoteSlots, AFailureOnARankIsTheRunsError) {
  const Schedule s = Small();
  FakeRanks ranks;
  ranks.fail_all = true;
  Installed installed(&ranks);
  try {
    Lines(s, BatchOptions{1, {}, ""}, -1, &ranks);
    FAIL() << "expected the rank's failure";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("rank 1 failed to play game"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(ranks.opened, 1);
  EXPECT_EQ(ranks.closed, 1);
}

}  // namespace
}  // namespace pitchlab
