// A figure file a command writes (map --out, profile --out, history --plot): checked before
// the work that draws it (its format from the extension, refused by name when forage cannot
// write it; --size and --dpi), then rendered and written atomically.
#pragma once

#include <string>

#include "figure/figure.h"

namespace forage::cli {

struct FigureOutput {
  std::string flag, path;
  figure::Format format = figure::Format::kPng;
  figure::FigureSize size;
};
// `defaults`: the figure's size when --size is not given.
Result<FigureOutput> CheckFigureOutput(const std::string& flag, const std::string& path,
                                       const std::string& size, const std::string& dpi,
                                       const figure::FigureSize& defaults = {});
Status WriteFigure(const FigureOutput& output, const figure::Figure& figure);

}  // namespace forage::cli
