// The one runner: every command that plays games (match, tournament, test, tune and
// every kind of `run`) plays them through a GameRun, so they share one job type, one
// seed contract (job.h), one stream format and one resume.
//
//   GameRun run(header, options);             // opens OUT/games.jsonl (or none)
//   run.Play(schedule, sink);                 // resumed games first, then played ones
//
// Play numbers the jobs it is given with the run's next stream numbers (a tuning run
// plays many schedules into one stream; a tournament plays one, so its job numbers are
// its schedule's). Games already in the stream are taken from it, after checking that
// each is the game asked for (seed and teams), and the rest are played on the batch
// runner; `sink` sees every game in order, resumed or played, and may stop the run by
// returning false (an SPRT decided), which is as reproducible as a full run. The games
// `keep_replays` selects get a replay in the replay folder (resumed ones too, when
// theirs is missing). The stream is the only file a GameRun writes; while it runs, it
// holds the output folder's lock (base/folder_lock.h), so a second run into the
// same folder is refused, and lines cut off a damaged stream are reported on stderr;
// (a GameRun that replays a recorded stream instead of playing, for `pitchlab verify`,
// writes nothing at all: GameRunOptions::replay);
// while it plays, teams that run foreign code (SimuroSot libraries) get their scratch
// folders under OUT/scratch, each removed when its team is done
// (strategies/foreign/scratch_dir.h); what a killed run left in OUT/scratch is removed
// when the next run opens the folder.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "experiments/run/job.h"
#include "experiments/run/progress.h"
#include "experiments/run/replays/replay_selection.h"
#include "experiments/run/stream/game_stream.h"

namespace pitchlab {

class FolderLock;
class StreamReplay;

struct GameRunOptions {
  std::string out_dir;     // "" = no stream: nothing written, nothing resumed
  std::string replay_dir;  // kept replays; "" = out_dir + "/replays"
  ReplaySelection keep_replays;
  int threads = 0;  // 0 = all cores
  // Keys of the header's "run" that may grow on a rerun (the pairs of a pair-major
  // schedule, a tuning budget): the run is then extended, playing only the new games
  // (game_stream.h). In an extended run, the first stored game that is not the game
  // asked for (a tuning run validated where the larger one searches on) ends the
  // stored games: the stream is cut there (the cut lines kept beside it) and the rest
  // is played, so the run still ends as a fresh run of the larger config.
  std::vector<std::string> growable;
  // Lists of the header's "run" that may gain entries at their end on a rerun (a
  // tournament's entrants and their resolved texts): the stored games are written again
  // in the larger run's order and only the new encounters are played (game_stream.h).
  std::vector<std::string> appendable;
  // Not null: nothing is played, every job is answered with a recorded stream's line
  // (`pitchlab verify` of a run whose games decide the next ones: stream_replay.h); then
  // no output folder and no kept replays (nothing is written), and Play throws
  // StreamReplayEnded when the stream has no line for a job.
  StreamReplay* replay = nullptr;
};

// Called in job order with each game's line (game_stream.h); false stops the run.
using GameSink = std::function<bool(const Job& job, const nlohmann::ordered_json& game)>;

class GameRun {
 public:
  // `header` is everything that defines the run's games (the stream's header).
  GameRun(const nlohmann::ordered_json& header, GameRunOptions options);
  ~GameRun();

  // Plays jobs [first, last) of `schedule`; returns false when the sink stopped it.
  bool Play(const Schedule& schedule, std::int64_t first, std::int64_t last,
            const GameSink& sink);
  bool Play(const Schedule& schedule, const GameSink& sink) {
    return Play(schedule, 0, schedule.size(), sink);
  }
  // Plays the jobs of every part in turn as ONE job list (a tuning generation: each
  // candidate's games), numbered on from the run's next stream number, so the batch
  // runner keeps every thread and rank busy across the parts' boundaries; the stream and
  // the sink see exactly what Play called once per part would give them.
  struct Part {
    const Schedule* schedule;
    std::int64_t first, last;
  };
  bool Play(const std::vector<Part>& parts, const GameSink& sink);
  // Throws std::runtime_error when the stream holds games the run did not ask for (a
  // line after the last game the run took or played: another run's): call when the
  // run has played its last game. The stream is left untouched.
  void CheckNoGamesBeyond(std::int64_t games_of_run) const;
  // Tells `progress` of every game played from now on (not of resumed ones), with
  // `status` as its status text when given.
  void ShowProgress(Progress* progress, Progress::StatusFn status = {}) {
    progress_ = progress;
    status_ = std::move(status);
  }

  std::int64_t games() const { return next_; }       // stream numbers handed out
  std::int64_t played() const { return played_; }    // played by this process
  std::int64_t resumed() const { return resumed_; }  // taken from the stream
  // Games of the run so far (resumed or played) that keep_replays selects.
  std::int64_t replays_selected() const { return replays_selected_; }
  // Games in the stream when it was opened, and those of a run being extended with
  // entrants still to be taken back (0 without a stream).
  std::int64_t stored() const {
    if (stream_ == nullptr) return 0;
    return stream_->existing_games() +
           (stream_->reusable() != nullptr ? stream_->reusable()->size() : 0);
  }

 private:
  // "" when `game` is the game `job` asks for, else the first field that differs.
  std::string StoredGameDifference(const Job& job,
                                   const nlohmann::ordered_json& game) const;
  void CheckStoredGame(const Job& job, const nlohmann::ordered_json& game) const;
  std::int64_t TakeStored(const std::function<Job(std::int64_t)>& job_at,
                          std::int64_t count, const GameSink& sink, bool* stopped);
  // Plays jobs [begin, count) of the list, taking the games of a run being extended with
  // entrants from the stream's side file where they come and playing only the others.
  bool PlayRest(const std::function<Job(std::int64_t)>& job_at, std::int64_t begin,
                std::int64_t count, const GameSink& sink);

  GameRunOptions options_;
  Progress* progress_ = nullptr;
  Progress::StatusFn status_;
  std::unique_ptr<FolderLock> lock_;  // held while the stream is open
  std::unique_ptr<GameStream> stream_;
  std::int64_t next_ = 0;
  std::int64_t played_ = 0;
  std::int64_t resumed_ = 0;
  std::int64_t replays_selected_ = 0;
  std::string previous_scratch_root_;
  bool owns_scratch_root_ = false;
};

// What a whole-schedule run did.
struct GamesPlayed {
  std::int64_t played = 0, resumed = 0, replays_selected = 0;
};

// The usual run of one schedule: a GameRun with a progress line labelled `label`
// (games still to play, games/s, ETA; none when `progress` is false) playing every job.
GamesPlayed PlaySchedule(const Schedule& schedule, const nlohmann::ordered_json& header,
                         const GameRunOptions& options, bool progress,
                         const std::string& label, const GameSink& sink,
                         const Progress::StatusFn& status = {});

}  // namespace pitchlab
