#include "viewer/page_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <utility>
#include <vector>

namespace pitchlab {
namespace {

// A request larger than this before its blank line is not a browser asking for a page.
constexpr std::size_t kMaxRequestBytes = 16 * 1024;

std::string SystemError(const std::string& what) {
  return what + ": " + std::strerror(errno);
}

void SetNonBlocking(int fd) {
  const int flags = fcntl(fd, F_GETFL, 0);
  if (flags < 0 || fcntl(fd, F_SETFL, flags | O_NONBLOCK) < 0) {
    throw std::runtime_error(
        SystemError("page server: cannot make a socket non-blocking"));
  }
}

std::string Response(const char* status, const char* type, const std::string& body,
                     bool head) {
  std::string r = std::string("HTTP/1.0 ") + status + "\r\n";
  r += std::string("Content-Type: ") + type + "\r\n";
  r += "Content-Length: " + std::to_string(body.size()) + "\r\n";
  // The page is made for one replay; a cached copy of another replay's page would
  // be confusing.
  r += "Cache-Control: no-store\r\nConnection: close\r\n\r\n";
  if (!head) r += body;
  return r;
}

using Clock = std::chrono::steady_clock;

// While accept() fails for lack of file descriptors, it is retried this often (not at
// once: the listening socket stays readable, and retrying at once would spin).
constexpr std::chrono::milliseconds kAcceptPause{100};

// One accepted connection: what it sent so far, then what is left to send back.
struct Client {
  int fd = -1;
  std::string in;
  std::string out;
  std::size_t sent = 0;
  bool answering = false;
  Clock::time_point accepted;
  Clock::time_point last_activity;
};

// When the connection is closed unless it does something: idle, or still not asking.
Clock::time_point Deadline(const Client& c, const PageServerLimits& limits) {
  const Clock::time_point idle = c.last_activity + limits.idle_timeout;
  return c.answering ? idle : std::min(idle, c.accepted + limits.request_timeout);
}

// The connection that has waited longest without a whole request (clients.end() when
// every one is being answered): the one a new connection replaces when all are taken.
std::vector<Client>::iterator LongestSilent(std::vector<Client>& clients) {
  auto best = clients.end();
  for (auto it = clients.begin(); it != clients.end(); ++it) {
    if (!it->answering && (best == clients.end() || it->accepted < best->accepted)) {
      best = it;
    }
  }
  return best;
}

// Reads what the client sent; once its request is complete, prepares the answer.
// Returns true when the connection is done (closed, failed or asking too much).
bool ReadRequest(Client& c, const std::string& page) {
  char buf[4096];
  const ssize_t n = recv(c.fd, buf, sizeof buf, 0);
  if (n > 0) {
    c.in.append(buf, static_cast<std::size_t>(n));
    c.last_activity = Clock::now();
    const std::size_t end = RequestEnd(c.in);
    if (end != std::string::npos) {
      c.out = AnswerHttpRequest(c.in.substr(0, end), page);
      c.answering = true;
      return false;
    }
    return c.in.size() > kMaxRequestBytes;
  }
  // Closed before asking (e.g. a speculative connection), or failed.
  return n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR);
}

// Sends more of the answer. Returns true when the connection is done; *answered
// counts a completely sent answer.
bool WriteAnswer(Client& c, std::size_t* answered) {
  const ssize_t n =
      send(c.fd, c.out.data() + c.sent, c.out.size() - c.sent, MSG_NOSIGNAL);
  if (n > 0) {
    c.sent += static_cast<std::size_t>(n);
    c.last_activity = Clock::now();
    if (c.sent < c.out.size()) return false;
    ++*answered;
    return true;
  }
  return n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR;  // gone
}

void CloseWhere(std::vector<Client>& clients, bool (*done)(const Client&)) {
  for (Client& c : clients) {
    if (c.fd >= 0 && done(c)) {
      close(c.fd);
      c.fd = -1;
    }
  }
  std::erase_if(clients, [](const Client& c) { return c.fd < 0; });
}

}  // namespace

std::size_t RequestEnd(const std::string& received) {
  std::size_t begin = 0;
  while (true) {
    const std::size_t lf = received.find('\n', begin);
    if (lf == std::string::npos) return std::string::npos;
    const std::size_t length = lf - begin;
    if (length == 0 || (length == 1 && received[begin] == '\r')) return lf + 1;
    begin = lf + 1;
  }
}

std::string AnswerHttpRequest(const std::string& request, const std::string& page) {
  std::string line = request.substr(0, request.find('\n'));
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::size_t sp1 = line.find(' ');
  const std::size_t sp2 = sp1 == std::string::npos ? sp1 : line.find(' ', sp1 + 1);
  if (sp1 == std::string::npos) {
    return Response("400 Bad Request", "text/plain; charset=utf-8", "bad request line\n",
                    false);
  }
  const std::string method = line.substr(0, sp1);
  std::string target =
      line.substr(sp1 + 1, sp2 == std::string::npos ? std::string::npos : sp2 - sp1 - 1);
  target = target.substr(0, target.find_first_of("?#"));
  const bool head = method == "HEAD";
  if (method != "GET" && !head) {
    return Response("405 Method Not Allowed", "text/plain; charset=utf-8",
                    "only GET and HEAD are served\n", false);
  }
  if (target == "/" || target == "/index.html") {
    return Response("200 OK", "text/html; charset=utf-8", page, head);
  }
  return Response("404 Not Found", "text/plain; charset=utf-8",
                  "not found: this server only serves the replay page at /\n", head);
}

