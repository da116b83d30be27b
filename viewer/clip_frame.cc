#include "viewer/clip_frame.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/referee/call.h"
#include "engine/world_state.h"
#include "experiments/plot/svg_canvas.h"

namespace pitchlab {
namespace {

// As viewer_field.js draws them (its COLOURS, margin and TRAIL_TICKS).
constexpr std::array<const char*, kTeams> kTeamColour = {"#2f6fdf", "#f2c230"};
constexpr std::array<const char*, kTeams> kTeamText = {"#ffffff", "#1d2127"};
constexpr const char* kBackground = "#14351c";
constexpr const char* kGrass = "#2e7d32";
constexpr const char* kGrassDark = "#2a7330";
constexpr const char* kLine = "#ffffff";
constexpr const char* kWall = "#5d4037";
constexpr const char* kBall = "#ff8a00";
constexpr const char* kBoard = "#1d2127";  // the scoreboard band (viewer.css's header)
constexpr double kMargin = 0.06;           // world margin around the walls (m)
constexpr int kTrailTicks = 30;            // ball trail (ticks)
constexpr double kTrailJump = 0.15;        // a longer step is a restart: no trail (m)
constexpr double kBannerSeconds = 2.0;     // a call stays announced this long (s)
constexpr double kBandPerWidth = 0.08;     // scoreboard height / picture width
constexpr const char* kFont = "DejaVu Sans, sans-serif";

// At most `max_chars` UTF-8 characters of `s`, with "…" when cut.
std::string Shortened(const std::string& s, std::size_t max_chars) {
  std::size_t chars = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if ((static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) continue;
    if (chars++ == max_chars) return s.substr(0, i) + "\u2026";
  }
  return s;
}

std::string Pretty(std::string name) {
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
}

// What the viewer's scoreboard shows: the score after this tick's call.
std::array<int, kTeams> ShownScore(const TickRecord& t) {
  std::array<int, kTeams> s = {t.score[kHome], t.score[kAway]};
  if (t.call == CallKind::kGoal && (t.call_team == kHome || t.call_team == kAway)) {
    ++s[t.call_team];
  }
  return s;
}

// viewer.js's clockText: m:ss.cc, truncated to hundredths.
std::string ClockText(double t) {
  const auto cs = static_cast<long long>(std::floor(t * 100 + 1e-6));
  return fmt::format("{}:{:02}.{:02}", cs / 6000, (cs % 6000) / 100, cs % 100);
}

// viewer_replay.js's callHeadline.
std::string CallHeadline(const ReplayHeader& h, const TickRecord& t) {
  const bool has_team = t.call_team == kHome || t.call_team == kAway;
  const std::string team = has_team ? (t.call_team == kHome ? h.home_name + " (home)"
                                                            : h.away_name + " (away)")
                                    : "";
  const std::string foul =
      t.foul != FoulKind::kNone ? Pretty(FoulKindName(t.foul)) : std::string();
  switch (t.call) {
    case CallKind::kGoal:
      return "GOAL " + team + (t.own_goal ? " (own goal)" : "");
    case CallKind::kDisallowedGoal:
      return "goal disallowed: " + team + (foul.empty() ? "" : ", " + foul);
    case CallKind::kFoul:
      return "foul by " + team + (foul.empty() ? "" : ": " + foul);
    case CallKind::kGoalAreaStalemate:
      return "stalemate in the goal area of " + team;
    default:
      return Pretty(CallKindName(t.call)) + (has_team ? " " + team : "");
  }
}

// viewer_replay.js's callDetail: the rule when it is not the call's own name, and the
// restart with whose it is (a free ball's spot).
std::string CallDetail(const TickRecord& t) {
  std::vector<std::string> parts;
  const std::string rule =
      t.call_rule != CallRule::kNone ? CallRuleName(t.call_rule) : "";
  if (!rule.empty() && rule != CallKindName(t.call))
    parts.push_back("rule " + Pretty(rule));
  if (t.restart != RestartKind::kNone) {
    std::string r = Pretty(RestartKindName(t.restart));
    if (t.restart_team == kHome || t.restart_team == kAway) {
      r += t.restart_team == kHome ? " for home" : " for away";
    }
    if (t.restart == RestartKind::kFreeBall) {
      r += fmt::format(" at ({:.2f}, {:.2f})", t.spot.x, t.spot.y);
    }
    parts.push_back(r);
  }
  if (parts.empty()) return "";
  std::string out = " \u2014 ";
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i > 0 ? "; " : "") + parts[i];
  return out;
}

// viewer_replay.js's callText.
std::string CallText(const ReplayHeader& h, const TickRecord& t) {
  return CallHeadline(h, t) + CallDetail(t);
}

// Which team defends the goal at x = sign * length / 2 in `half` (viewer_replay.js's
// defenderOf): home attacks +x in the first half.
int DefenderOf(int sign, int half) { return (sign < 0) == (half == 0) ? kHome : kAway; }

class Painter {
 public:
  Painter(const ClipLayout& l, std::string& out) : l_(l), out_(out) {}

