// verify/backends/process.h — child processes: one run to completion with what it prints captured (the C++
// compiler), and one that stays up to answer requests line by line over pipes (the compiled C++ backend).
#pragma once
#include <string>
#include <vector>

namespace brdf::verify {

struct ProcessResult {
  int status = -1;     // exit status; 128 + signal when killed by a signal; -1 when it could not start
  std::string output;  // stdout and stderr together
};

ProcessResult run_process(const std::vector<std::string>& argv);

// A child whose stdin and stdout are one socket to us (stderr is inherited); file descriptors without
// FD_CLOEXEC are inherited too. The destructor closes the socket and waits for the child to exit.
class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv);  // throws std::runtime_error if it cannot start
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Writes |line| and a newline to its stdin; false once it has gone.
  bool send(const std::string& line);
  // The next line of its stdout without the newline; false at its end (the child exited or closed it).
  bool receive(std::string& line);
  // Closes the socket, waits, and returns the exit status (128 + signal when killed by one).
  int wait();

 private:
  int pid_ = -1, fd_ = -1, status_ = -1;
  std::string buffered_;
};

}  // namespace brdf::verify
