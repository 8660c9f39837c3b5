#include "engine/util/stop_request.h"

namespace forage {
namespace {

std::atomic<int> stop_reason{0};
static_assert(std::atomic<int>::is_always_lock_free,
              "a signal handler may only touch lock-free atomics");

}  // namespace

int StopRequested() {
  return stop_reason.load(std::memory_order_relaxed);
}
void RequestStop(int reason) {
  stop_reason.store(reason, std::memory_order_relaxed);
}
void ClearStopRequest() {
  stop_reason.store(0, std::memory_order_relaxed);
}

}  // namespace forage
