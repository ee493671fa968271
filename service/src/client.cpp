// The TCP client of `spaplan serve`: connect, read frames, send answers;
// on a disconnect, reconnect with a doubling backoff. The Service (all that
// was heard, the current plan) lives across connections.
#include <fmt/format.h>

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

#include "spaplan/service/service.hpp"

namespace spaplan::service {

namespace {

bool stopped(const Options& o) { return o.stop && o.stop->load(); }

// A connected socket, or -1 with `why` set. Non-blocking connect, so a
// silent host costs at most `timeout_ms`.
int connect_to(const Options& o, std::string& why, int timeout_ms = 3000) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* res = nullptr;
  const std::string port = std::to_string(o.port);
  if (const int rc = ::getaddrinfo(o.host.c_str(), port.c_str(), &hints, &res); rc != 0) {
    why = fmt::format("cannot resolve {}: {}", o.host, ::gai_strerror(rc));
    return -1;
  }
  int fd = -1;
  for (addrinfo* a = res; a; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    const int flags = ::fcntl(fd, F_GETFL, 0);
    ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
    int rc = ::connect(fd, a->ai_addr, a->ai_addrlen);
    if (rc != 0 && errno == EINPROGRESS) {
      pollfd p{fd, POLLOUT, 0};
      rc = ::poll(&p, 1, timeout_ms);
      int err = 0;
      socklen_t len = sizeof err;
      if (rc == 1 && ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &err, &len) == 0 && err == 0) {
        rc = 0;
      } else {
        errno = rc == 0 ? ETIMEDOUT : err;
        rc = -1;
      }
    }
    if (rc == 0) break;
    why = fmt::format("cannot connect to {}:{}: {}", o.host, o.port, std::strerror(errno));
    ::close(fd);
    fd = -1;
  }
  ::freeaddrinfo(res);
  return fd;
}

bool send_all(int fd, const std::string& s) {
  std::size_t at = 0;
  while (at < s.size()) {
    const ssize_t n = ::send(fd, s.data() + at, s.size() - at, MSG_NOSIGNAL);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
      pollfd p{fd, POLLOUT, 0};
      ::poll(&p, 1, 200);
      continue;
    }
    if (n <= 0) return false;
    at += static_cast<std::size_t>(n);
  }
  return true;
}

void sleep_for(const Options& o, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!stopped(o) && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

// One connection: until it ends or we are stopped. False when a send failed.
void session(Service& svc, const Options& o, int fd) {
  auto send = [&](const std::vector<std::string>& out) {
    for (const std::string& s : out) {
      if (!send_all(fd, s)) {
        svc.log(fmt::format("connection {}: sending failed: {}", svc.counters().connections, std::strerror(errno)));
        return false;
      }
    }
    return true;
  };
  if (!send(svc.connected())) return;
  char buf[65536];
  while (!stopped(o)) {
    pollfd p{fd, POLLIN, 0};
    const int rc = ::poll(&p, 1, 100);
    if (rc < 0 && errno != EINTR) break;
    if (rc <= 0) continue;
    const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
    if (n <= 0) {
      svc.log(fmt::format("connection {}: closed by the server{}", svc.counters().connections,
                          n < 0 ? fmt::format(" ({})", std::strerror(errno)) : ""));
      return;
    }
    if (!send(svc.receive_bytes(std::string_view(buf, static_cast<std::size_t>(n))))) return;
  }
}

}  // namespace

int run(Service& svc, const Options& o) {
  if (o.port <= 0 || o.port > 65535) {
    svc.log(fmt::format("port {} is not a TCP port (1 to 65535)", o.port));
    return 2;
  }
  double backoff = o.retry_min;
  int ended = 0;
  while (!stopped(o)) {
    std::string why;
    const int fd = connect_to(o, why);
    if (fd < 0) {
      svc.log(fmt::format("{}; retrying in {:g} s", why, backoff));
      sleep_for(o, backoff);
      backoff = std::min(o.retry_max, backoff * 2);
      continue;
    }
    svc.log(fmt::format("connected to {}:{}", o.host, o.port));
    backoff = o.retry_min;
    session(svc, o, fd);
    ::close(fd);
    if (o.max_connections > 0 && ++ended >= o.max_connections) break;
    if (!stopped(o)) sleep_for(o, backoff);
  }
  return 0;
}

int run(const Options& o) {
  Service svc(o);
  return run(svc, o);
}

}  // namespace spaplan::service
