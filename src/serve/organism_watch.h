// An organism's evaluation simulated again on request and shown in the watch page's 3D viewer
// (src/viewer/), its trajectory checked against the one the store recorded: the page says
// whether it matches. Nothing is written. At most kSimulatingAtOnce pages are simulated at a
// time; a request beyond that is answered 503 at once, so that a burst of viewer requests
// cannot take every core from the pages.
#pragma once

#include <string>

#include "serve/pages.h"
#include "serve/store_reader.h"

namespace forage::serve {

inline constexpr int kSimulatingAtOnce = 2;

// ?generation=G: its evaluation in generation G (default: its latest).
Reply OrganismWatchPage(const StoreReader& reader, const std::string& id, const Query& query);

}  // namespace forage::serve
