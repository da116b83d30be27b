// The replay viewer: `pitchlab view` end to end, the page's embedded replay JSON, and the
// localhost page server. (The page itself runs in a browser in tests/viewer.)
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "base/text_file.h"
#include "engine/replay.h"
#include "tests/cli_runner.h"
#include "viewer/page_server.h"
#include "viewer/viewer_page.h"

namespace pitchlab {
namespace {

using nlohmann::json;
using testing::RunPitchlab;

std::string ReadText(const std::string& path) {
  return ReadTextFile(path, "test output");
}

// The JSON inside the page's <script id="replay-data"> element.
json PageData(const std::string& html) {
  const std::string open = "<script id=\"replay-data\" type=\"application/json\">";
  const std::size_t at = html.find(open);
  EXPECT_NE(at, std::string::npos);
  if (at == std::string::npos) return json();
  const std::size_t begin = at + open.size();
  const std::size_t end = html.find("</script>", begin);
  return json::parse(html.substr(begin, end - begin));
}

// A replay made by the binary, once for the whole file (it takes a match).
const std::string& MatchReplay() {
  static const std::string file = [] {
    // Per process: ctest runs this file's tests as parallel processes, and one must
    // not read the replay while another is writing it.
    const std::string f =
        ::testing::TempDir() + "/view_e2e_" + std::to_string(getpid()) + ".pitchreplay";
    const auto m = RunPitchlab(
        "match --home principle --away simurosot_default --minutes 0.2 --seed 3 "
        "--replay " +
        f);
    EXPECT_EQ(m.exit_code, 0) << m.out;
    return f;
  }();
  return file;
}

TEST(ViewCommand, WritesASelfContainedPageWithTheReplay) {
  const std::string html_file = ::testing::TempDir() + "/view_e2e_page.html";
  std::filesystem::remove(html_file);
  const auto r = RunPitchlab("view " + MatchReplay() + " --out " + html_file);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, html_file + "\n");
  const std::string html = ReadText(html_file);
  ASSERT_FALSE(html.empty());
  // Nothing to fetch: no web address at all, no external script or style sheet, and
  // every template marker filled in.
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find("@PITCHLAB_"), std::string::npos);
  EXPECT_NE(html.find("pitchlabViewer"), std::string::npos);  // the script is inline

  const Replay replay = ReadReplay(MatchReplay());
  const json data = PageData(html);
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["format"], "pitchlab-viewer");
  EXPECT_EQ(data["home"]["name"], replay.header.home_name);
  EXPECT_EQ(data["away"]["roles"].get<std::vector<std::string>>(),
            replay.header.labels[1].roles);
  const std::size_t n = replay.ticks.size();
  ASSERT_EQ(data["n"].get<std::size_t>(), n);
  ASSERT_EQ(data["robots"].size(), 30 * n);
  ASSERT_EQ(data["ball"].size(), 2 * n);
  ASSERT_EQ(data["score"].size(), 2 * n);
  EXPECT_EQ(data["score"][2 * n - 2], replay.ticks.back().score[0]);
  EXPECT_EQ(data["score"][2 * n - 1], replay.ticks.back().score[1]);
  EXPECT_EQ(data["tick"][n - 1], replay.ticks.back().tick);
  // Positions to the millimetre, headings to the milliradian, at a few ticks.
  for (const std::size_t i : {std::size_t{0}, n / 2, n - 1}) {
    const TickRecord& t = replay.ticks[i];
    EXPECT_NEAR(data["ball"][2 * i].get<double>(), t.ball.x, 5e-4 + 1e-9) << i;
    EXPECT_NEAR(data["ball"][2 * i + 1].get<double>(), t.ball.y, 5e-4 + 1e-9) << i;
    const std::size_t k = 30 * i + 3 * (5 + 2);  // away robot 2
    EXPECT_NEAR(data["robots"][k].get<double>(), t.robot_pos[1][2].x, 5e-4 + 1e-9);
    EXPECT_NEAR(data["robots"][k + 1].get<double>(), t.robot_pos[1][2].y, 5e-4 + 1e-9);
    EXPECT_NEAR(data["robots"][k + 2].get<double>(), t.robot_heading[1][2], 5e-4 + 1e-9);
    EXPECT_EQ(data["roles"][10 * i + 5 + 2],
              t.roles[1][2] == kNoLabel ? -1 : t.roles[1][2]);
  }
  // Every call is an event, in order, at its tick.
  std::size_t calls = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (replay.ticks[i].call == CallKind::kNone) continue;
    ASSERT_LT(calls, data["events"].size());
    EXPECT_EQ(data["events"][calls][0], i);
    EXPECT_EQ(data["events"][calls][1], static_cast<int>(replay.ticks[i].call));
    ++calls;
  }
  EXPECT_EQ(data["events"].size(), calls);
  EXPECT_GE(calls, 2u);  // half time and full time at least
}

