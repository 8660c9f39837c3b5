// forage watch --world: a stretch of a stored world re-simulated from the epoch before it,
// checked against every stored epoch it passes, and written as one self-contained page
// (docs/watch.md, "Worlds").
#pragma once

#include <string>

namespace forage::cli {

struct WorldWatchOptions {
  std::string db = "lineage.db";
  std::string run;       // the world's run id (default: the newest world)
  std::string from, to;  // simulated seconds (default: the first minute)
  std::string out;
};

int RunWorldWatch(const WorldWatchOptions& options);

}  // namespace forage::cli
