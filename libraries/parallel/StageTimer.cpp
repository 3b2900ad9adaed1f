// Compiled by nvcc when the CUDA back-end is built (KERNEL_SOURCES): CUDA events.
#include "parallel/StageTimer.hpp"

#include <cstring>
#include <stdexcept>
#include <utility>

#if defined(__CUDACC__)
#include "parallel/CudaCheck.hpp"
#endif

namespace gcsph::parallel {

namespace {
constexpr std::size_t poolSize = 4096;
}

StageTimer::StageTimer(const Exec& exec, bool enabled) : exec_(exec), enabled_(enabled)
{
  if (!enabled_)
    return;
  names_.resize(poolSize);
  if (exec_.onDevice()) {
#if defined(__CUDACC__)
    events_.resize(poolSize);
    for (auto& e : events_) {
      cudaEvent_t ev{};
      GCSPH_CUDA_CHECK(cudaEventCreate(&ev));
      e = ev;
    }
#else
    throw std::logic_error("StageTimer: CUDA timer in a build without the CUDA back-end");
#endif
  } else {
    stamps_.resize(poolSize);
  }
}

StageTimer::~StageTimer() { release(); }

void StageTimer::release()
{
#if defined(__CUDACC__)
  for (void* e : events_)
    cudaEventDestroy(static_cast<cudaEvent_t>(e));
#endif
  events_.clear();
}

StageTimer::StageTimer(StageTimer&& o) noexcept { *this = std::move(o); }

StageTimer& StageTimer::operator=(StageTimer&& o) noexcept
{
  if (this != &o) {
    release();
    exec_ = o.exec_;
    enabled_ = std::exchange(o.enabled_, false);
    names_ = std::move(o.names_);
    stamps_ = std::move(o.stamps_);
    events_ = std::move(o.events_);
    used_ = std::exchange(o.used_, 0);
    stages_ = std::move(o.stages_);
  }
  return *this;
}

void StageTimer::record(const char* name)
{
  if (used_ == poolSize)
    drain();
  names_[used_] = name;
  if (exec_.onDevice()) {
#if defined(__CUDACC__)
    GCSPH_CUDA_CHECK(cudaEventRecord(static_cast<cudaEvent_t>(events_[used_])));
#endif
  } else {
    stamps_[used_] = std::chrono::steady_clock::now();
  }
  ++used_;
}

// Adds the intervals between consecutive pending marks to their stages and keeps the last
// mark as the start of the next interval.
void StageTimer::drain()
{
  if (used_ == 0)
    return;
#if defined(__CUDACC__)
  if (exec_.onDevice())
    GCSPH_CUDA_CHECK(cudaEventSynchronize(static_cast<cudaEvent_t>(events_[used_ - 1])));
#endif
  for (std::size_t k = 0; k + 1 < used_; ++k) {
    const char* name = names_[k];
    if (name == nullptr)
      continue;
    double s = 0.0;
    if (exec_.onDevice()) {
#if defined(__CUDACC__)
      float ms = 0.0f;
      GCSPH_CUDA_CHECK(cudaEventElapsedTime(&ms, static_cast<cudaEvent_t>(events_[k]),
                                            static_cast<cudaEvent_t>(events_[k + 1])));
      s = 1e-3 * ms;
#endif
    } else {
      s = std::chrono::duration<double>(stamps_[k + 1] - stamps_[k]).count();
    }
    Stage* st = nullptr;
    for (auto& x : stages_)
      if (x.name == name)
        st = &x;
    if (st == nullptr)
      st = &stages_.emplace_back(Stage{name, 0.0, 0});
    st->seconds += s;
    ++st->count;
  }
  // The last mark starts the next interval: move it (and its event/stamp) to slot 0.
  names_[0] = names_[used_ - 1];
  if (exec_.onDevice())
    std::swap(events_[0], events_[used_ - 1]);
  else
    stamps_[0] = stamps_[used_ - 1];
  used_ = 1;
}

std::vector<StageTimer::Stage> StageTimer::totals()
{
  if (enabled_)
    drain();
  return stages_;
}

}  // namespace gcsph::parallel
