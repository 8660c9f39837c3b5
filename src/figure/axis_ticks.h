// Where an axis puts its ticks and what it writes at them: round numbers (1, 2 or 5 x 10^k) on
// linear axes, whole decades on log axes with one style of label for the whole axis, and
// seconds, minutes or hours on time axes.
#pragma once

#include <string>
#include <vector>

namespace forage::figure {

struct Tick {
  double value = 0;
  std::string label;        // "0.5", "10", or the base of a power
  std::string superscript;  // the exponent, when the label is a power of ten ("10" with "6")
};

// Ticks at multiples of a step of 1, 2 or 5 x 10^k from the first at or above `lo` to the last
// at or below `hi`, about `target` of them (never more than 2 * target); every label written
// with the decimals the step needs and no more. `lo` < `hi`.
std::vector<Tick> LinearTicks(double lo, double hi, int target = 6);

// The round interval [lo', hi'] around [lo, hi] that LinearTicks' step ends on (an axis starts
// and ends on a tick).
std::pair<double, double> RoundedRange(double lo, double hi, int target = 6);

// Every decade 10^k from the one at or below `lo` to the one at or above `hi` (0 < lo <= hi),
// thinned to every second or fifth decade when there are many. Labels are plain numbers
// ("0.01", "1", "1000") when every tick lies in [0.001, 10000], else all powers ("10" and "6").
std::vector<Tick> LogTicks(double lo, double hi);

// A time axis over [0, seconds]: ticks at 1, 2, 5, 10, 15, 20 or 30 of a unit, the unit seconds
// up to 3 minutes, minutes up to 3 hours, else hours; the labels in that unit.
struct TimeTicks {
  std::vector<Tick> ticks;  // values in seconds
  std::string unit;         // "s", "min" or "h"
};
TimeTicks TimeAxis(double seconds, int target = 6);

}  // namespace forage::figure
