#include "dancepro/train/process_launcher.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "dancepro/io/error.hpp"

namespace dancepro::train {
namespace {

std::string how_it_ended(int status) {
  if (WIFSIGNALED(status)) return std::string("was killed by signal ") + std::to_string(WTERMSIG(status)) + " (" +
                                  strsignal(WTERMSIG(status)) + ")";
  return "exited with status " + std::to_string(WEXITSTATUS(status));
}

// Stops the ranks still running: SIGTERM, and SIGKILL to those that are not gone within 5 s
// (a rank inside a collective may not get to its signal handler).
void stop_ranks(std::vector<pid_t>& running) {
  for (const pid_t pid : running) kill(pid, SIGTERM);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!running.empty()) {
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      if (waitpid(*it, &status, WNOHANG) == *it) it = running.erase(it);
      else ++it;
    }
    if (running.empty()) break;
    if (std::chrono::steady_clock::now() > deadline) {
      for (const pid_t pid : running) kill(pid, SIGKILL);
      for (const pid_t pid : running) waitpid(pid, nullptr, 0);
      running.clear();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

std::vector<std::string> arguments_without_nproc(int argc, char** argv) {
  std::vector<std::string> out;
  for (int i = 0; i < argc; ++i) {
    const std::string arg = argv[i];
    if (i > 0 && arg == "--nproc") {
      ++i;
      continue;
    }
    if (i > 0 && arg.rfind("--nproc=", 0) == 0) continue;
    out.push_back(arg);
  }
  return out;
}

int free_local_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw Error(std::string("--nproc: cannot open a socket: ") + std::strerror(errno));
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  socklen_t length = sizeof address;
  const bool ok = bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
                  getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0;
  close(fd);
  if (!ok) throw Error(std::string("--nproc: cannot find a free port on 127.0.0.1: ") + std::strerror(errno));
  return ntohs(address.sin_port);
}

int launch_local_ranks(int nproc, const std::vector<std::string>& arguments, int stopped_status) {
  if (nproc < 1) throw Error("--nproc: must be at least 1, got " + std::to_string(nproc));
  const char* given_port = std::getenv("MASTER_PORT");
  const std::string port = given_port != nullptr && *given_port != '\0' ? given_port : std::to_string(free_local_port());
  std::vector<char*> child_argv;
  for (const auto& a : arguments) child_argv.push_back(const_cast<char*>(a.c_str()));
  child_argv.push_back(nullptr);

  std::fflush(nullptr);  // the children inherit the stdio buffers
  std::vector<pid_t> running, ranks;
  for (int r = 0; r < nproc; ++r) {
    const pid_t pid = fork();
    if (pid < 0) {
      stop_ranks(running);
      throw Error(std::string("--nproc: cannot start rank ") + std::to_string(r) + ": " + std::strerror(errno));
    }
    if (pid == 0) {
      setenv("RANK", std::to_string(r).c_str(), 1);
      setenv("LOCAL_RANK", std::to_string(r).c_str(), 1);
      setenv("WORLD_SIZE", std::to_string(nproc).c_str(), 1);
      setenv("LOCAL_WORLD_SIZE", std::to_string(nproc).c_str(), 1);
      setenv("MASTER_ADDR", "127.0.0.1", 1);
      setenv("MASTER_PORT", port.c_str(), 1);
      execv("/proc/self/exe", child_argv.data());
      std::fprintf(stderr, "error: --nproc: cannot run %s: %s\n", arguments.front().c_str(), std::strerror(errno));
      _exit(127);
    }
    running.push_back(pid);
    ranks.push_back(pid);
  }

  bool all_stopped = true;
  while (!running.empty()) {
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      break;
    }
    std::erase(running, pid);
    const bool finished = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    const bool stopped = WIFEXITED(status) && WEXITSTATUS(status) == stopped_status;
    all_stopped = all_stopped && stopped;
    if (finished || stopped) continue;
    int rank = 0;
    while (ranks[static_cast<std::size_t>(rank)] != pid) ++rank;
    const std::size_t others = running.size();
    stop_ranks(running);
    std::fprintf(stderr, "error: rank %d of %d (pid %d) %s: stopped the other %zu rank%s\n", rank, nproc,
                 static_cast<int>(pid), how_it_ended(status).c_str(), others, others == 1 ? "" : "s");
    return 2;
  }
  return all_stopped ? stopped_status : 0;
}

}  // namespace dancepro::train
