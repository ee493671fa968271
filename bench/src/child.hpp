// Forking a child with a pipe back to the parent, as bench's isolated
// solves and its external commands both do.
#pragma once

#include <fmt/format.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include <unistd.h>

namespace spaplan::bench::detail {

// A pipe, then fork(): returns the child's pid in the parent, 0 in the
// child (fds[1] is the child's end, fds[0] the parent's), or -1 with
// *error saying why (nothing is left open). Buffered output is flushed
// first, so the child never writes the parent's again.
inline pid_t fork_with_pipe(int fds[2], std::string* error) {
  if (::pipe(fds) != 0) {
    *error = fmt::format("cannot create a pipe: {}", std::strerror(errno));
    return -1;
  }
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    *error = fmt::format("cannot fork: {}", std::strerror(errno));
    ::close(fds[0]);
    ::close(fds[1]);
  }
  return pid;
}

}  // namespace spaplan::bench::detail
