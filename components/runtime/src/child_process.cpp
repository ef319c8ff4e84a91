#include "mvip/runtime/child_process.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace mvip::runtime {
namespace {

// The environment of the child: the parent's, with spec.env replacing or adding.
std::vector<std::string> child_environment(const ChildSpec& spec) {
  std::vector<std::string> out;
  for (char** e = environ; *e != nullptr; ++e) {
    const std::string entry(*e);
    const auto key = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const auto& [k, v] : spec.env) replaced |= (k == key);
    if (!replaced) out.push_back(entry);
  }
  for (const auto& [k, v] : spec.env) out.push_back(k + "=" + v);
  return out;
}

std::vector<char*> pointers(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// Between fork and exec only async-signal-safe calls: everything the child
// needs was prepared by the parent.
[[noreturn]] void exec_child(pid_t parent, int log_fd, char** argv, char** envp) {
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(127);  // the parent died before prctl
  ::setpgid(0, 0);
  if (log_fd >= 0) {
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
  }
  // The parent's DDS sockets are not all close-on-exec: a child holding a
  // copy of a bound unicast port steals datagrams meant for the parent and
  // makes discovery flaky. Nothing but stdio crosses the exec.
  ::close_range(3, ~0U, 0);
  ::execve(argv[0], argv, envp);
  ::_exit(127);
}

}  // namespace

ChildProcess::ChildProcess(ChildSpec spec) : spec_(std::move(spec)) {
  if (spec_.argv.empty()) throw std::runtime_error("ChildProcess: empty argv");
  const std::string& exe = spec_.argv.front();
  if (::access(exe.c_str(), X_OK) != 0) throw std::runtime_error(exe + ": not an executable file");
  int log_fd = -1;
  if (!spec_.log_path.empty()) {
    log_fd = ::open(spec_.log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log_fd < 0) throw std::runtime_error(exe + ": cannot open log " + spec_.log_path + ": " + std::strerror(errno));
  }
  auto args = spec_.argv;
  auto env = child_environment(spec_);
  auto argv = pointers(args);
  auto envp = pointers(env);
  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ == 0) exec_child(parent, log_fd, argv.data(), envp.data());
  const int fork_errno = errno;
  if (log_fd >= 0) ::close(log_fd);
  if (pid_ < 0) throw std::runtime_error(exe + ": fork failed: " + std::strerror(fork_errno));
  ::setpgid(pid_, pid_);  // also from the parent: no race with send_signal
}

ChildProcess::~ChildProcess() {
  if (pid_ > 0 && !status_) stop();
}

void ChildProcess::reap(bool block) {
  if (status_ || pid_ <= 0) return;
  int raw = 0;
  const pid_t r = ::waitpid(pid_, &raw, block ? 0 : WNOHANG);
  if (r != pid_) return;
  status_ = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

bool ChildProcess::running() {
  reap(false);
  return !status_;
}

std::optional<int> ChildProcess::exit_status() {
  reap(false);
  return status_;
}

void ChildProcess::send_signal(int signal) {
  if (running()) ::kill(-pid_, signal);
}

std::optional<int> ChildProcess::wait_for_exit(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (running() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return status_;
}

int ChildProcess::stop(std::chrono::milliseconds grace) {
  send_signal(SIGTERM);
  if (!wait_for_exit(grace)) {
    send_signal(SIGKILL);
    reap(true);
  }
  return *status_;
}

std::string find_executable(const std::string& build_dir, const std::string& name) {
  namespace fs = std::filesystem;
  if (fs::exists(fs::path(build_dir) / name)) return (fs::path(build_dir) / name).string();
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(build_dir, ec); it != fs::recursive_directory_iterator(); ++it) {
    if (it.depth() > 3) it.disable_recursion_pending();
    if (it->is_regular_file() && it->path().filename() == name) return it->path().string();
  }
  throw std::runtime_error("executable " + name + " not found under " + build_dir);
}

}  // namespace mvip::runtime
