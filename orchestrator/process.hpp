// Child processes of the orchestrator. Each solver runs in its own process group with its
// stdout and stderr going to a log file in the run directory, and is killed by the kernel if the
// orchestrator dies (PR_SET_PDEATHSIG), so no child outlives the orchestrator.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace dfb::orchestrator {

class Child {
 public:
  // Starts `argv` (argv[0] is an executable path) with its output appended to `log_path`.
  // Throws std::runtime_error if the program cannot be started.
  Child(std::string role, std::vector<std::string> argv, std::string log_path);
  ~Child();  // kills the child if it still runs
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  const std::string& role() const { return role_; }
  pid_t pid() const { return pid_; }
  const std::vector<std::string>& argv() const { return argv_; }
  const std::string& log_path() const { return log_path_; }

  // Non-blocking: true if the child has exited (collecting its status).
  bool exited();
  // "exited with status 3", "killed by signal 9 (SIGKILL)", "still running".
  std::string status_text() const;
  bool clean_exit() const;  // exited with status 0
  // Waits up to `seconds` for the child to exit; then SIGTERM, then SIGKILL. Always reaps it.
  void stop(double seconds);
  // The last `lines` lines of its log.
  std::string log_tail(std::size_t lines = 15) const;

 private:
  std::string role_;
  std::vector<std::string> argv_;
  std::string log_path_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

// Resolves a command's program: a bare name is looked up beside the orchestrator's executable,
// then on PATH; a relative path is taken relative to `base_dir` (the scene's folder).
std::string resolve_program(const std::string& program, const std::string& base_dir);

}  // namespace dfb::orchestrator
