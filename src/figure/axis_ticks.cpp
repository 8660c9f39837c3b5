#include "figure/axis_ticks.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace forage::figure {

namespace {

// 10^k as the nearest double, which decimal parsing gives exactly on every CPU (repeated
// multiplication drifts: 0.1^6 is not the double nearest 1e-6).
double Power10(int k) {
  return std::strtod(("1e" + std::to_string(k)).c_str(), nullptr);
}

// The largest k with 10^k <= v (v > 0).
int DecadeOf(double v) {
  int k = 0;
  while (k > -320 && Power10(k) > v) --k;
  while (k < 308 && Power10(k + 1) <= v) ++k;
  return k;
}

// The step of 1, 2 or 5 x 10^k that divides `span` into the number of parts nearest `target`
// (the larger step on a tie), with the decimals its multiples need.
double NiceStep(double span, int target, int* decimals) {
  const int k = DecadeOf(span / target);
  double best = 0, best_miss = 0;
  for (int e = k - 1; e <= k + 1; ++e) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double step = m * Power10(e);
      const double miss = std::fabs(span / step - target);
      if (best == 0 || miss <= best_miss) {
        best = step;
        best_miss = miss;
        *decimals = e < 0 ? -e : 0;
      }
    }
  }
  return best;
}

std::string Fixed(double v, int decimals) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  std::string s = buffer;
  if (s == "-0" || s.rfind("-0.", 0) == 0) {
    bool zero = true;
    for (char c : s) zero &= c == '-' || c == '0' || c == '.';
    if (zero) s = s.substr(1);
  }
  return s;
}

}  // namespace

std::vector<Tick> LinearTicks(double lo, double hi, int target) {
  std::vector<Tick> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) {
    ticks.push_back({lo, Fixed(lo, 0), ""});
    return ticks;
  }
  int decimals = 0;
  const double step = NiceStep(hi - lo, target, &decimals);
  const double first = std::ceil(lo / step - 1e-9);
  const double last = std::floor(hi / step + 1e-9);
  for (double i = first; i <= last; ++i) ticks.push_back({i * step, Fixed(i * step, decimals), ""});
  return ticks;
}

std::pair<double, double> RoundedRange(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo, lo + 1};
  int decimals = 0;
  const double step = NiceStep(hi - lo, target, &decimals);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step};
}

std::vector<Tick> LogTicks(double lo, double hi) {
  std::vector<std::pair<int, double>> decades;
  for (int k = DecadeOf(lo); decades.empty() || (decades.back().second < hi && k <= 308); ++k)
    decades.push_back({k, Power10(k)});
  if (decades.size() < 2)
    decades.push_back({decades.back().first + 1, Power10(decades.back().first + 1)});
  const size_t every = decades.size() > 24 ? 5 : decades.size() > 10 ? 2 : 1;
  const bool plain = decades.front().first >= -3 && decades.back().first <= 4;
  std::vector<Tick> ticks;
  for (size_t i = 0; i < decades.size(); i += every) {
    const auto [k, value] = decades[i];
    if (plain)
      ticks.push_back({value, Fixed(value, k < 0 ? -k : 0), ""});
    else
      ticks.push_back({value, "10", std::to_string(k)});
  }
  return ticks;
}

TimeTicks TimeAxis(double seconds, int target) {
  TimeTicks t;
  double unit = 1;
  t.unit = "s";
  if (seconds > 3 * 3600) {
    unit = 3600;
    t.unit = "h";
  } else if (seconds > 180) {
    unit = 60;
    t.unit = "min";
  }
  const double span = seconds / unit;
  double step = 1;
  for (double m : {1.0, 2.0, 5.0, 10.0, 15.0, 20.0, 30.0, 60.0, 120.0, 300.0, 600.0}) {
    step = m;
    if (span / m <= target) break;
  }
  if (span < 1) {
    int decimals = 0;
    step = NiceStep(span, target, &decimals);
    for (double i = 0; i * step <= span + 1e-9; ++i)
      t.ticks.push_back({i * step * unit, Fixed(i * step, decimals), ""});
    return t;
  }
  for (double i = 0; i * step <= span + 1e-9; ++i)
    t.ticks.push_back({i * step * unit, Fixed(i * step, 0), ""});
  return t;
}

}  // namespace forage::figure
