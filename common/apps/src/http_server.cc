// HttpServer (http_server.h): one poll() thread, non-blocking sockets.
#include "http_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "crewsim/util/check.h"

namespace crewsim::apps {
namespace {
constexpr std::size_t kMaxRequestBytes = 8192;
constexpr std::size_t kMaxSseBacklogBytes = std::size_t{1} << 20;
constexpr std::int64_t kRequestTimeoutNs = 5'000'000'000;

std::int64_t MonoNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

const char* Reason(int status) {
  switch (status) {
    case 200: return "OK";
    case 400: return "Bad Request";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 431: return "Request Header Fields Too Large";
    case 503: return "Service Unavailable";
    default: return "Error";
  }
}

void SetNonBlocking(int fd) { ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL, 0) | O_NONBLOCK); }
}  // namespace

HttpServer::HttpServer(const std::string& host, int port, Handler handler, std::string sse_path, int max_clients)
    : handler_(std::move(handler)), sse_path_(std::move(sse_path)), max_clients_(max_clients) {
  CREWSIM_THROW_UNLESS(port >= 0 && port <= 65535, "gateway: port ", port, " is not in 0..65535");
  CREWSIM_THROW_UNLESS(max_clients >= 1, "gateway: max_clients must be at least 1");
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  CREWSIM_THROW_UNLESS(::inet_pton(AF_INET, host.c_str(), &addr.sin_addr) == 1, "gateway: '", host,
                       "' is not an IPv4 address (e.g. 127.0.0.1, or 0.0.0.0 for every interface)");
  listen_fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  CREWSIM_THROW_UNLESS(listen_fd_ >= 0, "gateway: socket: ", std::strerror(errno));
  const int one = 1;
  ::setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 || ::listen(listen_fd_, 16) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listen_fd_);
    throw Error(util::StrCat("gateway: cannot listen on ", host, ":", port, ": ", why));
  }
  socklen_t len = sizeof addr;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  SetNonBlocking(listen_fd_);
  CREWSIM_THROW_UNLESS(::pipe2(wake_, O_CLOEXEC | O_NONBLOCK) == 0, "gateway: pipe: ", std::strerror(errno));
  thread_ = std::thread([this] { Loop(); });
}

HttpServer::~HttpServer() {
  stop_.store(true);
  const char b = 1;
  (void)!::write(wake_[1], &b, 1);
  if (thread_.joinable()) thread_.join();
  for (auto& [fd, c] : conns_) ::close(fd);
  ::close(listen_fd_);
  ::close(wake_[0]);
  ::close(wake_[1]);
}

void HttpServer::Broadcast(const std::string& data) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    for (auto& [fd, c] : conns_) {
      if (!c.sse || c.close_after_write) continue;
      if (c.out.size() > kMaxSseBacklogBytes) {
        c.close_after_write = true;  // too slow: dropped (Loop closes it)
        c.out.clear();
        continue;
      }
      c.out += "data: ";
      c.out += data;
      c.out += "\n\n";
    }
  }
  const char b = 1;
  (void)!::write(wake_[1], &b, 1);
}

void HttpServer::Respond(Conn& c, const HttpResponse& r) {
  c.out += util::StrCat("HTTP/1.1 ", r.status, " ", Reason(r.status), "\r\nContent-Type: ", r.content_type,
                        "\r\nContent-Length: ", r.body.size(),
                        "\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n", r.body);
  c.close_after_write = true;
}

