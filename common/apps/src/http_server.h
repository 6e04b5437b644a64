// A small HTTP/1.1 server for the coach console (`crewsim gateway`): GET only, one
// response per connection (Connection: close) except Server-Sent Events streams, which
// stay open and receive every Broadcast(). Loopback by default; meant for a club's LAN,
// not the internet (no TLS, no authentication: docs/operations.md).
//
// Bounds: requests up to 8 KiB (431 beyond), at most max_clients connections at once
// (503 beyond), a request must arrive within 5 s; an SSE client that cannot keep up
// (more than 1 MiB queued) is disconnected.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace crewsim::apps {

struct HttpResponse {
  int status = 200;
  std::string content_type = "text/plain; charset=utf-8";
  std::string body;
};

class HttpServer {
 public:
  /// GET path (without the query) -> response; called on the server thread.
  using Handler = std::function<HttpResponse(const std::string& path)>;

  /// Binds `host:port` (port 0: any free port, see port()) and starts serving. `sse_path`:
  /// the path of the event stream. Throws crewsim::Error if the address cannot be bound.
  HttpServer(const std::string& host, int port, Handler handler, std::string sse_path = "/events",
             int max_clients = 32);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  int port() const { return port_; }
  /// Sends `data` as one SSE event ("data: ...\n\n"; `data` must not hold a newline) to
  /// every open stream. Thread-safe.
  void Broadcast(const std::string& data);
  /// Open event streams.
  int sse_clients() const { return sse_count_.load(); }
  std::uint64_t requests() const { return requests_.load(); }

 private:
  struct Conn {
    int fd = -1;
    std::string in, out;
    bool sse = false;
    bool close_after_write = false;
    std::int64_t accepted_ns = 0;
  };
  void Loop();
  void OnReadable(Conn& c);
  void Respond(Conn& c, const HttpResponse& r);

  Handler handler_;
  std::string sse_path_;
  int max_clients_;
  int listen_fd_ = -1;
  int wake_[2] = {-1, -1};
  int port_ = 0;
  // conns_: the map, and an event stream's out and close flag (Broadcast writes them). A
  // plain request's Conn is touched by the server thread only.
  std::mutex mu_;
  std::map<int, Conn> conns_;  // by fd
  std::atomic<bool> stop_{false};
  std::atomic<int> sse_count_{0};
  std::atomic<std::uint64_t> requests_{0};
  std::thread thread_;
};

}  // namespace crewsim::apps
