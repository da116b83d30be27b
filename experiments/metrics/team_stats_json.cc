#include "experiments/metrics/team_stats_json.h"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace pitchlab {
namespace {

const nlohmann::json& Field(const nlohmann::json& j, const std::string& key) {
  if (!j.is_object() || !j.contains(key)) {
    throw std::invalid_argument("team statistics: missing key '" + key + "'");
  }
  return j.at(key);
}

int IntField(const nlohmann::json& j, const std::string& key) {
  const nlohmann::json& v = Field(j, key);
  if (!v.is_number_integer()) {
    throw std::invalid_argument("team statistics: '" + key + "' must be an integer");
  }
  return v.get<int>();
}

std::map<std::string, double> ShareField(const nlohmann::json& j, const std::string& key) {
  const nlohmann::json& v = Field(j, key);
  if (!v.is_object()) {
    throw std::invalid_argument("team statistics: '" + key + "' must be an object");
  }
  std::map<std::string, double> out;
  for (const auto& [name, share] : v.items()) {
    if (!share.is_number()) {
      throw std::invalid_argument("team statistics: '" + key + "." + name +
                                  "' must be a number");
    }
    out[name] = share.get<double>();
  }
  return out;
}

}  // namespace

TeamStats TeamStatsFromJson(const nlohmann::json& j) {
  TeamStats s;
  s.goals = IntField(j, "goals");
  s.own_goals = IntField(j, "own_goals");
  s.disallowed_goals = IntField(j, "disallowed_goals");
  const nlohmann::json& fouls = Field(j, "fouls");
  for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
    const char* kind = FoulKindName(static_cast<FoulKind>(k));
    // Absent from streams written before the kind existed: never called there.
    s.fouls[k] = fouls.contains(kind) ? IntField(fouls, kind) : 0;
  }
  s.stalemates = IntField(j, "stalemates");
  const nlohmann::json& possession = Field(j, "possession");
  if (!possession.is_number()) {
    throw std::invalid_argument("team statistics: 'possession' must be a number");
  }
  s.possession = possession.get<double>();
  s.passes = IntField(j, "passes");
  s.shots = IntField(j, "shots");
  s.mode_share = ShareField(j, "mode_share");
  s.role_share = ShareField(j, "role_share");
  return s;
}

nlohmann::ordered_json TeamStatsJson(const TeamStats& s) {
  nlohmann::ordered_json j;
  j["goals"] = s.goals;
  j["own_goals"] = s.own_goals;
  j["disallowed_goals"] = s.disallowed_goals;
  nlohmann::ordered_json fouls = nlohmann::ordered_json::object();
  for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
    fouls[FoulKindName(static_cast<FoulKind>(k))] = s.fouls[k];
  }
  j["fouls"] = fouls;
  j["fouls_total"] = s.TotalFouls();
  j["stalemates"] = s.stalemates;
  j["possession"] = s.possession;
  j["passes"] = s.passes;
  j["shots"] = s.shots;
  j["mode_share"] = s.mode_share;
  j["role_share"] = s.role_share;
  return j;
}

namespace {

constexpr std::int64_t kMaxCount = 1'000'000'000;

std::string CountError(const nlohmann::json& j, const std::string& key,
                       std::int64_t* value) {
  if (!j.contains(key)) return "missing key '" + key + "'";
  const nlohmann::json& v = j.at(key);
  if (!v.is_number_integer() || v.get<std::int64_t>() < 0 ||
      v.get<std::int64_t>() > kMaxCount ||
      (v.is_number_unsigned() && v.get<std::uint64_t>() > kMaxCount)) {
    return "'" + key + "' must be an integer in [0, 1000000000], got " + v.dump();
  }
  *value = v.get<std::int64_t>();
  return "";
}

std::string ShareError(const nlohmann::json& v, const std::string& key) {
  if (!v.is_number() || !(v.get<double>() >= 0.0 && v.get<double>() <= 1.0)) {
    return "'" + key + "' must be a number in [0, 1], got " + v.dump();
  }
  return "";
}

std::string SharesError(const nlohmann::json& j, const std::string& key) {
  if (!j.contains(key)) return "missing key '" + key + "'";
  if (!j.at(key).is_object()) return "'" + key + "' must be an object";
  for (const auto& [name, share] : j.at(key).items()) {
    if (std::string e = ShareError(share, key + "." + name); !e.empty()) return e;
  }
  return "";
}

}  // namespace

std::string TeamStatsJsonError(const nlohmann::json& j) {
  if (!j.is_object()) return "must be an object, got " + std::string(j.type_name());
  std::int64_t n = 0;
  for (const char* key : {"goals", "own_goals", "disallowed_goals", "fouls_total",
                          "stalemates", "passes", "shots"}) {
    if (std::string e = CountError(j, key, &n); !e.empty()) return e;
  }
  if (!j.contains("fouls") || !j.at("fouls").is_object()) {
    return "'fouls' must be an object of counts by kind";
  }
  std::int64_t total = 0;
  for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
    const std::string kind = FoulKindName(static_cast<FoulKind>(k));
    // A kind added after the stream was written (goalkeeper_holding) is absent from
    // older streams: it was never called there, so it counts 0.
    if (!j.at("fouls").contains(kind)) continue;
    if (std::string e = CountError(j.at("fouls"), kind, &n); !e.empty()) {
      return "'fouls': " + e;
    }
    total += n;
  }
  if (j.at("fouls_total").get<std::int64_t>() != total) {
    return "'fouls_total' is " + j.at("fouls_total").dump() +
           " but the fouls by kind add up to " + std::to_string(total);
  }
  if (!j.contains("possession")) return "missing key 'possession'";
  if (std::string e = ShareError(j.at("possession"), "possession"); !e.empty()) return e;
  for (const char* key : {"mode_share", "role_share"}) {
    if (std::string e = SharesError(j, key); !e.empty()) return e;
  }
  return "";
}

}  // namespace pitchlab
