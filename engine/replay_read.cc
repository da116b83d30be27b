// Reading replay files (engine/replay.h): every check happens before the data is
// trusted, the checksum (version 2) before the header or any record is interpreted.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <system_error>

#include "base/crc32.h"
#include "base/json_error.h"
#include "engine/replay.h"
#include "engine/replay_codec.h"

namespace pitchlab {
namespace {

using nlohmann::json;
using namespace replay_codec;

TickRecord GetRecord(const unsigned char* p, const std::string& path, std::size_t index,
                     std::uint32_t version) {
  TickRecord t;
  t.tick = static_cast<std::int64_t>(replay_codec::GetU64(p + 0));
  t.time = std::bit_cast<double>(replay_codec::GetU64(p + 8));
  if (!std::isfinite(t.time)) {
    throw std::runtime_error(FileError(
        path, "record " + std::to_string(index) + ": time is not a finite number"));
  }
  t.half = p[16];
  t.game_state = static_cast<GameState>(p[17]);
  t.score = {p[18], p[19]};
  t.call = static_cast<CallKind>(p[20]);
  t.call_team = static_cast<std::int8_t>(p[21]);
  t.foul = static_cast<FoulKind>(p[22]);
  if (version >= 3) {  // older records leave these at their defaults
    t.call_rule = static_cast<CallRule>(p[143]);
    t.restart = static_cast<RestartKind>(p[144]);
    t.restart_team = static_cast<std::int8_t>(p[145]);
    const unsigned allowed =
        version >= 4 ? (kOwnGoalFlag | kClockCallFlag) : kOwnGoalFlag;
    if ((p[146] & ~allowed) != 0) {
      throw std::runtime_error(FileError(
          path, "record " + std::to_string(index) + ": call flags = " +
                    std::to_string(p[146]) + " is out of range; allowed: " +
                    (version >= 4 ? "0 to 3 (bit 0 own goal, bit 1 the clock's call)"
                                  : "0 or 1 (own goal)")));
    }
    t.own_goal = (p[146] & kOwnGoalFlag) != 0;
    t.clock_call = (p[146] & kClockCallFlag) != 0;
  }
  if (const std::string e = RecordRangeError(t); !e.empty()) {
    throw std::runtime_error(
        FileError(path, "record " + std::to_string(index) + ": " + e));
  }
  t.mode = {p[23], p[24]};
  for (int team = 0; team < kTeams; ++team) {
    for (int r = 0; r < kRobotsPerTeam; ++r) t.roles[team][r] = p[25 + team * 5 + r];
  }
  auto pos = [](const unsigned char* q) {
    return replay_codec::PositionFromUnits(
        static_cast<std::int32_t>(replay_codec::GetU32(q)));
  };
  t.ball = {pos(p + 35), pos(p + 39)};
  if (version >= 3) t.spot = {pos(p + 147), pos(p + 151)};
  const unsigned char* body = p + 43;
  for (int team = 0; team < kTeams; ++team) {
    for (int r = 0; r < kRobotsPerTeam; ++r, body += 10) {
      t.robot_pos[team][r] = {pos(body), pos(body + 4)};
      t.robot_heading[team][r] =
          replay_codec::HeadingFromUnits(replay_codec::GetU16(body + 8));
    }
  }
  if (version >= 4) {  // older records leave every velocity 0 (Replay::HasVelocities)
    const unsigned char* q = p + 155;
    // -32768 is never written (the writer clamps to +-32767): a file holding it was
    // not written by WriteReplay.
    auto rate = [&](const char* field) {
      const auto units = static_cast<std::int16_t>(replay_codec::GetU16(q));
      q += 2;
      if (units == -32768) {
        throw std::runtime_error(FileError(
            path, "record " + std::to_string(index) + ": " + field +
                      " = -32768 units is out of range; allowed: -32767..32767"));
      }
      return units;
    };
    t.ball_vel.x = replay_codec::VelocityFromUnits(rate("ball_vel.x"));
    t.ball_vel.y = replay_codec::VelocityFromUnits(rate("ball_vel.y"));
    for (int team = 0; team < kTeams; ++team) {
      for (int r = 0; r < kRobotsPerTeam; ++r) {
        t.robot_vel[team][r].x = replay_codec::VelocityFromUnits(rate("robot_vel.x"));
        t.robot_vel[team][r].y = replay_codec::VelocityFromUnits(rate("robot_vel.y"));
        t.robot_angular_vel[team][r] =
            replay_codec::TurnRateFromUnits(rate("robot_angular_vel"));
      }
    }
  }
  return t;
}

ReplayHeader HeaderFromJson(const json& j) {
  ReplayHeader h;
  const json& home = j.at("home");
  const json& away = j.at("away");
  h.home_name = home.at("name").get<std::string>();
  h.away_name = away.at("name").get<std::string>();
  h.labels[kHome].modes = home.at("modes").get<std::vector<std::string>>();
  h.labels[kHome].roles = home.at("roles").get<std::vector<std::string>>();
  h.labels[kAway].modes = away.at("modes").get<std::vector<std::string>>();
  h.labels[kAway].roles = away.at("roles").get<std::vector<std::string>>();
  const json& field = j.at("field");
  h.field_name = field.at("name").get<std::string>();
  h.field_length = field.at("length").get<double>();
  h.field_width = field.at("width").get<double>();
  h.decision_hz = j.at("decision_hz").get<double>();
  h.half_duration = j.at("half_duration").get<double>();
  h.seed = j.at("seed").get<std::uint64_t>();
  h.config_json = j.at("config_json").get<std::string>();
  return h;
}

void CheckMagic(const std::string& data, const std::string& path) {
  if (data.size() < sizeof kMagic ||
      std::memcmp(data.data(), kMagic, sizeof kMagic) != 0) {
    throw std::runtime_error(FileError(
        path,
        "bad magic: not a pitchlab replay (expected it to start with \"PLREPLAY\")"));
  }
}

// Checks the magic, version and header length; returns the header's length in bytes.
std::size_t CheckPreamble(const std::string& data, const std::string& path,
                          std::uint32_t* version) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  CheckMagic(data, path);
  if (data.size() < kPreambleBytes) {
    throw std::runtime_error(FileError(path, "truncated header (the file ends after " +
                                                 std::to_string(data.size()) +
                                                 " bytes)"));
  }
  *version = replay_codec::GetU32(bytes + 8);
  if (*version < 1 || *version > kReplayVersion) {
    throw std::runtime_error(FileError(
        path, "unsupported version " + std::to_string(*version) +
                  "; this build reads versions 1 to " + std::to_string(kReplayVersion)));
  }
  const std::size_t header_bytes = replay_codec::GetU32(bytes + 12);
  if (header_bytes > kMaxReplayHeaderBytes) {
    throw std::runtime_error(FileError(
        path, "the header declares " + std::to_string(header_bytes) + " bytes; at most " +
                  std::to_string(kMaxReplayHeaderBytes) + " are allowed"));
  }
  if (data.size() - kPreambleBytes < header_bytes) {
    throw std::runtime_error(FileError(
        path, "truncated header (" + std::to_string(header_bytes) + " bytes declared, " +
                  std::to_string(data.size() - kPreambleBytes) + " present)"));
  }
  return header_bytes;
}

// What is wrong with the header's numbers, "" when nothing (a reader must be able to
// trust them: the viewer draws with them, Resimulate plays with them).
std::string HeaderRangeError(const ReplayHeader& h) {
  auto bad = [](const char* key, double v, const char* allowed) {
    return std::string("header '") + key + "' = " + std::to_string(v) +
           "; allowed: " + allowed;
  };
  if (!(h.decision_hz >= 1 && h.decision_hz <= 1e5)) {
    return bad("decision_hz", h.decision_hz, "1 to 100000 Hz");
  }
  if (!(h.half_duration > 0 && h.half_duration <= 1e5)) {
    return bad("half_duration", h.half_duration, "above 0, at most 100000 s");
  }
  if (!(h.field_length > 0 && h.field_length <= 1000)) {
    return bad("field.length", h.field_length, "above 0, at most 1000 m");
  }
  if (!(h.field_width > 0 && h.field_width <= 1000)) {
    return bad("field.width", h.field_width, "above 0, at most 1000 m");
  }
  for (const LabelSet& l : h.labels) {
    if (l.modes.size() >= kNoLabel || l.roles.size() >= kNoLabel) {
      return "header: more than " + std::to_string(kNoLabel - 1) + " mode or role names";
    }
  }
  return "";
}

ReplayHeader ParseHeader(const std::string& data, std::size_t header_bytes,
                         std::uint32_t version, const std::string& path) {
  try {
    const json j = json::parse(data.substr(kPreambleBytes, header_bytes));
    const std::size_t record_bytes = ReplayRecordBytes(version);
    if (j.at("record_bytes").get<std::size_t>() != record_bytes) {
      throw std::runtime_error(
          FileError(path, "header says record_bytes = " + j.at("record_bytes").dump() +
                              "; records of version " + std::to_string(version) +
                              " are " + std::to_string(record_bytes) + " bytes"));
    }
    ReplayHeader h = HeaderFromJson(j);
    if (const std::string e = HeaderRangeError(h); !e.empty()) {
      throw std::runtime_error(FileError(path, e));
    }
    return h;
  } catch (const json::exception& e) {
    throw std::runtime_error(FileError(path, "bad header JSON: " + JsonErrorText(e)));
  }
}

// Without its trailer a file was cut: says where.
[[noreturn]] void FailWithoutTrailer(const unsigned char* body, std::size_t size,
                                     std::size_t trailer_bytes, std::size_t record_size,
                                     const std::string& path) {
  const std::size_t complete = size / record_size;
  const std::size_t stray = size % record_size;
  const unsigned char* tail = body + complete * record_size;
  if (stray > 0 &&
      std::memcmp(tail, kTrailerMagic, std::min(stray, sizeof kTrailerMagic)) == 0) {
    throw std::runtime_error(
        FileError(path, "truncated trailer (" + std::to_string(stray) + " of " +
                            std::to_string(trailer_bytes) + " bytes after " +
                            std::to_string(complete) + " records)"));
  }
  if (stray > 0) {
    throw std::runtime_error(
        FileError(path, "truncated record " + std::to_string(complete) + " (" +
                            std::to_string(stray) + " of " + std::to_string(record_size) +
                            " bytes) and missing trailer"));
  }
  throw std::runtime_error(
      FileError(path, "missing trailer after " + std::to_string(complete) + " records"));
}

std::string ReadReplayBytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw std::runtime_error(FileError(path, "cannot open for reading: it is a folder"));
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(FileError(path, "cannot open for reading"));
  std::string data;
  char buf[1 << 16];
  // The magic first: a file that is not a replay (or /dev/zero) is refused at once.
  std::size_t want = sizeof kMagic;
  while (file) {
    file.read(buf, static_cast<std::streamsize>(std::min(want, sizeof buf)));
    data.append(buf, static_cast<std::size_t>(file.gcount()));
    if (data.size() == sizeof kMagic || (!file && data.size() < sizeof kMagic)) {
      CheckMagic(data, path);
    }
    if (data.size() > kMaxReplayBytes) {
      throw std::runtime_error(FileError(
          path,
          "larger than the limit of " + std::to_string(kMaxReplayBytes) + " bytes"));
    }
    want = sizeof buf;
  }
  if (file.bad()) throw std::runtime_error(FileError(path, "read failed"));
  return data;
}

}  // namespace

