// Replays: a compact record of every tick of a match, written to a binary file and
// exportable as JSON lines.
//
// File layout, version 4, every integer little-endian whatever the host:
//   8 bytes   magic "PLREPLAY"
//   u32       format version (kReplayVersion)
//   u32       header length N (bytes)
//   N bytes   the header as UTF-8 JSON, keys: "format" ("pitchlab-replay"), "version",
//             "record_bytes", "home" and "away" (each {"name","modes","roles"}),
//             "field" ({"name","length","width"}), "decision_hz", "half_duration",
//             "seed", "config_json"
//   K records of kReplayRecordBytes = 219 bytes each, one per tick:
//     off  0  i64     tick
//     off  8  f64     time (s), the IEEE-754 bit pattern (stored exactly)
//     off 16  u8      half
//     off 17  u8      game_state (GameState)
//     off 18  u8 x2   score home, away
//     off 20  u8      call (CallKind)
//     off 21  i8      call_team
//     off 22  u8      foul (FoulKind)
//     off 23  u8 x2   mode home, away (label indices, 0xFF none)
//     off 25  u8 x10  roles, home robots 0..4 then away robots 0..4
//     off 35  i32 x2  ball x, y in units of 0.1 mm
//     off 43  10 x {i32 x, i32 y in 0.1 mm; u16 heading in 2^-16 turns}, home robots
//             0..4 then away robots 0..4
//     off 143 u8      call_rule (CallRule: the rule that made the call)
//     off 144 u8      restart (RestartKind: the restart that follows the call)
//     off 145 i8      restart_team (-1: nobody's)
//     off 146 u8      call flags: bit 0 own goal; bit 1 (version 4 on) the clock's call
//             falls on this tick too, after the call (clock_call); the other bits 0
//     off 147 i32 x2  spot x, y in units of 0.1 mm (the free ball's call position;
//             0 for other calls)
//     off 155 i16 x2  ball velocity vx, vy in mm/s
//     off 159 10 x {i16 vx, i16 vy in mm/s; i16 turn rate in 0.01 rad/s}, home robots
//             0..4 then away robots 0..4
//   trailer   8 bytes magic "PLREPEND", u64 tick count K, u64 match hash, u32 CRC-32
//             (base/crc32.h) of every byte of the file before it
// Version 3 has 155-byte records (offsets 0..154 above, no velocities); ReadReplay
// reads it with every velocity 0 and Replay::HasVelocities() false (a reader must ask:
// 0 there means "not recorded", not "at rest"). Version 2 has 143-byte records (offsets
// 0..142, no rule, restart, flags, spot or velocities); ReadReplay reads it with those
// fields at their defaults (rule and restart none, restart team -1, no own goal, spot
// 0). Version 1 is version 2 without the CRC-32 (a 24-byte trailer). ReadReplay still
// parses it (Replay::version tells), but nothing in it guards against damage, so
// `pitchlab replay` / `view` refuse it unless --verify re-simulates it from its header
// and every tick and the match hash agree (StoredAs: only the fields its version holds).
// A position v (m) is stored as round(v * 1e4) (error <= 0.05 mm), a heading h (rad) as
// round(h / 2pi * 65536) mod 65536 (error <= pi / 65536 rad, about 4.8e-5 rad) and read
// back in [-pi, pi). A velocity v (m/s) is stored as round(v * 1000) (error <= 0.5
// mm/s), a turn rate w (rad/s) as round(w * 100) (error <= 0.005 rad/s), both clamped
// to +-32767 units: they saturate at +-32.767 m/s and +-327.67 rad/s (robots reach
// about 2.9 m/s and 70 rad/s, a kicked ball about 10 m/s), so a stored value of
// +-32.767 m/s (+-327.67 rad/s) means "that or faster". Bytes per tick: 219 (version 3:
// 155); a 5-minute match at 60 Hz (18,000 ticks) takes about 3.9 MB (version 3: 2.8 MB),
// a 10-minute one about 7.9 MB.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "base/text_file.h"
#include "engine/referee/call.h"
#include "engine/team.h"
#include "engine/world_state.h"

namespace pitchlab {

inline constexpr std::uint32_t kReplayVersion = 4;
inline constexpr std::size_t kReplayRecordBytes = 219;
// Record size of a file of format `version` (1 and 2: 143 bytes; 3: 155).
inline constexpr std::size_t ReplayRecordBytes(std::uint32_t version) {
  return version < 3 ? 143 : version < 4 ? 155 : kReplayRecordBytes;
}
// What ReadReplay accepts at most: the longest match the match config allows (two
// halves of 3600 s at 1000 Hz) takes about 1.58 GB; the header is a few kB.
inline constexpr std::size_t kMaxReplayBytes = std::size_t{1600} << 20;
inline constexpr std::size_t kMaxReplayHeaderBytes = std::size_t{1} << 20;

struct ReplayHeader {
  std::string home_name, away_name;
  std::array<LabelSet, kTeams> labels;
  std::string field_name = "mirosot";
  double field_length = 2.20, field_width = 1.80;
  double decision_hz = 60.0;
  double half_duration = 300.0;
  std::uint64_t seed = 0;
  std::string config_json;  // the match config, for provenance
};

struct TickRecord {
  std::int64_t tick = 0;
  double time = 0.0;  // (s)
  std::uint8_t half = 0;
  GameState game_state = GameState::kPlay;
  std::array<std::uint8_t, kTeams> score{0, 0};
  CallKind call = CallKind::kNone;  // the call made at the end of this tick
  std::int8_t call_team = -1;
  FoulKind foul = FoulKind::kNone;
  CallRule call_rule = CallRule::kNone;      // version 3 on
  RestartKind restart = RestartKind::kNone;  // version 3 on
  std::int8_t restart_team = -1;             // version 3 on
  bool own_goal = false;                     // version 3 on
  // Version 4 on: the half (or the match) ended on this tick as well: the clock's call
  // (half_time when `half` is 0, full_time when it is 1) follows `call`, and `restart`
  // is the clock's, the one that happens (a goal on the last tick of the first half is
  // followed by away's kick-off, not the conceder's).
  bool clock_call = false;
  Vec2 spot;      // (m) version 3 on; kFreeBall's position
  Vec2 ball;      // (m)
  Vec2 ball_vel;  // (m/s) version 4 on
  std::array<std::array<Vec2, kRobotsPerTeam>, kTeams> robot_pos{};        // (m)
  std::array<std::array<double, kRobotsPerTeam>, kTeams> robot_heading{};  // (rad)
  // Version 4 on: each robot's velocity (m/s) and turn rate (rad/s), world frame.
  std::array<std::array<Vec2, kRobotsPerTeam>, kTeams> robot_vel{};
  std::array<std::array<double, kRobotsPerTeam>, kTeams> robot_angular_vel{};
  std::array<std::uint8_t, kTeams> mode{kNoLabel, kNoLabel};
  std::array<std::array<std::uint8_t, kRobotsPerTeam>, kTeams> roles{
      {{kNoLabel, kNoLabel, kNoLabel, kNoLabel, kNoLabel},
       {kNoLabel, kNoLabel, kNoLabel, kNoLabel, kNoLabel}}};