void HttpServer::OnReadable(Conn& c) {
  char buf[4096];
  for (;;) {
    const ssize_t n = ::recv(c.fd, buf, sizeof buf, 0);
    if (n > 0) {
      if (!c.sse) c.in.append(buf, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) {  // the peer closed: nothing more to send (an event stream's out is Broadcast's too)
      std::lock_guard<std::mutex> lock(mu_);
      c.close_after_write = true;
      c.out.clear();
    }
    break;
  }
  if (c.sse || c.close_after_write) return;
  const auto end = c.in.find("\r\n\r\n");
  if (end == std::string::npos) {
    if (c.in.size() > kMaxRequestBytes) Respond(c, {431, "text/plain", "request too large\n"});
    return;
  }
  ++requests_;
  const auto sp1 = c.in.find(' ');
  const auto sp2 = sp1 == std::string::npos ? sp1 : c.in.find(' ', sp1 + 1);
  if (sp2 == std::string::npos || sp2 > end) {
    Respond(c, {400, "text/plain", "bad request\n"});
    return;
  }
  const std::string method = c.in.substr(0, sp1);
  std::string path = c.in.substr(sp1 + 1, sp2 - sp1 - 1);
  if (const auto q = path.find('?'); q != std::string::npos) path.resize(q);
  if (method != "GET") {
    Respond(c, {405, "text/plain", "only GET\n"});
    return;
  }
  if (path == sse_path_) {
    std::lock_guard<std::mutex> lock(mu_);
    c.sse = true;
    ++sse_count_;
    c.out += "HTTP/1.1 200 OK\r\nContent-Type: text/event-stream\r\nCache-Control: no-store\r\n"
             "Connection: keep-alive\r\n\r\nretry: 1000\n\n";
    return;
  }
  Respond(c, handler_(path));
}

void HttpServer::Loop() {
  std::vector<pollfd> fds;
  while (!stop_.load()) {
    fds.clear();
    fds.push_back({listen_fd_, POLLIN, 0});
    fds.push_back({wake_[0], POLLIN, 0});
    {
      std::lock_guard<std::mutex> lock(mu_);
      for (auto& [fd, c] : conns_) {
        fds.push_back({fd, static_cast<short>(POLLIN | (c.out.empty() ? 0 : POLLOUT)), 0});
      }
    }
    if (::poll(fds.data(), fds.size(), 500) < 0 && errno != EINTR) break;
    if (fds[1].revents & POLLIN) {
      char b[64];
      while (::read(wake_[0], b, sizeof b) > 0) {
      }
    }
    if (fds[0].revents & POLLIN) {
      for (;;) {
        const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (fd < 0) break;
        std::lock_guard<std::mutex> lock(mu_);
        Conn c;
        c.fd = fd;
        c.accepted_ns = MonoNs();
        if (static_cast<int>(conns_.size()) >= max_clients_) {
          const std::string busy = "HTTP/1.1 503 Service Unavailable\r\nContent-Length: 0\r\nConnection: close\r\n\r\n";
          (void)!::send(fd, busy.data(), busy.size(), MSG_NOSIGNAL);
          ::close(fd);
          continue;
        }
        conns_.emplace(fd, std::move(c));
      }
    }
    const std::int64_t now = MonoNs();
    std::lock_guard<std::mutex> lock(mu_);
    for (std::size_t k = 2; k < fds.size(); ++k) {
      auto it = conns_.find(fds[k].fd);
      if (it == conns_.end()) continue;
      Conn& c = it->second;
      if (fds[k].revents & (POLLIN | POLLHUP | POLLERR)) {
        mu_.unlock();  // the handler may take its time; Broadcast must not wait for it
        OnReadable(c);
        mu_.lock();
      }
      if (!c.out.empty() && (fds[k].revents & POLLOUT)) {
        const ssize_t n = ::send(c.fd, c.out.data(), c.out.size(), MSG_NOSIGNAL);
        if (n > 0) c.out.erase(0, static_cast<std::size_t>(n));
        if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
          c.out.clear();
          c.close_after_write = true;
        }
      }
      if (!c.sse && !c.close_after_write && now - c.accepted_ns > kRequestTimeoutNs) c.close_after_write = true;
      if (c.close_after_write && c.out.empty()) {
        if (c.sse) --sse_count_;
        ::close(c.fd);
        conns_.erase(it);
      }
    }
  }
}

}  // namespace crewsim::apps
