// A world's census as a figure (organisms alive, births, deaths, and with a rival each line's
// living): what the server's world page and history --world --plot both draw.
#pragma once

#include <string>

#include "figure/plots.h"
#include "store/world_store.h"

namespace forage::serve {

figure::Figure WorldCensusFigure(const store::WorldCensusView& census, const std::string& title,
                                 const figure::FigureSize& size);

}  // namespace forage::serve
