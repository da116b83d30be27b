#include "experiments/metrics/team_stats_json.h"

#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/team_stat_fields.h"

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

double NumberField(const nlohmann::json& j, const std::string& key) {
  const nlohmann::json& v = Field(j, key);
  if (!v.is_number()) {
    throw std::invalid_argument("team statistics: '" + key + "' must be a number");
  }
  return v.get<double>();
}

FoulCounts FoulCountsField(const nlohmann::json& j, const std::string& key) {
  const nlohmann::json& counts = Field(j, key);
  FoulCounts out{};
  for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
    const char* kind = FoulKindName(static_cast<FoulKind>(k));
    // Absent from streams written before the kind existed: never called there.
    out[k] = counts.contains(kind) ? IntField(counts, kind) : 0;
  }
  return out;
}

LabelShares ShareField(const nlohmann::json& j, const std::string& key) {
  const nlohmann::json& v = Field(j, key);
  if (!v.is_object()) {
    throw std::invalid_argument("team statistics: '" + key + "' must be an object");
  }
  LabelShares out;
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
  for (const TeamStatField& f : TeamStatFields()) {
    const std::string key(f.key);
    switch (f.type) {
      case TeamStatType::kCount:
        s.*f.count = IntField(j, key);
        break;
      case TeamStatType::kShare:
        s.*f.share = NumberField(j, key);
        break;
      case TeamStatType::kFoulCounts:
        s.*f.fouls = FoulCountsField(j, key);
        break;
      case TeamStatType::kFoulTotal:
        break;  // derived from the counts it sums
      case TeamStatType::kLabelShares:
        s.*f.shares = ShareField(j, key);
        break;
    }
  }
  return s;
}

nlohmann::ordered_json TeamStatsJson(const TeamStats& s) {
  nlohmann::ordered_json j;
  for (const TeamStatField& f : TeamStatFields()) {
    const std::string key(f.key);
    switch (f.type) {
      case TeamStatType::kCount:
      case TeamStatType::kFoulTotal:
        j[key] = f.CountOf(s);
        break;
      case TeamStatType::kShare:
        j[key] = s.*f.share;
        break;
      case TeamStatType::kFoulCounts: {
        nlohmann::ordered_json counts = nlohmann::ordered_json::object();
        for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
          counts[FoulKindName(static_cast<FoulKind>(k))] = (s.*f.fouls)[k];
        }
        j[key] = counts;
        break;
      }
      case TeamStatType::kLabelShares:
        j[key] = s.*f.shares;
        break;
    }
  }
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

// The counts by kind at `key`; `total` gets their sum (in 64 bits: each count may be
// as large as kMaxCount).
std::string FoulCountsError(const nlohmann::json& j, const std::string& key,
                            std::int64_t* total) {
  if (!j.contains(key) || !j.at(key).is_object()) {
    return "'" + key + "' must be an object of counts by kind";
  }
  *total = 0;
  for (int k = 1; k < static_cast<int>(FoulKind::kCount); ++k) {
    const std::string kind = FoulKindName(static_cast<FoulKind>(k));
    // A kind added after the stream was written (goalkeeper_holding) is absent from
    // older streams: it was never called there, so it counts 0.
    if (!j.at(key).contains(kind)) continue;
    std::int64_t n = 0;
    if (std::string e = CountError(j.at(key), kind, &n); !e.empty()) {
      return "'" + key + "': " + e;
    }
    *total += n;
  }
  return "";
}

// A total must be the sum of the counts it adds up, which are under the key of the
// kFoulCounts row of the same member.
std::string FoulTotalError(const nlohmann::json& j, const TeamStatField& total_field) {
  for (const TeamStatField& f : TeamStatFields()) {
    if (f.type != TeamStatType::kFoulCounts || f.fouls != total_field.fouls) continue;
    std::int64_t total = 0;
    if (std::string e = FoulCountsError(j, std::string(f.key), &total); !e.empty()) {
      return e;
    }
    const nlohmann::json& v = j.at(std::string(total_field.key));
    if (v.get<std::int64_t>() != total) {
      return "'" + std::string(total_field.key) + "' is " + v.dump() + " but the " +
             std::string(total_field.label) + " by kind add up to " +
             std::to_string(total);
    }
  }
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

// What is wrong with the value of `f` in `j`, its range as a count aside.
std::string ValueError(const nlohmann::json& j, const TeamStatField& f) {
  const std::string key(f.key);
  switch (f.type) {
    case TeamStatType::kCount:
      return "";
    case TeamStatType::kShare:
      if (!j.contains(key)) return "missing key '" + key + "'";
      return ShareError(j.at(key), key);
    case TeamStatType::kFoulCounts: {
      std::int64_t total = 0;
      return FoulCountsError(j, key, &total);
    }
    case TeamStatType::kFoulTotal:
      return FoulTotalError(j, f);
    case TeamStatType::kLabelShares:
      return SharesError(j, key);
  }
  return "";
}

}  // namespace

std::string TeamStatsJsonError(const nlohmann::json& j) {
  if (!j.is_object()) return "must be an object, got " + std::string(j.type_name());
  // Every count's range first (a total is compared with its parts only once it is a
  // count), then everything else; each pass in table order.
  for (const TeamStatField& f : TeamStatFields()) {
    if (!f.IsCount()) continue;
    std::int64_t n = 0;
    if (std::string e = CountError(j, std::string(f.key), &n); !e.empty()) return e;
  }
  for (const TeamStatField& f : TeamStatFields()) {
    if (std::string e = ValueError(j, f); !e.empty()) return e;
  }
  return "";
}

}  // namespace pitchlab
