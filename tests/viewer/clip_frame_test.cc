// Clip export's pure parts: the frame SVG of a scripted replay (bodies at the right
// pixels, the tick shown for a time, the scoreboard), the frame count and times, and the
// checks of every option. (The command end to end: clip_command_test.cc.)
#include "viewer/clip_frame.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string>

#include "tests/test_dir.h"
#include "viewer/clip_export.h"
#include "viewer/viewer_page.h"

namespace pitchlab {
namespace {

using testing::Contains;

// `n` ticks, `dt` s apart from time dt, everyone at the centre spot unless moved.
Replay ScriptedReplay(int n, double dt) {
  Replay r;
  r.header.home_name = "Blue <team> & co";
  r.header.away_name = "Yellow";
  for (int i = 0; i < n; ++i) {
    TickRecord t;
    t.tick = i;
    t.time = (i + 1) * dt;
    r.ticks.push_back(t);
  }
  return r;
}

std::string Fixed2(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

TEST(ClipFrame, LayoutFillsTheWidthWithEvenSides) {
  const ViewerScene scene = SceneFromReplayHeader(ReplayHeader{});
  const ClipLayout l = MakeClipLayout(scene, 800);
  EXPECT_EQ(l.width, 800);
  EXPECT_EQ(l.height % 2, 0);
  // The field with its goals and the viewer's 6 cm margin spans the width exactly.
  const double extent_x = scene.field.length / 2 + scene.field.goal_depth + 0.06;
  EXPECT_DOUBLE_EQ(l.scale, 800 / (2 * extent_x));
  EXPECT_NEAR(l.Px(-extent_x), 0.0, 1e-9);
  EXPECT_NEAR(l.Px(extent_x), 800.0, 1e-9);
  // Below the band, the field's top margin starts at the band and its bottom fits.
  const double extent_y = scene.field.width / 2 + 0.06;
  EXPECT_NEAR(l.Py(extent_y), l.band, 1e-9);
  EXPECT_LE(l.Py(-extent_y), l.height);
  EXPECT_GT(l.Py(-extent_y), l.height - 2);
  EXPECT_GT(l.band, 0);
  EXPECT_THROW(MakeClipLayout(scene, 0), std::invalid_argument);
}

TEST(ClipFrame, BodiesAreDrawnAtTheirPixels) {
  Replay r = ScriptedReplay(3, 0.5);
  r.ticks[1].robot_pos[kHome][2] = {0.5, 0.3};
  r.ticks[1].robot_heading[kHome][2] = std::numbers::pi / 2;  // facing +y: up on screen
  r.ticks[1].robot_pos[kAway][4] = {-0.8, -0.6};
  r.ticks[1].robot_heading[kAway][4] = std::numbers::pi;
  r.ticks[1].ball = {-0.2, 0.1};
  const ViewerScene scene = SceneFromReplayHeader(r.header);
  const ClipLayout l = MakeClipLayout(scene, 640);
  const std::string svg = ClipFrameSvg(r, scene, l, 1);
  EXPECT_TRUE(svg.starts_with(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"640\" height=\"" +
      std::to_string(l.height) + "\""))
      << svg.substr(0, 120);
  EXPECT_TRUE(Contains(
      svg, "<g id=\"home-2\" transform=\"translate(" + Fixed2(320 + 0.5 * l.scale) + "," +
               Fixed2(l.centre_y - 0.3 * l.scale) + ") rotate(-90.00)\">"))
      << svg;
  EXPECT_TRUE(Contains(
      svg, "<g id=\"away-4\" transform=\"translate(" + Fixed2(320 - 0.8 * l.scale) + "," +
               Fixed2(l.centre_y + 0.6 * l.scale) + ") rotate(-180.00)\">"));
  EXPECT_TRUE(Contains(svg, "<circle id=\"ball\" cx=\"" + Fixed2(320 - 0.2 * l.scale) +
                                "\" cy=\"" + Fixed2(l.centre_y - 0.1 * l.scale) + "\""));
  // The robot's body: a square of the replay's robot size.
  EXPECT_TRUE(Contains(svg, "width=\"" + Fixed2(scene.robot_size * l.scale) +
                                "\" height=\"" + Fixed2(scene.robot_size * l.scale) +
                                "\" fill=\"#2f6fdf\""));
  // Ten robots, one ball.
  std::size_t groups = 0;
  for (std::size_t at = svg.find("<g id="); at != std::string::npos;
       at = svg.find("<g id=", at + 1)) {
    ++groups;
  }
  EXPECT_EQ(groups, 10u);
  // The other rows draw the robot where it was then: the centre spot.
  EXPECT_TRUE(Contains(ClipFrameSvg(r, scene, l, 0),
                       "<g id=\"home-2\" transform=\"translate(320.00," +
                           Fixed2(l.centre_y) + ") rotate(0.00)\">"));
  EXPECT_THROW(ClipFrameSvg(r, scene, l, 3), std::out_of_range);
}

TEST(ClipFrame, ScoreboardShowsNamesScoreClockAndTheCall) {
  Replay r = ScriptedReplay(4, 0.75);
  r.ticks[2].score = {1, 0};
  r.ticks[2].call = CallKind::kGoal;  // the shown score counts the goal on its own tick
  r.ticks[2].call_team = kAway;
  r.ticks[3].score = {1, 1};
  r.ticks[3].half = 1;
  const ViewerScene scene = SceneFromReplayHeader(r.header);
  const ClipLayout l = MakeClipLayout(scene, 800);
  const std::string goal = ClipFrameSvg(r, scene, l, 2);
  EXPECT_TRUE(Contains(goal, ">1 \u2013 1</text>")) << goal;
  EXPECT_TRUE(Contains(goal, ">0:02.25  1st half</text>"));
  EXPECT_TRUE(Contains(goal, ">GOAL Yellow (away)</text>"));
  EXPECT_TRUE(Contains(goal, ">Blue &lt;team&gt; &amp; co</text>"));  // escaped
  const std::string before = ClipFrameSvg(r, scene, l, 1);
  EXPECT_TRUE(Contains(before, ">0 \u2013 0</text>"));
  EXPECT_FALSE(Contains(before, "GOAL"));
  const std::string after = ClipFrameSvg(r, scene, l, 3);
  EXPECT_TRUE(Contains(after, ">0:03.00  2nd half</text>"));
  EXPECT_TRUE(Contains(after, "GOAL Yellow"));  // announced for 2 s of match time
  // Pure: the same inputs give the same bytes.
  EXPECT_EQ(ClipFrameSvg(r, scene, l, 2), goal);
}

TEST(ClipFrame, TimeMapsToTheTickTheViewerLinkShows) {
  const Replay r = ScriptedReplay(10, 0.1);  // times 0.1 .. 1.0
  EXPECT_EQ(TickIndexAtTime(r, 0.0), 0u);
  EXPECT_EQ(TickIndexAtTime(r, 0.1), 0u);
  EXPECT_EQ(TickIndexAtTime(r, 0.15), 1u);
  EXPECT_EQ(TickIndexAtTime(r, 0.2), 1u);  // within 1e-9 s counts as reached
  EXPECT_EQ(TickIndexAtTime(r, 0.95), 9u);
  EXPECT_EQ(TickIndexAtTime(r, 1.0), 9u);
  EXPECT_EQ(TickIndexAtTime(r, 50.0), 9u);  // past the end: the last tick
}

TEST(ClipFrame, FrameCountAndTimes) {
  EXPECT_EQ(ClipFrameCount(1.0, 3.0, 1.0, 10), 20u);
  EXPECT_EQ(ClipFrameCount(1.0, 3.0, 2.0, 10), 10u);  // twice as fast: half the frames
  EXPECT_EQ(ClipFrameCount(0.0, 0.7, 0.5, 25), 35u);
  EXPECT_EQ(ClipFrameCount(0.0, 0.01, 1.0, 12), 1u);  // at least one
  EXPECT_DOUBLE_EQ(ClipFrameTime(1.0, 2.0, 10, 5), 2.0);
  EXPECT_DOUBLE_EQ(ClipFrameTime(0.0, 1.0, 25, 25), 1.0);
  // At 60 Hz and 25 fps, frame 1 (0.04 s) shows tick time 1/30 -> the tick at 0.05.
  const Replay r = ScriptedReplay(120, 1.0 / 60);
  EXPECT_EQ(TickIndexAtTime(r, ClipFrameTime(0.0, 1.0, 25, 1)), 2u);
  EXPECT_EQ(TickIndexAtTime(r, ClipFrameTime(0.0, 1.0, 25, 25)), 59u);  // t = 1 s
}

// The message of PlanClip's std::invalid_argument ("" when it passes).
std::string PlanError(const Replay& r, const ClipOptions& o) {
  try {
    PlanClip(r, o);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(ClipOptions, DefaultsCoverTheWholeReplay) {
  const Replay r = ScriptedReplay(300, 1.0);  // ends at 300 s
  const auto dir = testing::FreshTestDir("clip_options");
  ClipOptions o;
  o.mp4 = (dir / "a.mp4").string();
  o.gif = (dir / "a.gif").string();
  const ClipPlan plan = PlanClip(r, o);
  EXPECT_EQ(plan.from, 0.0);
  EXPECT_EQ(plan.to, 300.0);
  EXPECT_EQ(plan.speed, 1.0);
  EXPECT_EQ(plan.width, kClipWidth);
  ASSERT_EQ(plan.outputs.size(), 2u);
  EXPECT_EQ(plan.outputs[0].format, ClipFormat::kMp4);
  EXPECT_EQ(plan.outputs[0].fps, kMp4Fps);
  EXPECT_EQ(plan.outputs[0].frames, 300u * kMp4Fps);
  EXPECT_EQ(plan.outputs[1].format, ClipFormat::kGif);
  EXPECT_EQ(plan.outputs[1].fps, kGifFps);
  o.from = 10;
  o.duration = 2;
  o.fps = 10;
  o.speed = 0.5;
  o.width = 320;
  const ClipPlan slow = PlanClip(r, o);
  EXPECT_EQ(slow.to, 12.0);
  EXPECT_EQ(slow.outputs[0].frames, 40u);  // 2 s at half speed, 10 fps
  EXPECT_EQ(slow.outputs[1].fps, 10);
  EXPECT_FALSE(std::filesystem::exists(o.mp4));  // planning writes nothing
}

TEST(ClipOptions, EveryBadValueNamesTheOptionAndWhatIsAllowed) {
  const Replay r = ScriptedReplay(300, 1.0);
  const auto dir = testing::FreshTestDir("clip_options");
  ClipOptions base;
  base.mp4 = (dir / "a.mp4").string();
  auto with = [&](auto change) {
    ClipOptions o = base;
    change(o);
    return PlanError(r, o);
  };
  EXPECT_EQ(with([](ClipOptions&) {}), "");
  EXPECT_EQ(with([](ClipOptions& o) { o.from = 400; }),
            "--from 400: beyond the end of the replay (300.00 s of match time); allowed: "
            "0 <= --from < 300.00");
  EXPECT_TRUE(Contains(with([](ClipOptions& o) { o.from = -1; }), "--from -1: "));
  EXPECT_TRUE(Contains(with([](ClipOptions& o) { o.from = NAN; }), "--from nan: "));
  EXPECT_EQ(with([](ClipOptions& o) {
              o.from = 20;
              o.to = 10;
            }),
            "--to 10: not after --from (20 s); allowed: 20 < --to <= 300.00");
  EXPECT_TRUE(Contains(with([](ClipOptions& o) { o.to = 301; }),
                       "--to 301: beyond the end of the replay"));
  EXPECT_TRUE(Contains(with([](ClipOptions& o) { o.duration = 0; }),
                       "--duration 0: not a positive length"));
  EXPECT_TRUE(Contains(with([](ClipOptions& o) {
                         o.from = 299;
                         o.duration = 5;
                       }),
                       "allowed: 0 < --duration <= 1.00"));
  EXPECT_TRUE(Contains(with([](ClipOptions& o) {
                         o.to = 5;
                         o.duration = 5;
                       }),
                       "--to and --duration"));
  EXPECT_EQ(with([](ClipOptions& o) { o.fps = 0; }),
            "--fps 0: out of range; allowed: 1 to 60 frames per second");
  EXPECT_TRUE(
      Contains(with([](ClipOptions& o) { o.fps = 61; }), "--fps 61: out of range"));
  EXPECT_EQ(with([](ClipOptions& o) { o.width = 801; }),
            "--width 801: odd (H.264 in yuv420p needs even sides); allowed: an even "
            "number of pixels from 160 to 3840");
  EXPECT_TRUE(
      Contains(with([](ClipOptions& o) { o.width = 100; }), "--width 100: out of range"));
  EXPECT_TRUE(Contains(with([](ClipOptions& o) { o.speed = 0; }),
                       "--speed 0: out of range; allowed: 0.05 to 64"));
  EXPECT_TRUE(
      Contains(with([](ClipOptions& o) { o.gif = o.mp4; }), "the same file as --mp4"));
  EXPECT_TRUE(
      Contains(with([&](ClipOptions& o) { o.mp4 = (dir / "nope" / "a.mp4").string(); }),
               "does not exist"));
  EXPECT_TRUE(
      Contains(with([&](ClipOptions& o) { o.mp4 = dir.string(); }), "is a folder"));
  EXPECT_TRUE(Contains(with([](ClipOptions& o) { o.mp4.clear(); }), "give --mp4 FILE"));
  EXPECT_TRUE(Contains(PlanError(Replay{}, base), "no ticks"));
}

}  // namespace
}  // namespace pitchlab
