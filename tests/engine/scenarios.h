// Fixed matches for the determinism and golden-hash tests, and playing them with the
// test teams. See tests/engine/golden/README.md.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/match.h"
#include "engine/replay.h"
#include "tests/engine/test_teams.h"

namespace pitchlab::testing {

struct Scenario {
  std::string name;  // the key of its hash in tests/engine/golden/hashes.json
  MatchConfig config;
  std::uint64_t seed = 2026;
};

// Two WobblyChasers, 2 x 20 s, seed 2026, each scenario varying one thing that reaches
// different code: the camera model, the field geometry, the tick and sub-step rates.
// Never change a scenario in place: every toolchain's stored hash would go stale. Add a
// new one (and refresh), or remove one together with its hashes.
inline std::vector<Scenario> GoldenScenarios() {
  MatchConfig base;
  base.half_duration = 20.0;  // (s)

  MatchConfig camera = base;
  camera.camera.position_noise = 0.002;  // (m)
  camera.camera.heading_noise = 0.02;    // (rad)
  camera.camera.latency_ticks = 2;

  MatchConfig vsss = base;
  vsss.field = FieldPreset("vsss");

  MatchConfig rates = base;
  rates.decision_hz = 30.0;
  rates.substeps = 4;

  // FIRA's automatic referee (referee.profile = fira), also at its own 66 Hz frame rate.
  MatchConfig fira = base;
  fira.referee.profile = RefereeProfile::kFira;
  MatchConfig fira66 = fira;
  fira66.decision_hz = 66.0;

  return {{"mirosot_default", base}, {"camera_noise_latency", camera},
          {"vsss_field", vsss},      {"30hz_4substeps", rates},
          {"fira_referee", fira},    {"fira_referee_66hz", fira66}};
}

struct Played {
  MatchResult result;
  Replay replay;  // empty ticks unless recorded
};

// Plays a whole match; `home` and `away` are Reset by the match.
inline Played PlayMatch(const MatchConfig& config, Team& home, Team& away,
                        std::uint64_t seed, bool record) {
  Match match(config, home, away, seed);
  match.RecordReplay(record);
  Played p;
  p.result = match.Run();
  p.replay = match.TakeReplay();
  return p;
}

inline Played PlayChasers(const MatchConfig& config, std::uint64_t seed, bool record) {
  WobblyChaser home, away;
  return PlayMatch(config, home, away, seed, record);
}

}  // namespace pitchlab::testing
