// The figures forage draws, as figures (figure/figure.h): foraging maps and profiles, the
// fitness history of a run or of a stage's repeats, and a world's census. Each title names what
// is drawn (organism, run, stage, world); every figure command takes --size and --dpi and writes
// PNG, SVG or PDF by the file's extension.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/forage/foraging_map.h"
#include "figure/figure.h"
#include "store/world_store.h"

namespace forage::cli {

// The colour scale of a map: speeds toward the food up to `toward` m/s are red, away up to
// `away` m/s blue (both > 0); --scale MIN,MAX sets them to MAX and -MIN.
struct ColourScale {
  double away = 1, toward = 1;
  Rgb Of(double speed) const { return SpeedColour(speed, speed > 0 ? toward : away); }
};

figure::Figure MapFigure(const ForagingMap& map, const std::string& label, const ColourScale& scale,
                         const figure::FigureSize& size);
figure::Figure ProfileFigure(const ForagingProfile& profile, const std::string& label,
                             const figure::FigureSize& size);

using FitnessPoints = std::vector<std::pair<int64_t, double>>;  // (generation, fitness)

// One run: best, median and mean fitness per generation, on a log axis.
figure::Figure RunHistoryFigure(const std::string& title, const FitnessPoints& best,
                                const FitnessPoints& median, const FitnessPoints& mean,
                                const figure::FigureSize& size);
// A stage: each repeat's best fitness per generation, with the median across repeats and the
// band from the lowest to the highest repeat.
struct RepeatHistory {
  std::string label;  // "repeat 0 (run 3)"
  FitnessPoints best;
};
figure::Figure StageHistoryFigure(const std::string& title,
                                  const std::vector<RepeatHistory>& repeats,
                                  const figure::FigureSize& size);

figure::Figure CensusFigure(const std::vector<store::CensusRow>& rows, const std::string& title,
                            const figure::FigureSize& size);

// A figure file a command will write, checked before the work that draws it: its format from
// the extension (refused by name when forage cannot write it) and its --size and --dpi.
struct FigureOutput {
  std::string flag, path;
  figure::Format format = figure::Format::kPng;
  figure::FigureSize size;
};
// `defaults`: the figure's size when --size is not given.
Result<FigureOutput> CheckFigureOutput(const std::string& flag, const std::string& path,
                                       const std::string& size, const std::string& dpi,
                                       const figure::FigureSize& defaults = {});
// The default size of a map: room for the square grid and its legend.
inline constexpr figure::FigureSize kMapSize{720, 860, 96};
// Renders and writes atomically (output_file.h).
Status WriteFigure(const FigureOutput& output, const figure::Figure& figure);

}  // namespace forage::cli
