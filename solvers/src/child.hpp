// Running a solve in a child process, so that a hard deadline holds even
// when the solver has stretches that poll no stop (Cbc's last LP set-ups
// after a stop, docs/reliability.md "Time limits at size"). The child
// streams what it finds as it finds it; when it must be killed the parent
// still has the last incumbent and the last proven bound.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace spaplan::solvers::detail {

using Clock = std::chrono::steady_clock;

// Byte messages from the child to the parent: a type and a payload.
struct Message {
  std::uint8_t type = 0;
  std::string bytes;
};

// The child's end of the pipe. send() blocks until the parent has the
// message (the pipe's buffer); if the parent is gone the child exits.
class Channel {
 public:
  Channel(int fd, const volatile int* stop) : fd_(fd), stop_(stop) {}
  void send(std::uint8_t type, std::string_view bytes);
  // The parent asks the child to stop (its stop request turned true).
  bool stop_asked() const { return *stop_ != 0; }

 private:
  int fd_;
  const volatile int* stop_;  // in memory shared with the parent
};

// Little helpers to pack a payload and read it back in the same order.
class Packer {
 public:
  Packer& num(double v);
  Packer& i64(long long v);
  Packer& str(std::string_view s);
  Packer& nums(const std::vector<double>& v);
  const std::string& bytes() const { return b_; }

 private:
  std::string b_;
};

class Unpacker {
 public:
  explicit Unpacker(std::string_view b) : b_(b) {}
  double num();
  long long i64();
  std::string str();
  std::vector<double> nums();
  bool ok() const { return ok_; }

 private:
  void take(void* out, std::size_t n);
  std::string_view b_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

struct ChildRun {
  bool started = false;  // fork worked (false: `error` says why; nothing ran)
  std::string error;
  bool exited = false;   // the child ended by itself with status 0
  bool killed = false;   // the parent killed it (deadline or stop)
  bool stop_seen = false;  // stop_requested() said true while it ran
  int signal = 0;        // the signal that ended it, if any
};

// Runs work(channel) in a forked child and hands every message to
// on_message as it arrives. When stop_requested() turns true the child is
// told so (Channel::stop_asked) and given `grace` to finish; at
// `hard_deadline` (or the end of that grace) it is killed. Returns once the
// child is gone.
ChildRun run_in_child(const std::function<void(Channel&)>& work,
                      const std::function<void(const Message&)>& on_message, Clock::time_point hard_deadline,
                      const std::function<bool()>& stop_requested, Clock::duration grace);

}  // namespace spaplan::solvers::detail
