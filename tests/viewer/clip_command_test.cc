// `pitchlab view REPLAY --mp4/--gif` end to end: a short match's replay exported as both
// clips, checked with ffprobe (frame count, size, codec); a bad option and a missing tool
// are clear errors that write nothing; a failing encoder leaves no half file; the
// temporary frames folder is always removed. Needs Debian's ffmpeg and librsvg2-bin
// (.ci/install-deps.sh).
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/replay.h"
#include "experiments/report/external_tool.h"
#include "tests/cli_runner.h"
#include "tests/test_dir.h"
#include "viewer/clip_frame.h"
#include "viewer/viewer_page.h"

namespace pitchlab {
namespace {

namespace fs = std::filesystem;
using testing::Contains;
using testing::FreshTestDir;
using testing::RunPitchlab;

// Sets an environment variable for one scope (the binary inherits it), then restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

// A 6-second match's replay in `dir`.
std::string MakeReplay(const fs::path& dir) {
  const std::string f = (dir / "game.pitchreplay").string();
  const auto m = RunPitchlab(
      "match --home principle --away simurosot_default --minutes 0.1 --seed 5 --replay " +
          f,
      true);
  EXPECT_EQ(m.exit_code, 0) << m.out;
  return f;
}

// ffprobe's key=value lines for the first video stream (frames counted by decoding).
std::map<std::string, std::string> Probe(const std::string& file) {
  const std::string cmd = FindOnPath("ffprobe") +
                          " -v error -count_frames -select_streams v:0 -show_entries "
                          "stream=codec_name,width,height,pix_fmt,nb_read_frames "
                          "-of default=noprint_wrappers=1 '" +
                          file + "'";
  std::map<std::string, std::string> out;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return out;
  char line[512];
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    const std::size_t eq = s.find('=');
    if (eq != std::string::npos) out[s.substr(0, eq)] = s.substr(eq + 1);
  }
  pclose(pipe);
  return out;
}

// The names in `dir` (no folders below).
std::vector<std::string> Names(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(ClipCommand, ExportsMp4AndGifOfTheAskedSpan) {
  ASSERT_NE(FindOnPath("ffmpeg"), "") << "install Debian's ffmpeg (.ci/install-deps.sh)";
  ASSERT_NE(FindOnPath("ffprobe"), "");
  const fs::path dir = FreshTestDir("clip_command");
  const std::string replay = MakeReplay(dir);
  const fs::path tmp = dir / "tmp";
  fs::create_directories(tmp);
  const ScopedEnv tmpdir("TMPDIR", tmp.string());
  const std::string mp4 = (dir / "clip.mp4").string(), gif = (dir / "clip.gif").string();
  // 2 s of match time at 8 fps: 16 frames; the GIF at 1.5x speed: 10 frames.
  auto r = RunPitchlab("view " + replay + " --mp4 " + mp4 +
                       " --from 1 --to 3 --fps 8 --width 240");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, mp4 + "\n");
  r = RunPitchlab("view " + replay + " --gif " + gif +
                  " --from 1 --duration 2 --fps 8 --width 240 --speed 1.5");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, gif + "\n");

  const ViewerScene scene = SceneFromReplayHeader(ReadReplay(replay).header);
  const ClipLayout layout = MakeClipLayout(scene, 240);
  const auto v = Probe(mp4);
  EXPECT_EQ(v.at("codec_name"), "h264");
  EXPECT_EQ(v.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(v.at("width"), "240");
  EXPECT_EQ(v.at("height"), std::to_string(layout.height));
  EXPECT_EQ(v.at("nb_read_frames"), "16");
  const auto g = Probe(gif);
  EXPECT_EQ(g.at("codec_name"), "gif");
  EXPECT_EQ(g.at("width"), "240");
  EXPECT_EQ(g.at("height"), std::to_string(layout.height));
  EXPECT_EQ(g.at("nb_read_frames"), "10");
  // The frames' temporary folder is gone, and only the outputs are left beside the
  // replay.
  EXPECT_TRUE(fs::is_empty(tmp));
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"clip.gif", "clip.mp4",
                                                  "game.pitchreplay", "tmp"}));
  // Without --out, no page is written.
  EXPECT_FALSE(fs::exists(replay + ".html"));
}

