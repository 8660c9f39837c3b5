// The figures forage draws (the commands' files, the server's pages): foraging maps and
// profiles, the fitness history of a run or of a stage's repeats, and a world's census. Each
// title names what is drawn (organism, run, stage, world).
#pragma once

#include <array>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/forage/foraging_map.h"
#include "figure/figure.h"

namespace forage::figure {

// The colour scale of a map: speeds toward the food up to `toward` m/s are red, away up to
// `away` m/s blue (both > 0); --scale MIN,MAX sets them to MAX and -MIN.
struct ColourScale {
  double away = 1, toward = 1;
  Rgb Of(double speed) const { return SpeedColour(speed, speed > 0 ? toward : away); }
};

Figure MapFigure(const ForagingMap& map, const std::string& label, const ColourScale& scale,
                 const FigureSize& size);
Figure ProfileFigure(const ForagingProfile& profile, const std::string& label,
                     const FigureSize& size);

using FitnessPoints = std::vector<std::pair<int64_t, double>>;  // (generation, fitness)

// One run: best, median and mean fitness per generation, on a log axis.
Figure RunHistoryFigure(const std::string& title, const FitnessPoints& best,
                        const FitnessPoints& median, const FitnessPoints& mean,
                        const FigureSize& size);
// An organism's history: the best fitness of each of its ancestors in its run, by the
// generation it was born in, ending at the organism, over the run's best and median per
// generation, on a log axis.
Figure DescentFigure(const std::string& title, const FitnessPoints& descent,
                     const FitnessPoints& run_best, const FitnessPoints& run_median,
                     const FigureSize& size);
// A stage: each repeat's best fitness per generation, with the median across repeats and the
// band from the lowest to the highest repeat.
struct RepeatHistory {
  std::string label;  // "repeat 0 (run 3)"
  FitnessPoints best;
};
Figure StageHistoryFigure(const std::string& title, const std::vector<RepeatHistory>& repeats,
                          const FigureSize& size);

// One census of a world: simulated seconds, organisms alive, births and deaths since the last.
// In a world with a rival, `lines` holds the organisms alive of each founding group's line.
struct CensusPoint {
  double seconds = 0;
  uint64_t population = 0, births = 0, deaths = 0;
  std::array<uint64_t, 2> lines{};
};
// With `line_names` (the two founding groups), a line for each group's organisms alive too.
Figure CensusFigure(const std::vector<CensusPoint>& census, const std::string& title,
                    const FigureSize& size, const std::array<std::string, 2>* line_names = nullptr);

// The default size of a map: room for the square grid and its legend.
inline constexpr FigureSize kMapSize{720, 860, 96};

}  // namespace forage::figure
