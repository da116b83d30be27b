// Helpers for the SimuroSot tests: hand-made team views, an ideal-kinematics stepper
// for scripted closed-loop checks, and building small SimuroSot libraries with the
// system compiler.
#pragma once

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "engine/field_geometry.h"
#include "engine/team.h"

namespace pitchlab::testing {

inline const FieldGeometry& MiroSotField() {
  static const FieldGeometry field = FieldPreset("mirosot");
  return field;
}

// A view of the mirosot field in play: every robot of both teams parked along the side
// walls (facing +x), the ball at the centre at rest.
inline TeamView ParkedView() {
  TeamView v;
  v.field = &MiroSotField();
  v.game_state = GameState::kPlay;
  v.half_duration = 300.0;
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    v.us[i].pos = {-0.9 + 0.3 * i, -0.85};
    v.them[i].pos = {-0.9 + 0.3 * i, 0.85};
  }
  return v;
}

// Moves our robots as ideal differential-drive robots would under `cmd` for one tick
// (wheel speeds clamped, no motor lag, no collisions).
inline void StepKinematics(TeamView& v, const TeamCommand& cmd) {
  for (int i = 0; i < kRobotsPerTeam; ++i) {
    BodyState& b = v.us[i];
    const double l =
        std::clamp(cmd.wheels[i].left, -v.max_wheel_speed, v.max_wheel_speed);
    const double r =
        std::clamp(cmd.wheels[i].right, -v.max_wheel_speed, v.max_wheel_speed);
    const double speed = 0.5 * (l + r);
    b.angular_vel = (r - l) / v.wheel_track;
    b.heading = WrapAngle(b.heading + b.angular_vel * v.dt);
    b.vel = UnitFromAngle(b.heading) * speed;
    b.pos += b.vel * v.dt;
  }
  ++v.tick;
  v.time += v.dt;
}

// The shared library of the sample SimuroSot team
// (strategies/examples/sample_team/sample_team.c), from the compile definition or the
// environment variable PITCHLAB_SAMPLE_TEAM_SO; empty when neither is set.
inline std::string SampleTeamLibrary() {
#ifdef PITCHLAB_SAMPLE_TEAM_SO
  return PITCHLAB_SAMPLE_TEAM_SO;
#else
  const char* env = std::getenv("PITCHLAB_SAMPLE_TEAM_SO");
  return env != nullptr ? env : "";
#endif
}

inline constexpr const char* kNoSampleMessage =
    "the sample SimuroSot team library is not available: build "
    "strategies/examples/sample_team/sample_team.c as a shared library (gcc -shared "
    "-fPIC "
    "-I<source dir> strategies/examples/sample_team/sample_team.c -o sample_team.so) and "
    "set "
    "PITCHLAB_SAMPLE_TEAM_SO to its path";

// A fresh directory for one test's files.
inline std::filesystem::path ScratchDir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("pitchlab_simurosot_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// True when the system compiler `compiler` (cc or c++) runs.
inline bool HaveCompiler(const std::string& compiler) {
  return std::system((compiler + " --version >/dev/null 2>&1").c_str()) == 0;
}

// Writes `source` to dir/stem.<ext> and builds dir/stem.so with `compiler` (cc: C,
// c++: C++). Returns the library's path, or "" when the build failed.
inline std::string BuildLibrary(const std::filesystem::path& dir, const std::string& stem,
                                const std::string& source, const std::string& compiler) {
  const std::filesystem::path src = dir / (stem + (compiler == "cc" ? ".c" : ".cc"));
  const std::filesystem::path lib = dir / (stem + ".so");
  std::ofstream(src) << source;
  const std::string cmd = compiler + " -shared -fPIC -I" PITCHLAB_SOURCE_DIR " " +
                          src.string() + " -o " + lib.string() + " >" +
                          (dir / (stem + ".log")).string() + " 2>&1";
  if (std::system(cmd.c_str()) != 0) return "";
  return lib.string();
}

}  // namespace pitchlab::testing
