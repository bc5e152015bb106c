// verify/backends/process.cpp — posix_spawn with a pipe for the child's output, or a socket for a child that stays.
#include "verify/backends/process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <initializer_list>
#include <stdexcept>
#include <utility>

extern char** environ;

namespace brdf::verify {
namespace {
// posix_spawnp of |argv| with each (from, to) of |dups| dup2'ed into place (dup2 clears FD_CLOEXEC on
// the copies, so descriptors made close-on-exec reach the child only there); posix_spawnp's result.
int spawn(const std::vector<std::string>& argv, std::initializer_list<std::pair<int, int>> dups, pid_t& pid) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  for (auto [from, to] : dups) posix_spawn_file_actions_adddup2(&actions, from, to);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc;
}
// Waits for |pid|: its exit status, or 128 + the signal that killed it.
int exit_status(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}
}  // namespace

ProcessResult run_process(const std::vector<std::string>& argv) {
  ProcessResult r;
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) return r;
  pid_t pid;
  const int rc = spawn(argv, {{fds[1], 1}, {fds[1], 2}}, pid);
  close(fds[1]);
  if (rc != 0) {
    close(fds[0]);
    r.output = "cannot start " + argv[0];
    return r;
  }
  char buf[4096];
  ssize_t n;
  while ((n = read(fds[0], buf, sizeof buf)) > 0) r.output.append(buf, static_cast<size_t>(n));
  close(fds[0]);
  r.status = exit_status(pid);
  return r;
}

ChildProcess::ChildProcess(const std::vector<std::string>& argv) {
  // One socket pair carries both directions: unlike a pipe, a write to a child that has gone fails
  // (MSG_NOSIGNAL) instead of killing us with SIGPIPE.
  int sv[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
    throw std::runtime_error("cannot create a socket pair for " + argv[0]);
  pid_t pid;
  const int rc = spawn(argv, {{sv[1], 0}, {sv[1], 1}}, pid);
  close(sv[1]);
  if (rc != 0) {
    close(sv[0]);
    throw std::runtime_error("cannot start " + argv[0]);
  }
  pid_ = pid, fd_ = sv[0];
}

ChildProcess::~ChildProcess() { wait(); }

bool ChildProcess::send(const std::string& line) {
  if (fd_ < 0) return false;
  const std::string text = line + "\n";
  for (size_t at = 0; at < text.size();) {
    const ssize_t n = ::send(fd_, text.data() + at, text.size() - at, MSG_NOSIGNAL);
    if (n <= 0) return false;
    at += static_cast<size_t>(n);
  }
  return true;
}

bool ChildProcess::receive(std::string& line) {
  for (;;) {
    if (const size_t nl = buffered_.find('\n'); nl != std::string::npos) {
      line = buffered_.substr(0, nl);
      buffered_.erase(0, nl + 1);
      return true;
    }
    char buf[256];
    const ssize_t n = fd_ < 0 ? 0 : read(fd_, buf, sizeof buf);
    if (n <= 0) return false;
    buffered_.append(buf, static_cast<size_t>(n));
  }
}

int ChildProcess::wait() {
  if (pid_ < 0) return status_;
  close(fd_);  // the child reads the end of its input
  fd_ = -1;
  status_ = exit_status(pid_);
  pid_ = -1;
  return status_;
}

}  // namespace brdf::verify
