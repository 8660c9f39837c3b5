#include "cli/interrupts.h"

#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "cli/arguments.h"
#include "engine/util/stop_request.h"

namespace forage::cli {
namespace {

void OnSignal(int signal_number) {
  if (StopRequested() != 0) {  // the second time: stop now
    ::signal(signal_number, SIG_DFL);
    ::raise(signal_number);
    return;
  }
  RequestStop(signal_number);
  static const char note[] =
      "\nforage: stopping at the next safe point (once more to stop at once)\n";
  const ssize_t ignored = ::write(STDERR_FILENO, note, sizeof note - 1);
  (void)ignored;
}

}  // namespace

void StopSafelyOnSignals() {
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (int s : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(s, &action, nullptr);
}

int FailOrStopped(const Status& status, const std::string& resume_command) {
  if (status.code() != Status::Code::kInterrupted) return Fail(status);
  const int signal_number = StopRequested() > 0 ? StopRequested() : SIGINT;
  std::fprintf(stderr,
               "forage: interrupted by %s (%s); the store keeps everything committed "
               "before it.\nforage: continue with: %s\n",
               sigabbrev_np(signal_number) != nullptr
                   ? (std::string("SIG") + sigabbrev_np(signal_number)).c_str()
                   : "a signal",
               status.message().c_str(), resume_command.c_str());
  return 128 + signal_number;
}

}  // namespace forage::cli