TEST(ViewCommand, DefaultPageIsNextToTheReplay) {
  const std::string copy = ::testing::TempDir() + "/view_default.pitchreplay";
  std::filesystem::copy_file(MatchReplay(), copy,
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::remove(copy + ".html");
  const auto r = RunPitchlab("view " + copy);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out, copy + ".html\n");
  EXPECT_TRUE(std::filesystem::exists(copy + ".html"));
  EXPECT_FALSE(std::filesystem::exists(copy + ".html.tmp"));
}

TEST(ViewCommand, BadReplayIsAClearError) {
  const std::string bad = ::testing::TempDir() + "/view_bad.pitchreplay";
  std::ofstream(bad) << "not a replay";
  const auto r = RunPitchlab("view " + bad, /*merge_stderr=*/true);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.out.find(bad), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bad magic"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(bad + ".html"));

  const std::string missing = ::testing::TempDir() + "/view_missing.pitchreplay";
  const auto m = RunPitchlab("view " + missing, true);
  EXPECT_NE(m.exit_code, 0);
  EXPECT_NE(m.out.find(missing), std::string::npos) << m.out;
  EXPECT_NE(m.out.find("cannot open"), std::string::npos) << m.out;
}

TEST(ViewCommand, PortNeedsServeAndARange) {
  const auto a = RunPitchlab("view " + MatchReplay() + " --port 8000", true);
  EXPECT_NE(a.exit_code, 0);
  EXPECT_NE(a.out.find("--serve"), std::string::npos) << a.out;
  const auto b = RunPitchlab("view " + MatchReplay() + " --serve --port 70000", true);
  EXPECT_NE(b.exit_code, 0);
  EXPECT_NE(b.out.find("--port"), std::string::npos) << b.out;
}

// A two-tick replay with known values, to check the JSON's exact text.
Replay TinyReplay() {
  Replay r;
  r.header.home_name = "a<b";  // must not be able to close the page's <script>
  r.header.away_name = "idle";
  r.header.labels[0].modes = {"defense", "attack"};
  r.header.labels[0].roles = {"goalkeeper", "attacker"};
  r.header.seed = 42;
  r.header.half_duration = 1.5;
  r.header.config_json = R"({"field":{"goal_width":0.5},"robot":{"size":0.08}})";
  r.match_hash = 0xabc;
  for (int i = 0; i < 2; ++i) {
    TickRecord t;
    t.tick = i + 1;
    t.time = (i + 1) / 60.0;
    t.ball = {0.12345, -0.0004};
    t.robot_pos[0][0] = {-1.0, 0.5};
    t.robot_heading[0][0] = 3.14159;
    t.mode = {1, kNoLabel};
    t.roles[0][0] = 0;
    t.roles[0][1] = 1;
    r.ticks.push_back(t);
  }
  r.ticks[1].call = CallKind::kGoal;
  r.ticks[1].call_team = 0;
  r.ticks[1].call_rule = CallRule::kGoal;
  r.ticks[1].restart = RestartKind::kKickOff;
  r.ticks[1].restart_team = 1;
  return r;
}

TEST(ViewerPage, JsonIsCompactAndExact) {
  const std::string text = ViewerReplayJson(TinyReplay());
  EXPECT_EQ(text.find('<'), std::string::npos);
  EXPECT_NE(text.find("\"a\\u003cb\""), std::string::npos) << text.substr(0, 200);
  EXPECT_NE(text.find("\"ball\":[0.123,0.000,0.123,0.000]"), std::string::npos)
      << "fixed 3 decimals, no -0.000";
  EXPECT_NE(text.find("\"time\":[0.017,0.033]"), std::string::npos);
  // [row, call, team, foul, rule, restart, restart team, own goal, spot x, spot y]
  EXPECT_NE(text.find("\"events\":[[1,1,0,0,1,1,1,0,0.0000,0.0000]]"), std::string::npos);
  EXPECT_NE(text.find("\"mode\":[1,-1,1,-1]"), std::string::npos);
  const json j = json::parse(text);
  EXPECT_EQ(j["home"]["name"], "a<b");
  EXPECT_EQ(j["robots"][0], -1.0);
  EXPECT_EQ(j["robots"][2], 3.142);
  EXPECT_EQ(j["roles"][0], 0);
  EXPECT_EQ(j["roles"][1], 1);
  EXPECT_EQ(j["roles"][2], -1);
  EXPECT_EQ(j["seed"], "42");
  EXPECT_EQ(j["match_hash"], "0000000000000abc");
  EXPECT_EQ(j["calls"][1], "goal");
  EXPECT_EQ(j["version"], 2);
  EXPECT_EQ(j["rules"][static_cast<int>(CallRule::kWallPin)], "wall_pin");
  EXPECT_EQ(j["restarts"][1], "kick_off");
  EXPECT_EQ(j["states"][2], "place_kick");
  EXPECT_EQ(j["field"]["goal_width"], 0.5);       // from config_json
  EXPECT_EQ(j["field"]["goal_area_width"], 0.5);  // from the mirosot preset
  EXPECT_EQ(j["robot_size"], 0.08);
  EXPECT_EQ(text, ViewerReplayJson(TinyReplay()));  // deterministic

  const std::string html = ViewerHtml(TinyReplay());
  EXPECT_NE(html.find("<title>pitchlab replay: a&lt;b vs idle</title>"),
            std::string::npos);
  EXPECT_EQ(PageData(html), j);
}