TEST(ClipCommand, BadOptionIsAClearErrorAndWritesNothing) {
  const fs::path dir = FreshTestDir("clip_command");
  const std::string replay = MakeReplay(dir);
  const std::string mp4 = (dir / "clip.mp4").string();
  auto r = RunPitchlab("view " + replay + " --mp4 " + mp4 + " --from 400", true);
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out,
                       "--from 400: beyond the end of the replay (6.00 s of match "
                       "time); allowed: 0 <= --from < 6.00"))
      << r.out;
  r = RunPitchlab("view " + replay + " --fps 10", true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(Contains(r.out, "give --mp4 FILE and/or --gif FILE")) << r.out;
  r = RunPitchlab("view " + replay + " --gif " + mp4 + ".gif --width 333", true);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(Contains(r.out, "--width 333: odd")) << r.out;
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"game.pitchreplay"}));
}

TEST(ClipCommand, MissingFfmpegNamesTheDebianPackage) {
  const fs::path dir = FreshTestDir("clip_command");
  const std::string replay = MakeReplay(dir);
  const fs::path empty = dir / "empty_path";
  fs::create_directories(empty);
  const std::string mp4 = (dir / "clip.mp4").string();
  testing::CliResult r;
  {
    const ScopedEnv path("PATH", empty.string());
    r = RunPitchlab("view " + replay + " --mp4 " + mp4, true);
  }
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(
      Contains(r.out,
               "ffmpeg not found on PATH: install Debian's ffmpeg (apt-get install "
               "ffmpeg) to export clips; the HTML viewer needs nothing"))
      << r.out;
  EXPECT_TRUE(
      Contains(r.out, "rsvg-convert not found on PATH: install Debian's librsvg2-bin"));
  EXPECT_EQ(Names(dir), (std::vector<std::string>{"empty_path", "game.pitchreplay"}));
}

TEST(ClipCommand, FailingEncoderLeavesNoHalfFile) {
  const std::string rsvg = FindOnPath("rsvg-convert");
  ASSERT_NE(rsvg, "");
  const fs::path dir = FreshTestDir("clip_command");
  const std::string replay = MakeReplay(dir);
  // A PATH with the real rsvg-convert and an "ffmpeg" that writes half a file and fails.
  const fs::path bin = dir / "bin";
  fs::create_directories(bin);
  fs::create_symlink(rsvg, bin / "rsvg-convert");
  {
    std::ofstream fake(bin / "ffmpeg");
    fake << "#!/bin/sh\nfor a; do last=$a; done\necho half > \"$last\"\n"
            "echo 'Conversion failed: disk on fire' >&2\nexit 3\n";
  }
  fs::permissions(bin / "ffmpeg", fs::perms::owner_all);
  const fs::path tmp = dir / "tmp";
  fs::create_directories(tmp);
  const std::string mp4 = (dir / "clip.mp4").string();
  { std::ofstream(mp4) << "the clip from before"; }
  testing::CliResult r;
  {
    const ScopedEnv path("PATH", bin.string());
    const ScopedEnv tmpdir("TMPDIR", tmp.string());
    r = RunPitchlab("view " + replay + " --mp4 " + mp4 + " --to 0.5 --fps 4 --width 160",
                    true);
  }
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_TRUE(Contains(r.out, "cannot encode '" + mp4 + "': ffmpeg exited with status 3"))
      << r.out;
  EXPECT_TRUE(Contains(r.out, "Conversion failed: disk on fire")) << r.out;
  // The old file is untouched, no temporary is left beside it, the frames are gone.
  std::ifstream in(mp4);
  std::string old((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(old, "the clip from before");
  EXPECT_EQ(Names(dir),
            (std::vector<std::string>{"bin", "clip.mp4", "game.pitchreplay", "tmp"}));
  EXPECT_TRUE(fs::is_empty(tmp));
}

}  // namespace
}  // namespace pitchlab
