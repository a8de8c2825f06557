#include "orchestrator/process.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <deque>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace dfb::orchestrator {
namespace fs = std::filesystem;

Child::Child(std::string role, std::vector<std::string> argv, std::string log_path)
    : role_(std::move(role)), argv_(std::move(argv)), log_path_(std::move(log_path)) {
  int log_fd = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0600);
  if (log_fd < 0)
    throw std::runtime_error(fmt::format("cannot open {}: {}", log_path_, std::strerror(errno)));
  // A pipe that the child closes on a successful exec tells a failed exec from a started one.
  int status_pipe[2];
  if (::pipe2(status_pipe, O_CLOEXEC) != 0) throw std::runtime_error("pipe2 failed");
  std::vector<char*> args;
  for (auto& a : argv_) args.push_back(a.data());
  args.push_back(nullptr);
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error(fmt::format("fork failed: {}", std::strerror(errno)));
  if (pid_ == 0) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);  // the orchestrator died before prctl
    ::setpgid(0, 0);  // Ctrl-C reaches the orchestrator only; it shuts the solvers down in order
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, STDIN_FILENO);
    ::execv(args[0], args.data());
    int err = errno;
    (void)!::write(status_pipe[1], &err, sizeof err);
    ::_exit(127);
  }
  ::close(log_fd);
  ::close(status_pipe[1]);
  int err = 0;
  ssize_t n = ::read(status_pipe[0], &err, sizeof err);
  ::close(status_pipe[0]);
  if (n == sizeof err) {
    int st = 0;
    ::waitpid(pid_, &st, 0);
    pid_ = -1;
    throw std::runtime_error(
        fmt::format("cannot start '{}' for role {}: {}", argv_[0], role_, std::strerror(err)));
  }
}

Child::~Child() {
  if (pid_ > 0 && !status_) stop(0);
}

bool Child::exited() {
  if (status_) return true;
  int st = 0;
  pid_t r = ::waitpid(pid_, &st, WNOHANG);
  if (r == pid_) status_ = st;
  return status_.has_value();
}

bool Child::clean_exit() const {
  return status_ && WIFEXITED(*status_) && WEXITSTATUS(*status_) == 0;
}

std::string Child::status_text() const {
  if (!status_) return "still running";
  if (WIFEXITED(*status_)) return fmt::format("exited with status {}", WEXITSTATUS(*status_));
  if (WIFSIGNALED(*status_)) {
    int sig = WTERMSIG(*status_);
    const char* abbrev = sigabbrev_np(sig);
    return fmt::format("killed by signal {} (SIG{})", sig, abbrev ? abbrev : "?");
  }
  return "stopped";
}

void Child::stop(double seconds) {
  using namespace std::chrono;
  auto wait_for = [this](double s) {
    auto until = steady_clock::now() + duration<double>(s);
    while (!exited() && steady_clock::now() < until) std::this_thread::sleep_for(milliseconds(10));
    return exited();
  };
  if (wait_for(seconds)) return;
  ::kill(pid_, SIGCONT);  // a stopped (SIGSTOP) child cannot act on SIGTERM
  ::kill(pid_, SIGTERM);
  if (wait_for(2.0)) return;
  ::kill(pid_, SIGKILL);
  int st = 0;
  ::waitpid(pid_, &st, 0);
  status_ = st;
}

std::string Child::log_tail(std::size_t lines) const {
  std::ifstream in(log_path_);
  std::deque<std::string> tail;
  for (std::string line; std::getline(in, line);) {
    tail.push_back(line);
    if (tail.size() > lines) tail.pop_front();
  }
  std::string out;
  for (const auto& l : tail) out += "    | " + l + "\n";
  return out.empty() ? "    | (nothing)\n" : out;
}

std::string resolve_program(const std::string& program, const std::string& base_dir) {
  if (program.find('/') != std::string::npos) {
    fs::path p = fs::path(program).is_absolute() ? fs::path(program) : fs::path(base_dir) / program;
    return fs::absolute(p).lexically_normal().string();
  }
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    fs::path candidate = self.parent_path() / program;  // every program is built into bin/
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    fs::path candidate = fs::path(dirs.substr(start, end - start)) / program;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return program;  // not found: starting it fails with a clear message
}

}  // namespace dfb::orchestrator
