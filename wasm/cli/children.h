// Work run in child processes, a few at a time: each job is a function whose text (one JSON
// document) reaches the parent through a pipe, with the child's exit and resource use. Used by
// `bench` (one child per sequence, for its own peak memory) and `batch` (-j N children).
// WebAssembly has no fork: there the jobs run one after the other in this process.
#pragma once
#include <cstddef>
#include <functional>
#include <string>

namespace motionseg::cli {

struct ChildOutcome {
  std::string text;       // what the job returned; empty when the child died first
  bool died = false;      // killed by a signal, or exited without writing
  int signal = 0;         // the signal, when one killed it
  double peakRssMb = 0;   // the child's peak resident memory (0 in-process)
  double cpuSeconds = 0;  // user + system time of the child (0 in-process)
};

#ifdef __EMSCRIPTEN__
constexpr bool kChildProcesses = false;
#else
constexpr bool kChildProcesses = true;
#endif

// Runs jobs 0..count-1, at most `parallel` at once, each job(i) in a child of its own; done(i,
// outcome) is called in this process as each one ends, in the order they end.
void runInChildren(std::size_t count, int parallel, const std::function<std::string(std::size_t)>& job,
                   const std::function<void(std::size_t, const ChildOutcome&)>& done);

// The number of processors this process may use (at least 1).
int availableCores();

}  // namespace motionseg::cli
