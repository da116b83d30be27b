// Runs from Python: an experiment config (file or text) run by RunExperiment exactly as
// `pitchlab run` does, and a game stream read by the C++ reader, every line's checksum
// checked (experiments/run/stream/stream_reader.h). The package (python/pitchlab/runs.py)
// turns them into result objects and a pandas DataFrame.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "experiments/kinds/experiment_config.h"
#include "experiments/kinds/experiment_runner.h"
#include "experiments/run/stream/stream_reader.h"
#include "python/bindings/bindings.h"

namespace pitchlab::python {
namespace py = pybind11;
namespace {

py::dict Outcome(const ExperimentConfig& config, const RunOutcome& r) {
  py::dict d;
  d["kind"] = config.kind_name();
  d["out_dir"] = r.out_dir;
  d["summary"] = r.summary.dump();  // JSON text: json.loads keeps uint64 seeds exact
  d["markdown"] = r.markdown;
  d["text"] = r.text;
  d["files"] = r.files;
  d["games_played"] = r.games_played;
  d["games_resumed"] = r.games_resumed;
  d["wall_seconds"] = r.wall_seconds;
  return d;
}

py::dict Run(const ExperimentConfig& config, const std::string& out, int threads,
             bool progress) {
  RunOptions options;
  options.out_dir = out.empty() ? "results/" + config.name : out;
  options.threads = threads;
  options.progress = progress;
  RunOutcome r;
  {
    py::gil_scoped_release release;  // Python teams take it per call, on any worker
    r = RunExperiment(config, options);
  }
  return Outcome(config, r);
}

}  // namespace

void BindRuns(py::module_& m) {
  m.def(
      "run_file",
      [](const std::string& path, const std::string& out, int threads, std::int64_t pairs,
         double minutes, const std::vector<std::string>& match, bool progress) {
        ConfigOverrides overrides;
        overrides.pairs = pairs;
        overrides.minutes = minutes;
        overrides.match = match;
        const ExperimentConfig config = LoadExperimentConfig(path, overrides);
        return Run(config, out, threads, progress);
      },
      py::arg("path"), py::arg("out"), py::arg("threads"), py::arg("pairs"),
      py::arg("minutes"), py::arg("match"), py::arg("progress"));
  m.def(
      "run_text",
      [](const std::string& text, const std::string& name, const std::string& out,
         int threads, bool progress, const std::string& command) {
        ExperimentConfig config = ParseExperimentConfig(text, name + ".toml");
        config.command = command;
        return Run(config, out, threads, progress);
      },
      py::arg("text"), py::arg("name"), py::arg("out"), py::arg("threads"),
      py::arg("progress"), py::arg("command"));
  m.def(
      "read_stream",
      [](const std::string& path) {
        std::vector<std::string> lines;
        std::string header, problem;
        {
          py::gil_scoped_release release;
          StreamReader reader(path);
          if (reader.has_header()) header = reader.header().dump();
          nlohmann::ordered_json game;
          while (reader.Next(&game)) lines.push_back(game.dump());
          problem = reader.problem();
        }
        return py::make_tuple(header, lines, problem);
      },
      py::arg("path"),
      "(header JSON, [game line JSON without its crc], problem): every checksum checked; "
      "reading stops at the first bad record, which `problem` names (\"\" = clean end)");
}

}  // namespace pitchlab::python
