// A request to stop at the next safe point, set from a signal handler (SIGINT, SIGTERM,
// SIGHUP) and read by long loops: the worker pool stops handing out evaluations and the
// evolution driver stops between generations, so a store holds whole generations only.
// Nothing that reaches a result depends on it: an interrupted generation is not stored.
#pragma once

#include <atomic>

namespace forage {

// 0 while nothing asked to stop, else the signal number (or any positive reason).
int StopRequested();
// Async-signal-safe.
void RequestStop(int reason);
// For tests: forget an earlier request.
void ClearStopRequest();

}  // namespace forage
