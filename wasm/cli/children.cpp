#include "children.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <thread>
#include <vector>

#ifndef __EMSCRIPTEN__
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

namespace motionseg::cli {

int availableCores() {
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? int(cores) : 1;
}

#ifdef __EMSCRIPTEN__

void runInChildren(std::size_t count, int, const std::function<std::string(std::size_t)>& job,
                   const std::function<void(std::size_t, const ChildOutcome&)>& done) {
  for (std::size_t i = 0; i < count; ++i) {
    ChildOutcome outcome;
    outcome.text = job(i);
    done(i, outcome);
  }
}

#else

namespace {

struct Running {
  std::size_t job;
  pid_t pid;
  int fd;  // the read end of the child's pipe
  std::string text;
};

void writeAll(int fd, const std::string& text) {
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = write(fd, text.data() + written, text.size() - written);
    if (n <= 0) return;
    written += std::size_t(n);
  }
}

Running start(std::size_t job, const std::function<std::string(std::size_t)>& work) {
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error("pipe failed");
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    close(fds[0]);
    writeAll(fds[1], work(job));
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  return {job, pid, fds[0], {}};
}

ChildOutcome finish(Running& child) {
  close(child.fd);
  int status = 0;
  struct rusage usage {};
  wait4(child.pid, &status, 0, &usage);
  ChildOutcome outcome;
  outcome.died = !WIFEXITED(status) || child.text.empty();
  outcome.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  outcome.text = std::move(child.text);
  outcome.peakRssMb = double(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
  outcome.cpuSeconds = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                       1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
  return outcome;
}

}  // namespace

void runInChildren(std::size_t count, int parallel, const std::function<std::string(std::size_t)>& job,
                   const std::function<void(std::size_t, const ChildOutcome&)>& done) {
  std::vector<Running> running;
  std::size_t next = 0;
  while (next < count || !running.empty()) {
    while (next < count && int(running.size()) < std::max(1, parallel)) running.push_back(start(next++, job));
    // Read whatever is ready: a child blocks once its pipe is full, so it is drained as it writes.
    std::vector<pollfd> fds;
    for (const Running& child : running) fds.push_back({child.fd, POLLIN, 0});
    if (poll(fds.data(), nfds_t(fds.size()), -1) < 0) continue;  // EINTR: poll again
    for (std::size_t i = running.size(); i-- > 0;) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buffer[65536];
      const ssize_t n = read(running[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        running[i].text.append(buffer, std::size_t(n));
        continue;
      }
      Running child = std::move(running[i]);
      running.erase(running.begin() + std::ptrdiff_t(i));
      done(child.job, finish(child));
    }
  }
}

#endif

}  // namespace motionseg::cli
