// A line chart as a figure: a titled frame, x and y axes with round ticks (linear, log or
// time), lines and bands, and a legend beside the frame so that no label covers data. What
// the histories and the world census draw.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "figure/figure.h"

namespace forage::figure {

struct ChartAxis {
  enum class Kind { kLinear, kLog, kTime };
  Kind kind = Kind::kLinear;
  std::string label;      // "generation"; a time axis adds its unit
  bool integer = false;   // ticks only at whole numbers (generations)
  bool from_zero = true;  // a linear axis starts at 0 (counts, generations)
};

struct ChartLine {
  std::string label;  // in the legend; "" leaves it out
  Colour colour;
  std::vector<std::pair<double, double>> points;
  double width = 1.6;
  bool dashed = false;
};

// The area between `lower` and `upper` over `x` (all three the same length).
struct ChartBand {
  std::string label;
  Colour colour;
  std::vector<double> x, lower, upper;
};

struct ChartSpec {
  std::string title;     // names what is drawn: the stage, run, world or organism
  std::string subtitle;  // how to read it
  ChartAxis x, y;
  std::vector<ChartBand> bands;  // drawn first, under the lines
  std::vector<ChartLine> lines;
  std::vector<std::string> notes;  // lines of text under the legend
};

// The chart at `size`. On a log axis, values at or below zero are drawn on a row of their
// own labelled 0, below a break in the axis, never at 1 or off the figure.
Figure DrawChart(const ChartSpec& spec, const FigureSize& size);

// The text size every figure of that size uses for tick labels and legends.
double BaseTextSize(const FigureSize& size);

// Up to eight colours a reader tells apart (also in grey), in order.
Colour PaletteColour(size_t i);

}  // namespace forage::figure
