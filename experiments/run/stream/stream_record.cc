#include "experiments/run/stream/stream_record.h"

#include <fmt/format.h>

#include <limits>

#include "base/crc32.h"
#include "experiments/metrics/team_stats_json.h"

namespace pitchlab {
namespace {

using Json = nlohmann::ordered_json;

// The end of a sealed line: ,"crc":"xxxxxxxx"}
constexpr std::string_view kCrcKey = "\"crc\":\"";
constexpr std::size_t kSealBytes = 1 + kCrcKey.size() + 8 + 2;

bool IsHex(std::string_view s) {
  return s.find_first_not_of("0123456789abcdef") == std::string_view::npos;
}

std::string Field(const std::string& key) { return "field '" + key + "'"; }

// "" when game[key] is an integer in [lo, hi]; *value is set to it.
std::string IntegerError(const Json& game, const std::string& key, std::int64_t lo,
                         std::int64_t hi, std::int64_t* value) {
  if (!game.contains(key)) return Field(key) + " is missing";
  const Json& v = game.at(key);
  const bool ok =
      v.is_number_integer() &&
      !(v.is_number_unsigned() &&
        v.get<std::uint64_t>() >
            static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) &&
      v.get<std::int64_t>() >= lo && v.get<std::int64_t>() <= hi;
  if (!ok)
    return fmt::format("{} must be an integer in [{}, {}], got {}", Field(key), lo, hi,
                       v.dump());
  *value = v.get<std::int64_t>();
  return "";
}

std::string StringError(const Json& game, const std::string& key) {
  if (!game.contains(key)) return Field(key) + " is missing";
  const Json& v = game.at(key);
  if (!v.is_string() || v.get<std::string>().empty()) {
    return Field(key) + " must be a non-empty string, got " + v.dump();
  }
  return "";
}

std::string ScoreAndStatsError(const Json& game) {
  if (!game.contains("score")) return Field("score") + " is missing";
  const Json& score = game.at("score");
  constexpr std::int64_t kMaxGoals = 1'000'000'000;
  if (!score.is_array() || score.size() != 2 || !score[0].is_number_integer() ||
      !score[1].is_number_integer() || score[0].get<std::int64_t>() < 0 ||
      score[1].get<std::int64_t>() < 0 || score[0].get<std::int64_t>() > kMaxGoals ||
      score[1].get<std::int64_t>() > kMaxGoals) {
    return Field("score") + " must be [home goals, away goals], got " + score.dump();
  }
  if (!game.contains("stats")) return Field("stats") + " is missing";
  const Json& stats = game.at("stats");
  if (!stats.is_object()) return Field("stats") + " must be an object";
  const char* sides[2] = {"home", "away"};
  for (int t = 0; t < 2; ++t) {
    const std::string where = std::string("stats.") + sides[t];
    if (!stats.contains(sides[t])) return Field(where) + " is missing";
    if (std::string e = TeamStatsJsonError(stats.at(sides[t])); !e.empty()) {
      return Field(where) + ": " + e;
    }
    const Json& goals = stats.at(sides[t]).at("goals");
    if (goals != score[t]) {
      return fmt::format("{} is {} but {} is {}", Field(where + ".goals"), goals.dump(),
                         Field(fmt::format("score[{}]", t)), score[t].dump());
    }
  }
  return "";
}

// A forfeited game's "forfeit" (game_stream.h), when the line has one.
std::string ForfeitError(const Json& game) {
  if (!game.contains("forfeit")) return "";
  const Json& f = game.at("forfeit");
  if (!f.is_object()) return Field("forfeit") + " must be an object {team, tick, reason}";
  if (!f.contains("team") || (f.at("team") != "home" && f.at("team") != "away")) {
    return Field("forfeit.team") + " must be \"home\" or \"away\", got " +
           (f.contains("team") ? f.at("team").dump() : std::string("nothing"));
  }
  std::int64_t tick = 0;
  if (std::string e =
          IntegerError(f, "tick", 0, std::numeric_limits<std::int64_t>::max(), &tick);
      !e.empty()) {
    return "in field 'forfeit': " + e;
  }
  if (std::string e = StringError(f, "reason"); !e.empty())
    return "in field 'forfeit': " + e;
  return "";
}

}  // namespace

std::string SealRecord(const Json& record) {
  std::string text = record.dump();
  const std::string crc = Crc32Hex(Crc32(text));
  text.pop_back();  // the closing '}'
  if (text.size() > 1) text += ',';
  text += std::string(kCrcKey) + crc + "\"}";
  return text;
}

std::string ParseUnsealed(std::string_view line, Json* record) {
  Json j = Json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return "not JSON (a torn or damaged line)";
  if (!j.is_object()) return "not a JSON object";
  *record = std::move(j);
  return "";
}

std::string OpenRecord(std::string_view line, Json* record) {
  const std::size_t n = line.size();
  const bool sealed = n >= kSealBytes && line.substr(n - 2) == "\"}" &&
                      line.substr(n - 10 - kCrcKey.size(), kCrcKey.size()) == kCrcKey &&
                      (line[n - kSealBytes] == ',' || line[n - kSealBytes] == '{') &&
                      IsHex(line.substr(n - 10, 8));
  if (!sealed) {
    Json j;
    if (std::string e = ParseUnsealed(line, &j); !e.empty()) return e;
    return "no checksum (no 'crc' as its last key)";
  }
  std::string text(line.substr(0, n - kSealBytes));
  if (line[n - kSealBytes] == '{') text += '{';
  text += '}';
  if (Crc32Hex(Crc32(text)) != line.substr(n - 10, 8)) {
    Json j;
    if (std::string e = ParseUnsealed(line, &j); !e.empty()) return e;
    return "bad checksum (the line was changed after it was written)";
  }
  Json j;
  if (std::string e = ParseUnsealed(text, &j); !e.empty()) return e;
  if (j.contains("crc")) return "two 'crc' fields";
  *record = std::move(j);
  return "";
}

std::string GameLineError(const Json& game, std::int64_t expected_job) {
  if (!game.is_object()) return "not a JSON object";
  std::int64_t v = 0;
  constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
  if (std::string e = IntegerError(game, "job", 0, kMax, &v); !e.empty()) return e;
  if (v != expected_job) {
    return fmt::format("{} is {}, expected {} (the games follow each other in order)",
                       Field("job"), v, expected_job);
  }
  if (std::string e =
          IntegerError(game, "encounter", 0, std::numeric_limits<int>::max(), &v);
      !e.empty()) {
    return e;
  }
  if (std::string e = IntegerError(game, "pair", 0, kMax, &v); !e.empty()) return e;
  if (std::string e = IntegerError(game, "side", 0, 1, &v); !e.empty()) return e;
  for (const char* key : {"home", "away"}) {
    if (std::string e = StringError(game, key); !e.empty()) return e;
  }
  if (!game.contains("seed")) return Field("seed") + " is missing";
  if (!game.at("seed").is_number_unsigned() &&
      !(game.at("seed").is_number_integer() &&
        game.at("seed").get<std::int64_t>() >= 0)) {
    return Field("seed") + " must be an integer in [0, 2^64), got " +
           game.at("seed").dump();
  }
  if (!game.contains("hash")) return Field("hash") + " is missing";
  const Json& hash = game.at("hash");
  if (!hash.is_string() || hash.get<std::string>().size() != 16 ||
      !IsHex(hash.get<std::string>())) {
    return Field("hash") + " must be 16 lowercase hex digits, got " + hash.dump();
  }
  if (std::string e = ForfeitError(game); !e.empty()) return e;
  return ScoreAndStatsError(game);
}

}  // namespace pitchlab
