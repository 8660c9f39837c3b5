// Measuring an organism from its page, for a server started with --allow-compute: its foraging
// map or steering assay under the settings `forage map ID` and `forage assay ID` use when given
// no options, found in the store when it holds one, else computed and stored exactly as those
// commands store it (src/run/measurements.h), so that either finds what the other made. One
// measurement runs at a time; a second request while one runs is answered 503.
#pragma once

#include <string>

#include "serve/pages.h"

namespace forage::serve {

// `kind`: "map" or "assay". `threads`: simulations run at once (0: every core).
Reply MeasureFromPage(const std::string& db, const std::string& organism, const std::string& kind,
                      unsigned threads);

}  // namespace forage::serve
