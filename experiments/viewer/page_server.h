// A tiny HTTP server that serves one page on the loopback interface, for
// `pitchlab view REPLAY --serve`. It binds 127.0.0.1 only (never another interface),
// answers GET and HEAD of "/" (and "/index.html") with the page, 404 for any other path
// and 405 for any other method, closes every connection after one answer (HTTP/1.0 style)
// and serves several connections at once from one thread with poll(), so a browser's
// speculative extra connections never stall the page.
#pragma once

#include <atomic>
#include <cstddef>
#include <string>

namespace pitchlab {

class PageServer {
 public:
  // Binds 127.0.0.1:`port` and listens; port 0 lets the OS pick a free port (see port()).
  // Throws std::invalid_argument for a port outside 0..65535, std::runtime_error naming
  // the port and the system's reason when it cannot bind (e.g. the port is taken).
  PageServer(std::string page, int port);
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
  int listen_fd_ = -1;
  int wake_pipe_[2] = {-1, -1};  // Stop() writes a byte here to wake poll()
  int port_ = 0;
  std::atomic<bool> stop_{false};
};

// The answer to one HTTP request for `page` (status line, headers and body, for HEAD
// the headers only), given the request's text up to its blank line. Exposed for tests.
std::string AnswerHttpRequest(const std::string& request, const std::string& page);

}  // namespace pitchlab