  // An axis-aligned world rectangle with SVG attributes `attrs`.
  void Rect(double x0, double y0, double x1, double y1, const std::string& attrs) {
    out_ += fmt::format(
        "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" {}/>\n",
        l_.Px(std::min(x0, x1)), l_.Py(std::max(y0, y1)), std::abs(x1 - x0) * l_.scale,
        std::abs(y1 - y0) * l_.scale, attrs);
  }
  void Line(double x0, double y0, double x1, double y1, const std::string& attrs) {
    out_ += fmt::format(
        "<line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" {}/>\n", l_.Px(x0),
        l_.Py(y0), l_.Px(x1), l_.Py(y1), attrs);
  }
  void Circle(double x, double y, double r_px, const std::string& attrs) {
    out_ += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" {}/>\n",
                        l_.Px(x), l_.Py(y), r_px, attrs);
  }
  // A polygon through world points.
  template <std::size_t N>
  void Polygon(const std::array<Vec2, N>& p, const std::string& attrs) {
    out_ += "<polygon points=\"";
    for (std::size_t i = 0; i < N; ++i) {
      out_ +=
          fmt::format("{}{:.2f},{:.2f}", i > 0 ? " " : "", l_.Px(p[i].x), l_.Py(p[i].y));
    }
    out_ += "\" " + attrs + "/>\n";
  }
  void Text(double x_px, double y_px, double size_px, const char* anchor,
            const std::string& fill, const std::string& text, bool bold = false) {
    out_ += fmt::format(
        "<text x=\"{:.2f}\" y=\"{:.2f}\" font-family=\"{}\" font-size=\"{:.1f}\"{} "
        "text-anchor=\"{}\" fill=\"{}\">{}</text>\n",
        x_px, y_px, kFont, size_px, bold ? " font-weight=\"bold\"" : "", anchor, fill,
        svg::Escape(text));
  }

 private:
  const ClipLayout& l_;
  std::string& out_;
};

void DrawField(Painter& p, const ClipLayout& l, const FieldGeometry& f, int half) {
  const double hl = f.HalfLength(), hw = f.HalfWidth(), wall = f.wall_thickness;
  p.Rect(-hl - wall, -hw - wall, hl + wall, hw + wall, fmt::format("fill=\"{}\"", kWall));
  p.Rect(-hl, -hw, hl, hw, fmt::format("fill=\"{}\"", kGrass));
  constexpr int kStripes = 10;
  for (int k = 0; k < kStripes; k += 2) {
    p.Rect(-hl + k * f.length / kStripes, -hw, -hl + (k + 1) * f.length / kStripes, hw,
           fmt::format("fill=\"{}\"", kGrassDark));
  }
  const double wall_px = std::max(2.0, wall * l.scale);
  for (const int sign : {-1, 1}) {
    const double gx = sign * hl, gw = f.HalfGoalWidth(), back = gx + sign * f.goal_depth;
    p.Rect(gx, -gw, back, gw, fmt::format("fill=\"{}\"", kGrass));
    p.Rect(gx, -gw, back, gw,
           fmt::format("fill=\"{}\" fill-opacity=\"0.45\"",
                       kTeamColour[DefenderOf(sign, half)]));
    p.Polygon(
        std::array<Vec2, 4>{Vec2{gx, gw}, Vec2{back, gw}, Vec2{back, -gw}, Vec2{gx, -gw}},
        fmt::format("fill=\"none\" stroke=\"{}\" stroke-width=\"{:.2f}\"", kWall,
                    wall_px));
  }
  const std::string stroke =
      fmt::format("fill=\"none\" stroke=\"{}\" stroke-width=\"{:.2f}\"", kLine,
                  std::max(1.5, 0.01 * l.scale));
  p.Rect(-hl, -hw, hl, hw, stroke);
  p.Line(0, hw, 0, -hw, stroke);
  p.Circle(0, 0, f.centre_circle_radius * l.scale, stroke);
  const double spot_px = std::max(2.0, 0.008 * l.scale);
  const std::string fill_line = fmt::format("fill=\"{}\"", kLine);
  p.Circle(0, 0, spot_px, fill_line);
  const double arm = 0.015;  // half a free-ball cross (m)
  for (const int sign : {-1, 1}) {
    const double gx = sign * hl;
    p.Rect(gx, -f.penalty_area_width / 2, gx - sign * f.penalty_area_depth,
           f.penalty_area_width / 2, stroke);
    p.Rect(gx, -f.goal_area_width / 2, gx - sign * f.goal_area_depth,
           f.goal_area_width / 2, stroke);
    p.Circle(gx - sign * f.penalty_spot_distance, 0, spot_px, fill_line);
    for (const int ys : {-1, 1}) {
      const double x = gx - sign * f.free_ball_spot_from_goal_line;
      const double y = ys * (hw - f.free_ball_spot_from_side_wall);
      p.Line(x - arm, y, x + arm, y, stroke);
      p.Line(x, y - arm, x, y + arm, stroke);
    }
  }
  const double c = f.corner_triangle;
  for (const int sx : {-1, 1}) {
    for (const int sy : {-1, 1}) {
      p.Polygon(std::array<Vec2, 3>{Vec2{sx * hl, sy * hw}, Vec2{sx * (hl - c), sy * hw},
                                    Vec2{sx * hl, sy * (hw - c)}},
                fmt::format("fill=\"{}\"", kWall));
    }
  }
}

