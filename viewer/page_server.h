// A tiny HTTP server that serves one page on the loopback interface, for
// `pitchlab view REPLAY --serve`. It binds 127.0.0.1 only (never another interface),
// answers GET and HEAD of "/" (and "/index.html") with the page, 404 for any other path
// and 405 for any other method, closes every connection after one answer (HTTP/1.0 style)
// and serves several connections at once from one thread with poll(), so a browser's
// speculative extra connections never stall the page. A request may end its lines in
// CRLF or a bare LF. A connection must send its whole request within a short timeout and
// is closed when idle for longer, and at most max_connections are open at once: when
// they are all taken, a new connection takes the place of the one that has waited
// longest without asking anything (a slow or silent client never makes a real request
// wait). So connections that send nothing can neither exhaust the file descriptors,
// nor delay others, nor make the server spin; when accept() fails for lack of
// descriptors it pauses instead of retrying at once.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <string>

namespace pitchlab {

struct PageServerLimits {
  // A connection that sends or takes nothing for this long is closed.
  std::chrono::milliseconds idle_timeout{10'000};
  std::size_t max_connections = 64;
  // A connection that has not sent its whole request this long after it was accepted
  // is closed (a browser sends it at once).
  std::chrono::milliseconds request_timeout{2'000};
};

class PageServer {
 public:
  // Binds 127.0.0.1:`port` and listens; port 0 lets the OS pick a free port (see port()).
  // Throws std::invalid_argument for a port outside 0..65535, std::runtime_error naming
  // the port and the system's reason when it cannot bind (e.g. the port is taken).
  PageServer(std::string page, int port, PageServerLimits limits = {});
  ~PageServer();
  PageServer(const PageServer&) = delete;
  PageServer& operator=(const PageServer&) = delete;

  int port() const { return port_; }
  // "http://127.0.0.1:<port>/"
  std::string Url() const;

  // Serves until Stop() is called, or until `max_answers` requests have been answered
  // when it is positive. Throws std::runtime_error when polling the sockets fails.
  void Serve(std::size_t max_answers = 0);
  // Makes Serve() return soon; safe to call from another thread or a signal handler.
  void Stop();

 private:
  std::string page_;
  PageServerLimits limits_;
  int listen_fd_ = -1;
  int wake_pipe_[2] = {-1, -1};  // Stop() writes a byte here to wake poll()
  int port_ = 0;
  std::atomic<bool> stop_{false};
};

// The answer to one HTTP request for `page` (status line, headers and body, for HEAD
// the headers only), given the request's text up to its blank line. Exposed for tests.
std::string AnswerHttpRequest(const std::string& request, const std::string& page);

// Where the request in `received` ends: just after its blank line (CRLF CRLF, or bare
// LFs), or std::string::npos when it has not ended yet.
std::size_t RequestEnd(const std::string& received);

}  // namespace pitchlab
