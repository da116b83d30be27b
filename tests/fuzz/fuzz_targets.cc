#include "tests/fuzz/fuzz_targets.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "base/crc32.h"
#include "base/text_file.h"
#include "engine/replay.h"
#include "experiments/kinds/experiment_config.h"
#include "experiments/run/stream/stream_record.h"
#include "strategies/core/registry.h"
#include "tests/engine/replay_test_util.h"

namespace pitchlab::fuzz {
namespace {

std::string Source(const std::string& relative) {
  return ReadTextFile(std::string(PITCHLAB_SOURCE_DIR) + "/" + relative, "fuzz seed");
}

// Read as a config in experiments/, beside the seeds: their paths are relative to it.
void RunConfig(const std::string& input, const std::string&) {
  ParseExperimentConfig(input,
                        std::string(PITCHLAB_SOURCE_DIR) + "/experiments/fuzz.toml", {});
}

void RunSpec(const std::string& input, const std::string&) { ResolveStrategy(input); }

void RunParams(const std::string& input, const std::string& work) {
  const std::string path = work + "/params.toml";
  std::ofstream(path, std::ios::binary | std::ios::trunc) << input;  // no fsync: speed
  ResolveStrategy("principle(params=" + path + ")");
}

void RunReplay(const std::string& input, const std::string&) {
  ParseReplay(input, "fuzz.plr");
}

std::string ResealReplay(const std::string& input) {
  if (input.size() < 4) return input;
  std::string out = input.substr(0, input.size() - 4);
  const std::uint32_t crc = Crc32(out);
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<char>((crc >> (8 * k)) & 0xFF));
  return out;
}

void RunRecord(const std::string& input, const std::string&) {
  nlohmann::ordered_json record;
  if (const std::string e = OpenRecord(input, &record); !e.empty()) {
    throw std::invalid_argument(e);
  }
  if (const std::string e = GameLineError(record, 0); !e.empty()) {
    throw std::invalid_argument(e);
  }
}

std::string ResealRecord(const std::string& input) {
  const auto j = nlohmann::ordered_json::parse(input, nullptr, false);
  if (j.is_discarded() || !j.is_object()) return input;
  nlohmann::ordered_json inner = j;
  inner.erase("crc");
  return SealRecord(inner);
}

std::string ReplaySeed(int ticks) {
  const std::string path = std::string(PITCHLAB_BINARY_DIR) + "/test_tmp/fuzz_seed_" +
                           std::to_string(ticks) + ".plr";
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  WriteReplay(testing::MakeReplay(ticks), path);
  std::string bytes = ReadTextFile(path, "replay");
  std::filesystem::remove(path);
  return bytes;
}

// A game line as GameJson writes it (the shape stream_record.h checks).
std::string RecordSeed() {
  nlohmann::ordered_json stats = {{"goals", 2},
                                  {"own_goals", 0},
                                  {"disallowed_goals", 0},
                                  {"fouls_total", 1},
                                  {"fouls",
                                   {{"goal_area_defenders", 1},
                                    {"penalty_area_defenders", 0},
                                    {"goal_area_attackers", 0},
                                    {"goalkeeper_charge", 0},
                                    {"goalkeeper_holding", 0}}},
                                  {"stalemates", 0},
                                  {"passes", 3},
                                  {"shots", 4},
                                  {"possession", 0.5},
                                  {"mode_share", {{"attack", 0.5}}},
                                  {"role_share", {{"keeper", 1.0}}}};
  nlohmann::ordered_json away = stats;
  away["goals"] = 1;
  const nlohmann::ordered_json game = {{"job", 0},
                                       {"encounter", 0},
                                       {"pair", 0},
                                       {"side", 0},
                                       {"home", "chaser"},
                                       {"away", "wall"},
                                       {"seed", 12345},
                                       {"score", {2, 1}},
                                       {"hash", "0123456789abcdef"},
                                       {"stats", {{"home", stats}, {"away", away}}}};
  return SealRecord(game);
}

}  // namespace

std::vector<Target> Targets() {
  std::vector<std::string> configs;
  for (const char* name :
       {"quick_look", "k1_sweep", "round_robin", "paper_replication", "tune_principle"}) {
    configs.push_back(Source(std::string("experiments/") + name + ".toml"));
  }
  return {
      {"config", configs, RunConfig, nullptr},
      {"spec",
       {"principle(k1=0.8,swap_margin=0.1)", "chaser", "simurosot_default",
        "wall(wall_margin=0.1)",
        "principle(params=" + std::string(PITCHLAB_SOURCE_DIR) +
            "/results/tune_principle/best.toml)"},
       RunSpec,
       nullptr},
      {"params",
       {Source("results/tune_principle/best.toml"), "[params]\nk1 = 0.5\n"},
       RunParams,
       nullptr},
      {"replay", {ReplaySeed(3), ReplaySeed(20)}, RunReplay, ResealReplay},
      {"record", {RecordSeed()}, RunRecord, ResealRecord},
  };
}

}  // namespace pitchlab::fuzz