void DrawBall(Painter& p, std::string& out, const ClipLayout& l, const Replay& replay,
              const ViewerScene& scene, std::size_t i) {
  const auto& ticks = replay.ticks;
  const double width = std::max(2.0, scene.ball_radius * l.scale);
  const std::size_t stop =
      i > static_cast<std::size_t>(kTrailTicks) ? i - kTrailTicks : 0;
  for (std::size_t k = i; k > stop; --k) {
    const Vec2 a = ticks[k - 1].ball, b = ticks[k].ball;
    if (std::hypot(b.x - a.x, b.y - a.y) > kTrailJump) break;
    const double alpha = 0.6 * (1.0 - static_cast<double>(i - k) / kTrailTicks);
    p.Line(a.x, a.y, b.x, b.y,
           fmt::format("stroke=\"{}\" stroke-width=\"{:.2f}\" stroke-linecap=\"round\" "
                       "stroke-opacity=\"{:.3f}\"",
                       kBall, width, alpha));
  }
  const Vec2 ball = ticks[i].ball;
  out += fmt::format(
      "<circle id=\"ball\" cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"{:.2f}\" fill=\"{}\" "
      "stroke=\"#7a3e00\" stroke-width=\"1\"/>\n",
      l.Px(ball.x), l.Py(ball.y), std::max(3.0, scene.ball_radius * l.scale), kBall);
}

void DrawRobots(Painter& p, std::string& out, const ClipLayout& l, const TickRecord& t,
                const ViewerScene& scene) {
  const double h = scene.robot_size * l.scale / 2;  // half side (px)
  const double font = std::max(9.0, std::round(h * 1.1));
  for (int team = 0; team < kTeams; ++team) {
    for (int r = 0; r < kRobotsPerTeam; ++r) {
      const double x = l.Px(t.robot_pos[team][r].x), y = l.Py(t.robot_pos[team][r].y);
      // + 0.0: a heading of 0 is "rotate(0.00)", not "-0.00".
      const double deg = -t.robot_heading[team][r] * 180.0 / std::numbers::pi + 0.0;
      out += fmt::format(
          "<g id=\"{}-{}\" transform=\"translate({:.2f},{:.2f}) rotate({:.2f})\">\n"
          "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" "
          "fill=\"{}\" "
          "stroke=\"#111\" stroke-width=\"1.5\"/>\n"
          "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" "
          "fill=\"#111\"/>\n"
          "<polygon points=\"{:.2f},0 {:.2f},{:.2f} {:.2f},{:.2f}\" "
          "fill=\"#111\"/>\n</g>\n",
          team == kHome ? "home" : "away", r, x, y, deg, -h, -h, 2 * h, 2 * h,
          kTeamColour[team], 0.55 * h, -h, 0.45 * h, 2 * h, 1.45 * h, h, -0.4 * h, h,
          0.4 * h);
      // The number upright, centred (0.35 em below the centre is the middle of a digit).
      p.Text(x, y + 0.35 * font, font, "middle", kTeamText[team], std::to_string(r),
             true);
    }
  }
}