Replay ParseReplay(const std::string& data, const std::string& path) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  std::uint32_t version = 0;
  const std::size_t header_bytes = CheckPreamble(data, path, &version);
  const std::size_t trailer_bytes = TrailerBytes(version);
  const std::size_t record_size = ReplayRecordBytes(version);

  // Records and trailer. The trailer carries its own magic, so a file cut anywhere is
  // told apart from a complete one.
  const std::size_t body_begin = kPreambleBytes + header_bytes;
  const std::size_t body = data.size() - body_begin;
  const std::size_t trailer = data.size() - std::min(data.size(), trailer_bytes);
  if (body < trailer_bytes ||
      std::memcmp(bytes + trailer, kTrailerMagic, sizeof kTrailerMagic) != 0) {
    FailWithoutTrailer(bytes + body_begin, body, trailer_bytes, record_size, path);
  }
  const std::size_t record_bytes = body - trailer_bytes;
  const std::uint64_t declared = replay_codec::GetU64(bytes + trailer + 8);
  if (record_bytes % record_size != 0 || declared != record_bytes / record_size) {
    throw std::runtime_error(FileError(
        path, "the trailer declares " + std::to_string(declared) + " ticks but " +
                  std::to_string(record_bytes) + " bytes of records (" +
                  std::to_string(record_size) + " each) precede it"));
  }
  // Before anything is read from the header or the records: damage anywhere (a flipped
  // bit) must not be read as different data.
  if (version >= 2) {
    const std::uint32_t stored = replay_codec::GetU32(bytes + data.size() - 4);
    const std::uint32_t actual = Crc32(std::string_view(data).substr(0, data.size() - 4));
    if (stored != actual) {
      throw std::runtime_error(
          FileError(path, "bad checksum (stored " + Crc32Hex(stored) + ", computed " +
                              Crc32Hex(actual) +
                              "): the file was damaged or changed after it was written"));
    }
  }
  Replay replay;
  replay.version = version;
  replay.header = ParseHeader(data, header_bytes, version, path);
  replay.match_hash = replay_codec::GetU64(bytes + trailer + 16);
  replay.ticks.reserve(declared);
  for (std::size_t i = 0; i < declared; ++i) {
    replay.ticks.push_back(
        GetRecord(bytes + body_begin + i * record_size, path, i, version));
  }
  return replay;
}

Replay ReadReplay(const std::string& path) {
  return ParseReplay(ReadReplayBytes(path), path);
}

}  // namespace pitchlab
