// The replay page server's limits (viewer/page_server.h): idle connections and those
// that never ask are closed after their timeouts, at most max_connections are open at
// once (a new one replaces the longest silent one), a silent connection never delays a
// real request, and a request whose lines end in a bare LF is answered.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "viewer/page_server.h"

namespace pitchlab {
namespace {

using namespace std::chrono_literals;

int Connect(int port) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  EXPECT_EQ(connect(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr), 0);
  return fd;
}

// Everything the server sends on `fd` until it closes it (at most `limit` to wait).
std::string ReadAll(int fd, std::chrono::milliseconds limit) {
  std::string reply;
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 50) <= 0) continue;
    char buf[4096];
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n <= 0) return reply + (n == 0 ? "<closed>" : "<error>");
    reply.append(buf, static_cast<std::size_t>(n));
  }
  return reply + "<still open>";
}

TEST(PageServerLimits, RequestsEndingInBareLineFeedsAreAnswered) {
  EXPECT_EQ(RequestEnd("GET / HTTP/1.0\n\n"), 16u);
  EXPECT_EQ(RequestEnd("GET / HTTP/1.0\r\nHost: x\r\n\r\nrest"), 27u);
  EXPECT_EQ(RequestEnd("GET / HTTP/1.0\nHost: x\n"), std::string::npos);
  PageServer server("<p>page</p>", 0);
  std::thread serving([&server] { server.Serve(/*max_answers=*/1); });
  const int fd = Connect(server.port());
  const std::string request = "GET / HTTP/1.0\nHost: 127.0.0.1\n\n";
  ASSERT_EQ(send(fd, request.data(), request.size(), 0),
            static_cast<ssize_t>(request.size()));
  const std::string reply = ReadAll(fd, 5000ms);
  EXPECT_EQ(reply.rfind("HTTP/1.0 200 OK\r\n", 0), 0u) << reply;
  EXPECT_NE(reply.find("<p>page</p><closed>"), std::string::npos) << reply;
  close(fd);
  serving.join();
}

TEST(PageServerLimits, IdleConnectionsAreClosed) {
  PageServer server("page", 0, PageServerLimits{200ms, 2, 200ms});
  std::thread serving([&server] { server.Serve(/*max_answers=*/1); });
  const int idle1 = Connect(server.port());
  const int idle2 = Connect(server.port());
  // Closed by the server, not left open.
  EXPECT_EQ(ReadAll(idle1, 2000ms), "<closed>");
  EXPECT_EQ(ReadAll(idle2, 2000ms), "<closed>");
  const int asking = Connect(server.port());
  const std::string request = "GET / HTTP/1.1\r\n\r\n";
  ASSERT_EQ(send(asking, request.data(), request.size(), 0),
            static_cast<ssize_t>(request.size()));
  EXPECT_EQ(ReadAll(asking, 5000ms).rfind("HTTP/1.0 200 OK", 0), 0u);
  for (int fd : {idle1, idle2, asking}) close(fd);
  serving.join();
}

// A slowloris: connections that open and send nothing must not delay a real request,
// whether places are left (poll serves them side by side) or all are taken (the new
// one replaces the longest silent one). The order is checked, not the speed: the
// answer comes while a silent connection is still open (the timeouts are a minute).
TEST(PageServerLimits, ASilentConnectionNeverDelaysARealRequest) {
  for (const std::size_t cap : {std::size_t{64}, std::size_t{2}}) {
    PageServer server("page", 0, PageServerLimits{60'000ms, cap, 60'000ms});
    std::thread serving([&server] { server.Serve(); });  // until Stop()
    const int silent1 = Connect(server.port());
    const int silent2 = Connect(server.port());
    std::this_thread::sleep_for(50ms);  // both accepted, in the server's places
    const int asking = Connect(server.port());
    const std::string request = "GET / HTTP/1.0\r\n\r\n";
    ASSERT_EQ(send(asking, request.data(), request.size(), 0),
              static_cast<ssize_t>(request.size()));
    const std::string reply = ReadAll(asking, 20'000ms);  // generous: not a speed test
    EXPECT_EQ(reply.rfind("HTTP/1.0 200 OK", 0), 0u) << "cap " << cap << ": " << reply;
    EXPECT_NE(reply.find("page<closed>"), std::string::npos) << reply;
    // Answered while the newer silent connection is still open (no timeout was waited
    // for); with two places the older one made room.
    pollfd p{silent2, POLLIN, 0};
    EXPECT_EQ(poll(&p, 1, 0), 0) << "cap " << cap << ": the silent connection was closed";
    if (cap == 2) {
      EXPECT_EQ(ReadAll(silent1, 2000ms), "<closed>");
    }
    server.Stop();
    serving.join();
    for (int fd : {silent1, silent2, asking}) close(fd);
  }
}

TEST(PageServerLimits, AConnectionThatNeverAsksIsClosedSoon) {
  // The request timeout, not the (long) idle one, closes a connection that asks nothing.
  PageServer server("page", 0, PageServerLimits{60'000ms, 64, 200ms});
  std::thread serving([&server] { server.Serve(); });
  const int silent = Connect(server.port());
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(ReadAll(silent, 20'000ms), "<closed>");
  EXPECT_LT(std::chrono::steady_clock::now() - start, 20'000ms);
  server.Stop();
  serving.join();
  close(silent);
}

// With its file descriptors used up by idle connections, accept() fails (EMFILE) while
// the listening socket stays readable: the server must wait, not retry at once.
TEST(PageServerLimits, AServerOutOfFileDescriptorsDoesNotSpin) {
  int port_pipe[2];
  ASSERT_EQ(pipe(port_pipe), 0);
  const pid_t child = fork();
  if (child == 0) {  // the server, with room for only a few connections
    // Room for what is open already (inherited descriptors, a sanitizer's), the server's
    // own three and a few connections.
    rlim_t open_now = 0;
    for ([[maybe_unused]] const auto& e :
         std::filesystem::directory_iterator("/proc/self/fd")) {
      ++open_now;
    }
    const rlimit few{open_now + 6, open_now + 6};
    setrlimit(RLIMIT_NOFILE, &few);
    PageServer server("page", 0, PageServerLimits{10'000ms, 64});
    const int port = server.port();
    if (write(port_pipe[1], &port, sizeof port) != sizeof port) _exit(2);
    server.Serve();
    _exit(0);
  }
  int port = 0;
  ASSERT_EQ(read(port_pipe[0], &port, sizeof port), static_cast<ssize_t>(sizeof port));
  std::vector<int> idle;
  for (int i = 0; i < 10; ++i) idle.push_back(Connect(port));  // more than it can take
  std::this_thread::sleep_for(600ms);
  kill(child, SIGKILL);
  int status = 0;
  rusage usage{};
  wait4(child, &status, 0, &usage);
  const double cpu = usage.ru_utime.tv_sec + usage.ru_stime.tv_sec +
                     (usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e6;
  EXPECT_LT(cpu, 0.2) << "seconds of CPU in 0.6 s of waiting";
  for (int fd : idle) close(fd);
  close(port_pipe[0]);
  close(port_pipe[1]);
}

}  // namespace
}  // namespace pitchlab