  friend bool operator==(const TickRecord&, const TickRecord&) = default;
};

struct Replay {
  ReplayHeader header;
  std::vector<TickRecord> ticks;
  std::uint64_t match_hash = 0;
  // Of the file it was read from (1: no checksum; 1 and 2: no rule, restart, own-goal
  // flag or spot in the records; 1 to 3: no velocities).
  std::uint32_t version = kReplayVersion;
  // Whether the ticks hold velocities (version 4 on); without them every ball_vel,
  // robot_vel and robot_angular_vel is 0, which says nothing about the motion.
  bool HasVelocities() const { return version >= 4; }
};

// Builds a TickRecord from the state after a tick (unquantised; scores above 255 are
// stored as 255). `call` may be null (no call this tick).
TickRecord MakeTickRecord(const WorldState& world,
                          const std::array<TeamCommand, kTeams>& cmds, const Call* call);

// Binary I/O. Write goes through WriteFileAtomically (base/text_file.h:
// a temporary file, fsync, rename; `target` says whether an existing device such as
// /dev/null is written into rather than refused), so a failed write never leaves a half
// file under the final name; it throws std::runtime_error naming the file when it
// cannot write, std::invalid_argument when a record cannot be stored (see
// QuantiseTick). Read throws std::runtime_error naming the file and what is wrong
// (cannot open, bad magic, unsupported version, truncated header, header too large,
// bad header JSON, a header value out of range, truncated record N, missing or
// truncated trailer, tick count mismatch, bad checksum, a field out of range); it reads
// at most kMaxReplayBytes and stops at the magic when the file is not a replay.
void WriteReplay(const Replay& replay, const std::string& path,
                 WriteTarget target = WriteTarget::kRegularFile);
Replay ReadReplay(const std::string& path);
// The same checks on a replay file's bytes (`path` only names it in messages).
Replay ParseReplay(const std::string& data, const std::string& path);
// The stored (quantised) values round-trip exactly: Read(Write(r)) == Quantise(r), and
// Quantise(Quantise(t)) == Quantise(t). Velocities and turn rates beyond the stored range
// saturate (see above). Throws std::invalid_argument naming the tick and the field for a
// non-finite position, heading, velocity or turn rate or a position beyond +-214 km.
TickRecord QuantiseTick(const TickRecord& t);
// QuantiseTick(t) with the fields a file of `version` does not hold at the defaults it
// reads them as (1 and 2: rule, restart, restart team, own goal, spot; 1 to 3: the
// velocities): what ReadReplay gives for t from such a file. Comparing a re-simulation
// with an old file compares these.
TickRecord StoredAs(const TickRecord& t, std::uint32_t version);
// One JSON object per line, each ending in '\n'. Line 1: {"type":"header", the header
// fields as in the file (above), "ticks": K, "match_hash": 16 lowercase hex digits}.
// Then one line per tick, of the quantised values, keys in this order:
//   {"tick":N,"time":s (6 decimals),"half":H,"game_state":"play"|...,"score":[h,a],
//    "call":"goal"|... and "call_team":T only when a call was made ("foul":"..." too when
//    it names a foul), then with a call also "rule":"wall_pin"|... (CallRuleName),
//    "restart":"free_ball"|... (RestartKindName), "restart_team":T (-1: nobody),
//    "own_goal":true|false and "spot":[x,y] (m, 4 decimals; free balls
//    only),"ball":[x,y],"ball_vel":[vx,vy],"robots":{"home":[[x,y,heading],...5],
//    "away":[...]},"robot_vel":{"home":[[vx,vy,angular_vel],...5],"away":[...]},
//    "mode":{"home":"name","away":"name"},"roles":{"home":[5 names],"away":[...]}}
// with positions in m (4 decimals), headings in rad (6 decimals), velocities in m/s (3
// decimals), turn rates in rad/s (2 decimals: both exactly the stored units) and label
// names as in engine/label_name.h. A replay without velocities (version 1 to 3) has no
// "ball_vel" or "robot_vel", and its header line keeps the file's "version" and
// "record_bytes". The output is byte-identical for the same replay, and for a replay and
// its read-back copy. Throws std::runtime_error when the stream fails.
void ExportReplayJsonl(const Replay& replay, std::ostream& out);

}  // namespace pitchlab
