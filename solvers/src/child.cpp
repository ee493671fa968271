#include "child.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>

namespace spaplan::solvers::detail {

namespace {

bool write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// Splits the bytes read so far into whole messages: [type][u64 length][payload].
void drain(std::string& buf, const std::function<void(const Message&)>& on_message) {
  std::size_t at = 0;
  while (buf.size() - at >= 9) {
    std::uint64_t n = 0;
    std::memcpy(&n, buf.data() + at + 1, 8);
    if (buf.size() - at - 9 < n) break;
    Message m;
    m.type = static_cast<std::uint8_t>(buf[at]);
    m.bytes.assign(buf, at + 9, n);
    at += 9 + n;
    on_message(m);
  }
  buf.erase(0, at);
}

}  // namespace

void Channel::send(std::uint8_t type, std::string_view bytes) {
  char head[9];
  head[0] = static_cast<char>(type);
  const std::uint64_t n = bytes.size();
  std::memcpy(head + 1, &n, 8);
  if (!write_all(fd_, head, 9) || !write_all(fd_, bytes.data(), bytes.size())) ::_exit(3);  // the parent is gone
}

Packer& Packer::num(double v) {
  b_.append(reinterpret_cast<const char*>(&v), sizeof v);
  return *this;
}
Packer& Packer::i64(long long v) {
  b_.append(reinterpret_cast<const char*>(&v), sizeof v);
  return *this;
}
Packer& Packer::str(std::string_view s) {
  i64(static_cast<long long>(s.size()));
  b_.append(s);
  return *this;
}
Packer& Packer::nums(const std::vector<double>& v) {
  i64(static_cast<long long>(v.size()));
  if (!v.empty()) b_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  return *this;
}

void Unpacker::take(void* out, std::size_t n) {
  if (n == 0) return;  // an empty vector's data() may be null
  if (!ok_ || b_.size() - at_ < n) {
    ok_ = false;
    std::memset(out, 0, n);
    return;
  }
  std::memcpy(out, b_.data() + at_, n);
  at_ += n;
}
double Unpacker::num() {
  double v;
  take(&v, sizeof v);
  return v;
}
long long Unpacker::i64() {
  long long v;
  take(&v, sizeof v);
  return v;
}
std::string Unpacker::str() {
  const long long n = i64();
  if (!ok_ || n < 0 || static_cast<std::size_t>(n) > b_.size() - at_) {
    ok_ = false;
    return {};
  }
  std::string s(b_.substr(at_, static_cast<std::size_t>(n)));
  at_ += static_cast<std::size_t>(n);
  return s;
}
std::vector<double> Unpacker::nums() {
  const long long n = i64();
  if (!ok_ || n < 0 || static_cast<std::size_t>(n) > (b_.size() - at_) / sizeof(double)) {
    ok_ = false;
    return {};
  }
  std::vector<double> v(static_cast<std::size_t>(n));
  take(v.data(), v.size() * sizeof(double));
  return v;
}

ChildRun run_in_child(const std::function<void(Channel&)>& work,
                      const std::function<void(const Message&)>& on_message, Clock::time_point hard_deadline,
                      const std::function<bool()>& stop_requested, Clock::duration grace) {
  ChildRun run;
  // A stop flag in memory that both processes see (no signal: the child's
  // handlers are the caller's, whatever they are).
  void* shared = ::mmap(nullptr, sizeof(int), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) {
    run.error = std::string("mmap: ") + std::strerror(errno);
    return run;
  }
  volatile int* stop_flag = static_cast<volatile int*>(shared);
  *stop_flag = 0;
  struct Unmap {
    void* p;
    ~Unmap() { ::munmap(p, sizeof(int)); }
  } unmap{shared};
  int fds[2];
  if (::pipe(fds) != 0) {
    run.error = std::string("pipe: ") + std::strerror(errno);
    return run;
  }
  // Whatever sits in the buffers would otherwise be written twice.
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    run.error = std::string("fork: ") + std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return run;
  }
  if (pid == 0) {
    ::close(fds[0]);
    ::signal(SIGPIPE, SIG_IGN);
    Channel ch(fds[1], stop_flag);
    int code = 0;
    try {
      work(ch);
    } catch (...) {
      code = 2;
    }
    ::close(fds[1]);
    ::_exit(code);  // no destructors or atexit handlers of the parent's state
  }
  run.started = true;
  ::close(fds[1]);
  std::string buf;
  char chunk[1 << 16];
  Clock::time_point end = hard_deadline;
  bool open = true;
  while (open) {
    if (!run.stop_seen && stop_requested && stop_requested()) {
      run.stop_seen = true;
      *stop_flag = 1;
      end = std::min(end, Clock::now() + grace);
    }
    const auto now = Clock::now();
    if (now >= end) {
      ::kill(pid, SIGKILL);
      run.killed = true;
      break;
    }
    const auto wait = std::chrono::duration_cast<std::chrono::milliseconds>(end - now).count() + 1;
    pollfd pf{fds[0], POLLIN, 0};
    const int r = ::poll(&pf, 1, static_cast<int>(std::min<long long>(wait, 20)));
    if (r < 0 && errno != EINTR) break;
    if (r <= 0) continue;
    const ssize_t n = ::read(fds[0], chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      open = false;
      break;
    }
    buf.append(chunk, static_cast<std::size_t>(n));
    drain(buf, on_message);
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  run.exited = !run.killed && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (WIFSIGNALED(status)) run.signal = WTERMSIG(status);
  return run;
}

}  // namespace spaplan::solvers::detail
