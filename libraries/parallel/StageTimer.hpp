#pragma once
// StageTimer: where the time of a time step goes, per named stage, on either back-end
// (gcsphSolve -profile; issue 7). Off by default: then mark() is one branch and the timer
// touches no device state.
//
// mark(name) ends the stage in progress and starts `name`; finish() ends it. On the CPU the
// marks read a steady clock (the CPU back-end's kernels are synchronous). On CUDA each mark
// records an event on the default stream, so the time between two marks is the device time
// of the work queued between them, gaps included, without adding a synchronisation; the
// events are read (one cudaEventSynchronize) when the pool fills and at totals().
#include "parallel/Exec.hpp"

#include <chrono>
#include <string>
#include <vector>

namespace gcsph::parallel {

class StageTimer {
public:
  struct Stage {
    std::string name;
    double seconds = 0.0;
    long long count = 0;  // how many times it was entered
  };

  StageTimer() = default;
  StageTimer(const Exec& exec, bool enabled);
  ~StageTimer();
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;
  StageTimer(StageTimer&& other) noexcept;
  StageTimer& operator=(StageTimer&& other) noexcept;

  bool enabled() const { return enabled_; }
  // `name` must outlive the timer (a string literal).
  void mark(const char* name)
  {
    if (enabled_) record(name);
  }
  void finish()
  {
    if (enabled_) record(nullptr);
  }
  // Accumulated time per stage, in order of first appearance (waits for queued work).
  std::vector<Stage> totals();

  // mark(name) now, finish() when the scope ends (early returns and exceptions included).
  class Scope {
  public:
    Scope(StageTimer& timer, const char* name) : timer_(timer) { timer_.mark(name); }
    ~Scope() { timer_.finish(); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

  private:
    StageTimer& timer_;
  };

private:
  void record(const char* name);
  void drain();
  void release();

  Exec exec_{};
  bool enabled_ = false;
  // Pending marks: the stage each mark starts (nullptr: none) and its time stamp (CPU) or
  // event (CUDA, as void* to keep CUDA's headers out of host code).
  std::vector<const char*> names_;
  std::vector<std::chrono::steady_clock::time_point> stamps_;
  std::vector<void*> events_;
  std::size_t used_ = 0;
  std::vector<Stage> stages_;
};

}  // namespace gcsph::parallel
