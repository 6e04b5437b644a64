// A test client for HTTP over real loopback sockets: one request per connection, the reply
// read until the server closes (tests/http, tests/e2e's gateway tests, tests/fuzz/fuzz_http_request.cc).
// No gtest.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <string>

namespace crewsim::test {

// A TCP connection to dst:port from source address `src` (any loopback address 127.x works
// as a distinct client). -1 if refused.
inline int Connect(int port, const char* src = "127.0.0.1", const char* dst = "127.0.0.1") {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  ::inet_pton(AF_INET, src, &a.sin_addr);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  a.sin_port = htons(static_cast<std::uint16_t>(port));
  ::inet_pton(AF_INET, dst, &a.sin_addr);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

inline void SendAll(int fd, const std::string& s) {
  std::size_t off = 0;
  while (off < s.size()) {
    const ssize_t n = ::send(fd, s.data() + off, s.size() - off, MSG_NOSIGNAL);
    if (n <= 0) return;  // the server closed it: what it answered is read by the caller
    off += static_cast<std::size_t>(n);
  }
}

// Reads until the peer closes, `stop(reply)` or `timeout_s`. *closed: the peer closed.
inline std::string Read(int fd, double timeout_s, bool* closed = nullptr,
                        const std::function<bool(const std::string&)>& stop = {}) {
  std::string reply;
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  char buf[8192];
  if (closed != nullptr) *closed = false;
  while (std::chrono::steady_clock::now() < end && !(stop && stop(reply))) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 50) <= 0) continue;
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n <= 0) {
      if (closed != nullptr) *closed = true;
      break;
    }
    reply.append(buf, static_cast<std::size_t>(n));
  }
  return reply;
}

// Sends `request` from `src` to dst:port and reads until the peer closes, `stop(reply)` is
// true or `timeout_s` passes. Empty if the connection was refused.
inline std::string Exchange(int port, const std::string& request, double timeout_s = 5.0,
                            const std::function<bool(const std::string&)>& stop = {}, const char* src = "127.0.0.1",
                            const char* dst = "127.0.0.1") {
  const int fd = Connect(port, src, dst);
  if (fd < 0) return {};
  SendAll(fd, request);
  std::string r = Read(fd, timeout_s, nullptr, stop);
  ::close(fd);
  return r;
}

// The status code of an HTTP reply, 0 if it does not start with "HTTP/1.x NNN".
inline int Status(const std::string& reply) {
  if (reply.rfind("HTTP/1.", 0) != 0 || reply.size() < 12) return 0;
  return std::atoi(reply.c_str() + 9);
}

inline std::string Body(const std::string& reply) {
  const auto p = reply.find("\r\n\r\n");
  return p == std::string::npos ? std::string() : reply.substr(p + 4);
}

// A free TCP port on 127.0.0.1 (bound and released: a server binds it right after).
inline int FreePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  socklen_t len = sizeof a;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
  ::close(fd);
  return ntohs(a.sin_port);
}

}  // namespace crewsim::test