TEST(ViewerPage, SceneFallsBackToTheNamedPresetAndKeepsTheHeaderSize) {
  ReplayHeader h;
  h.field_name = "vsss";
  h.field_length = 1.6;
  h.field_width = 1.3;
  h.config_json = "not json";
  const ViewerScene vsss = SceneFromReplayHeader(h);
  EXPECT_EQ(vsss.field.length, 1.6);
  EXPECT_EQ(vsss.field.goal_width, FieldPreset("vsss").goal_width);
  EXPECT_EQ(vsss.robot_size, 0.075);
  h.field_name = "moon";
  const ViewerScene moon = SceneFromReplayHeader(h);
  EXPECT_EQ(moon.field.name, "moon");
  EXPECT_EQ(moon.field.goal_width, FieldPreset("mirosot").goal_width);
  EXPECT_EQ(moon.field.width, 1.3);
}

TEST(PageServer, AnswersRequests) {
  EXPECT_EQ(AnswerHttpRequest("GET / HTTP/1.1\r\nHost: x\r\n", "<p>hi</p>"),
            "HTTP/1.0 200 OK\r\nContent-Type: text/html; charset=utf-8\r\n"
            "Content-Length: 9\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n"
            "<p>hi</p>");
  EXPECT_EQ(
      AnswerHttpRequest("GET /index.html?x=1 HTTP/1.1\r\n", "p").rfind("HTTP/1.0 200", 0),
      0u);
  const std::string head = AnswerHttpRequest("HEAD / HTTP/1.1\r\n", "page");
  EXPECT_EQ(head.rfind("HTTP/1.0 200", 0), 0u);
  EXPECT_EQ(head.substr(head.size() - 4), "\r\n\r\n");  // no body
  EXPECT_EQ(
      AnswerHttpRequest("GET /etc/passwd HTTP/1.1\r\n", "p").rfind("HTTP/1.0 404", 0),
      0u);
  EXPECT_EQ(AnswerHttpRequest("POST / HTTP/1.1\r\n", "p").rfind("HTTP/1.0 405", 0), 0u);
  EXPECT_EQ(AnswerHttpRequest("garbage", "p").rfind("HTTP/1.0 400", 0), 0u);
  EXPECT_THROW(PageServer("p", 65536), std::invalid_argument);
}

// One HTTP exchange with 127.0.0.1:port; returns everything the server sent.
std::string Fetch(int port, const std::string& request) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    close(fd);
    return "";
  }
  EXPECT_EQ(send(fd, request.data(), request.size(), 0),
            static_cast<ssize_t>(request.size()));
  std::string reply;
  char buf[4096];
  ssize_t n;
  while ((n = recv(fd, buf, sizeof buf, 0)) > 0)
    reply.append(buf, static_cast<std::size_t>(n));
  close(fd);
  return reply;
}

TEST(PageServer, ServesThePageOnLoopback) {
  const std::string page(200000, 'x');  // larger than a socket buffer: sent in pieces
  PageServer server(page, 0);
  ASSERT_GT(server.port(), 0);
  EXPECT_EQ(server.Url(), "http://127.0.0.1:" + std::to_string(server.port()) + "/");
  std::thread serving([&server] { server.Serve(/*max_answers=*/2); });
  // An idle connection (a browser's speculative one) must not hold up the others.
  const int idle = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(server.port()));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(connect(idle, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
  const std::string ok =
      Fetch(server.port(), "GET / HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  EXPECT_EQ(ok.rfind("HTTP/1.0 200 OK\r\n", 0), 0u) << ok.substr(0, 80);
  EXPECT_EQ(ok.substr(ok.size() - page.size()), page);
  const std::string missing = Fetch(server.port(), "GET /nope HTTP/1.1\r\n\r\n");
  EXPECT_EQ(missing.rfind("HTTP/1.0 404", 0), 0u);
  serving.join();  // returns after two answers, dropping the idle connection
  close(idle);
}

TEST(PageServer, StopEndsServe) {
  PageServer server("p", 0);
  std::thread serving([&server] { server.Serve(); });
  server.Stop();
  serving.join();  // hangs (and ctest times out) if Stop() does not end Serve()
}

TEST(PageServer, TakenPortIsAClearError) {
  PageServer first("p", 0);
  try {
    PageServer second("p", first.port());
    FAIL() << "a second server bound the same port";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(first.port())), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pitchlab