void DrawBoard(Painter& p, std::string& out, const ClipLayout& l, const Replay& replay,
               std::size_t i) {
  const ReplayHeader& hdr = replay.header;
  const TickRecord& t = replay.ticks[i];
  const double b = l.band, w = l.width;
  out += fmt::format("<rect x=\"0\" y=\"0\" width=\"{}\" height=\"{}\" fill=\"{}\"/>\n",
                     l.width, l.band, kBoard);
  const double sw = b * 0.36;  // colour swatch side (px)
  const double name_px = b * 0.32;
  const double pad = b * 0.25;
  out += fmt::format(
      "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"{}\"/>\n"
      "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" "
      "fill=\"{}\"/>\n",
      pad, (b - sw) / 2, sw, sw, kTeamColour[kHome], w - pad - sw, (b - sw) / 2, sw, sw,
      kTeamColour[kAway]);
  const std::size_t max_name =
      static_cast<std::size_t>(std::max(4.0, w * 0.3 / (name_px * 0.6)));
  p.Text(pad * 2 + sw, b / 2 + 0.35 * name_px, name_px, "start", "#ffffff",
         Shortened(hdr.home_name, max_name));
  p.Text(w - pad * 2 - sw, b / 2 + 0.35 * name_px, name_px, "end", "#ffffff",
         Shortened(hdr.away_name, max_name));
  const auto s = ShownScore(t);
  p.Text(w / 2, b * 0.52, b * 0.42, "middle", "#ffffff",
         fmt::format("{} \u2013 {}", s[kHome], s[kAway]), true);
  p.Text(w / 2, b * 0.88, b * 0.24, "middle", "#c8ccd2",
         ClockText(t.time) + (t.half == 0 ? "  1st half" : "  2nd half"));
  // The latest call within kBannerSeconds, over the bottom of the field.
  for (std::size_t k = i + 1;
       k-- > 0 && t.time - replay.ticks[k].time <= kBannerSeconds;) {
    const TickRecord& c = replay.ticks[k];
    if (c.call == CallKind::kNone) continue;
    const double fs = b * 0.3;
    const double y = l.height - fs * 1.2;
    out += fmt::format(
        "<rect x=\"0\" y=\"{:.2f}\" width=\"{}\" height=\"{:.2f}\" fill=\"#000\" "
        "fill-opacity=\"0.55\"/>\n",
        y - fs * 1.05, l.width, fs * 1.6);
    p.Text(w / 2, y, fs, "middle", "#ffffff", CallText(hdr, c), true);
    break;
  }
}

}  // namespace

ClipLayout MakeClipLayout(const ViewerScene& scene, int width) {
  if (width <= 0) throw std::invalid_argument("clip width must be positive");
  const FieldGeometry& f = scene.field;
  const double extent_x = f.HalfLength() + std::max(f.goal_depth, 0.0) + kMargin;
  const double extent_y = f.HalfWidth() + kMargin;
  ClipLayout l;
  l.width = width;
  l.band = static_cast<int>(std::lround(width * kBandPerWidth));
  l.scale = width / (2 * extent_x);
  const double field_px = 2 * extent_y * l.scale;
  l.height = l.band + static_cast<int>(std::ceil(field_px - 1e-9));
  l.height += l.height % 2;
  l.centre_x = width / 2.0;
  l.centre_y = l.band + field_px / 2;
  return l;
}

std::size_t TickIndexAtTime(const Replay& replay, double t) {
  const auto& ticks = replay.ticks;
  const auto it =
      std::lower_bound(ticks.begin(), ticks.end(), t - 1e-9,
                       [](const TickRecord& r, double time) { return r.time < time; });
  if (it == ticks.end()) return ticks.empty() ? 0 : ticks.size() - 1;
  return static_cast<std::size_t>(it - ticks.begin());
}

std::string ClipFrameSvg(const Replay& replay, const ViewerScene& scene,
                         const ClipLayout& layout, std::size_t index) {
  if (index >= replay.ticks.size()) {
    throw std::out_of_range(
        fmt::format("clip frame: tick row {} of {}", index, replay.ticks.size()));
  }
  std::string out;
  out.reserve(16384);
  out += fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" "
      "viewBox=\"0 0 {0} {1}\">\n<rect width=\"{0}\" height=\"{1}\" fill=\"{2}\"/>\n",
      layout.width, layout.height, kBackground);
  Painter p(layout, out);
  const TickRecord& t = replay.ticks[index];
  DrawField(p, layout, scene.field, t.half);
  DrawBall(p, out, layout, replay, scene, index);
  DrawRobots(p, out, layout, t, scene);
  DrawBoard(p, out, layout, replay, index);
  out += "</svg>\n";
  return out;
}

}  // namespace pitchlab
