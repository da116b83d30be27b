// Following a run whose games decide which games come next (a tuning run's candidates)
// through its recorded stream, for `pitchlab verify` (stream_verify.h): such a run has
// no schedule its header alone defines, so its own loop is run again on a GameRun whose
// options name a StreamReplay (game_run.h) and, instead of playing, each job it asks
// for is answered with the stream's line of that job number, after comparing the two
// (DifferenceFromJob, stream_schedule.h) -- the way a resumed run takes its stored
// games. A line that is not the game asked for is a problem and the loop goes on with
// that line's result, so every bad line is reported, not only the first; a job the
// stream holds no line for ends the loop (StreamReplayEnded: a problem for a finished
// run, which must hold every game of its schedule); the lines left when the loop is
// done are not in the run's schedule (a problem each). Read only: nothing is written,
// no folder is locked.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "experiments/run/job.h"

namespace pitchlab {

class StreamReader;

struct StreamReplayReport {
  // False: the run could not be followed (its notes say why), only its lines are
  // checked.
  bool followed = true;
  std::int64_t games = 0;             // the jobs the run's loop asked for and got
  std::vector<std::string> problems;  // "FILE:LINE: ..."
  std::vector<std::string> notes;     // what is not counted (an unfinished run's end)
};

// Thrown by StreamReplay::Take, through the run's loop, when the stream holds no line
// for the job asked for; whoever runs the loop catches it.
struct StreamReplayEnded : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class StreamReplay {
 public:
  // The game stream at `path` (games.jsonl or .gz). `finished`: the run is finished (its
  // folder has a manifest), so a job past the stream's last line is a problem (else a
  // note: an unfinished run stops there). Throws std::runtime_error when it cannot be
  // read.
  StreamReplay(const std::string& path, bool finished);
  ~StreamReplay();
  StreamReplay(const StreamReplay&) = delete;
  StreamReplay& operator=(const StreamReplay&) = delete;

  // The stream's line of job `job.index`, compared with `job` (a difference is recorded
  // as a problem and the line returned all the same). Throws StreamReplayEnded when the
  // stream has no line for it (at its end, or past a damaged or missing line, which
  // the stream's reading reports).
  nlohmann::ordered_json Take(const Job& job);
  // The loop is done (or ended): the lines it did not ask for are problems (unless it
  // ended for want of lines). Call once.
  StreamReplayReport Finish();

 private:
  std::string path_;
  bool finished_ = false;
  bool ended_ = false;
  std::unique_ptr<StreamReader> reader_;
  StreamReplayReport report_;
};

// How a kind whose games depend on their results follows a stream of its own: the run
// its header's "run" defines (specs read relative to `specs_dir`), its loop fed by a
// StreamReplay of `path`; nullopt when the header is no header of this kind's. Throws
// std::runtime_error for a header of the kind that does not define a run.
struct StreamReplayOptions {
  std::string specs_dir;  // "" = the current directory
  bool finished = false;  // StreamReplay's
};
using StreamReplayOf = std::function<std::optional<StreamReplayReport>(
    const nlohmann::ordered_json& run, const std::string& path,
    const StreamReplayOptions& options)>;

}  // namespace pitchlab