PageServer::PageServer(std::string page, int port, PageServerLimits limits)
    : page_(std::move(page)), limits_(limits) {
  if (port < 0 || port > 65535) {
    throw std::invalid_argument(
        "--port: " + std::to_string(port) +
        " is not a TCP port; allowed: 0 (any free port) to 65535");
  }
  listen_fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw std::runtime_error(SystemError("page server: socket()"));
  const int one = 1;
  setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // 127.0.0.1 only, by design
  if (bind(listen_fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0 ||
      listen(listen_fd_, 16) != 0) {
    const std::string why =
        SystemError("cannot listen on 127.0.0.1:" + std::to_string(port));
    close(listen_fd_);
    throw std::runtime_error(why + " (choose another --port, or 0 for any free port)");
  }
  socklen_t len = sizeof addr;
  getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  if (pipe2(wake_pipe_, O_CLOEXEC | O_NONBLOCK) != 0) {
    close(listen_fd_);
    throw std::runtime_error(SystemError("page server: pipe()"));
  }
  SetNonBlocking(listen_fd_);
}

PageServer::~PageServer() {
  if (listen_fd_ >= 0) close(listen_fd_);
  for (const int fd : wake_pipe_) {
    if (fd >= 0) close(fd);
  }
}

std::string PageServer::Url() const {
  return "http://127.0.0.1:" + std::to_string(port_) + "/";
}

void PageServer::Stop() {
  stop_.store(true);
  const char byte = 1;
  // Async-signal-safe; a full pipe already holds a wake-up, so a failed write is fine.
  [[maybe_unused]] const ssize_t n = write(wake_pipe_[1], &byte, 1);
}

void PageServer::Serve(std::size_t max_answers) {
  std::vector<Client> clients;
  std::size_t answered = 0;
  Clock::time_point accept_again{};  // accept() failed for lack of descriptors: wait
  const auto some_answering = [&clients] {
    return std::any_of(clients.begin(), clients.end(),
                       [](const Client& c) { return c.answering; });
  };
  while (!stop_.load() &&
         (max_answers == 0 || answered < max_answers || some_answering())) {
    const bool accepting = max_answers == 0 || answered < max_answers;
    // Done: finish the answers in flight, drop connections that asked nothing yet.
    if (!accepting) CloseWhere(clients, [](const Client& c) { return !c.answering; });
    const Clock::time_point now = Clock::now();
    // All places taken: a new connection may still replace one that asks nothing.
    const bool room = clients.size() < limits_.max_connections ||
                      LongestSilent(clients) != clients.end();
    const bool listen = accepting && room && now >= accept_again;
    std::vector<pollfd> fds;
    fds.push_back({wake_pipe_[0], POLLIN, 0});
    fds.push_back({listen_fd_, static_cast<short>(listen ? POLLIN : 0), 0});
    Clock::time_point wake =
        now >= accept_again ? Clock::time_point::max() : accept_again;
    for (const Client& c : clients) {
      fds.push_back({c.fd, static_cast<short>(c.answering ? POLLOUT : POLLIN), 0});
      wake = std::min(wake, Deadline(c, limits_));
    }
    const int timeout_ms =
        wake == Clock::time_point::max()
            ? -1
            : static_cast<int>(std::clamp<std::int64_t>(
                  std::chrono::ceil<std::chrono::milliseconds>(wake - now).count(), 0,
                  60'000));
    if (poll(fds.data(), fds.size(), timeout_ms) < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(SystemError("page server: poll()"));
    }
    if (fds[0].revents != 0) break;  // Stop()
    // Clients first, since accepting appends to `clients`.
    const Clock::time_point after = Clock::now();
    for (std::size_t i = 0; i < clients.size(); ++i) {
      Client& c = clients[i];
      bool done = after >= Deadline(c, limits_);  // idle, or never asked: close it
      if (!done && fds[i + 2].revents != 0) {
        done = c.answering ? WriteAnswer(c, &answered) : ReadRequest(c, page_);
      }
      if (done) {
        close(c.fd);
        c.fd = -1;
      }
    }
    std::erase_if(clients, [](const Client& c) { return c.fd < 0; });
    if (listen && (fds[1].revents & POLLIN) != 0) {
      for (;;) {
        const bool full = clients.size() >= limits_.max_connections;
        if (full && LongestSilent(clients) == clients.end()) break;
        const int fd =
            accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (fd < 0) {
          if (errno == EMFILE || errno == ENFILE || errno == ENOBUFS || errno == ENOMEM) {
            accept_again = Clock::now() + kAcceptPause;
          }
          break;  // EAGAIN: no more waiting; anything else: try again later
        }
        if (full) {  // the new one takes the place of the longest silent one
          const auto silent = LongestSilent(clients);
          close(silent->fd);
          clients.erase(silent);
        }
        Client c;
        c.fd = fd;
        c.accepted = c.last_activity = Clock::now();
        clients.push_back(std::move(c));
      }
    }
  }
  for (const Client& c : clients) close(c.fd);
}

}  // namespace pitchlab
