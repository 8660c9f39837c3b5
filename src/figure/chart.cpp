#include "figure/chart.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "engine/math/det_math.h"
#include "figure/axis_ticks.h"

namespace forage::figure {

namespace {

constexpr Colour kInk{25, 25, 25};
constexpr Colour kGrid{225, 225, 225};
constexpr Colour kMuted{90, 90, 90};

// Where values land on one axis: the range drawn and, for a log axis, the row for zero.
struct Scale {
  ChartAxis::Kind kind = ChartAxis::Kind::kLinear;
  double lo = 0, hi = 1;    // the range drawn (for a log axis: decades)
  bool zero_row = false;    // a log axis with values <= 0
  double from = 0, to = 1;  // pixels of lo and hi
  double zero_at = 0;       // pixel of the zero row
  std::vector<Tick> ticks;
  std::string unit;  // of a time axis

  double At(double v) const {
    if (kind == ChartAxis::Kind::kLog) {
      if (!(v > 0)) return zero_at;
      // det:: rather than libm: the same data draws the same figure on every CPU.
      const double l0 = det::Log10(lo), l1 = det::Log10(hi);
      return from + (det::Log10(v) - l0) / (l1 - l0) * (to - from);
    }
    return from + (v - lo) / (hi - lo) * (to - from);
  }
};

Scale MakeScale(const ChartAxis& axis, const std::vector<double>& values) {
  Scale s;
  s.kind = axis.kind;
  double lo = INFINITY, hi = -INFINITY, positive_lo = INFINITY, positive_hi = 0;
  bool any = false, nonpositive = false;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    any = true;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    if (v > 0) {
      positive_lo = std::min(positive_lo, v);
      positive_hi = std::max(positive_hi, v);
    } else {
      nonpositive = true;
    }
  }
  if (!any) lo = 0, hi = 1;
  if (axis.kind == ChartAxis::Kind::kLog) {
    if (positive_hi > 0) {
      s.ticks = LogTicks(positive_lo, positive_hi);
      s.lo = s.ticks.front().value;
      s.hi = s.ticks.back().value;
      s.zero_row = nonpositive;
      return s;
    }
    s.kind = ChartAxis::Kind::kLinear;  // nothing above zero: a log axis would show nothing
  }
  if (axis.kind == ChartAxis::Kind::kTime) {
    const TimeTicks t = TimeAxis(std::max(hi, 1e-9));
    s.ticks = t.ticks;
    s.unit = t.unit;
    s.lo = 0;
    s.hi = std::max(hi, t.ticks.back().value);
    return s;
  }
  if (axis.from_zero) lo = std::min(lo, 0.0);
  if (!(hi > lo)) hi = lo + 1;
  if (axis.integer && hi - lo <= 6) {
    for (double v = std::ceil(lo); v <= hi; ++v)
      s.ticks.push_back({v, std::to_string(static_cast<long long>(v)), ""});
    s.lo = lo;
    s.hi = hi;
    return s;
  }
  std::tie(s.lo, s.hi) = RoundedRange(lo, hi);
  s.ticks = LinearTicks(s.lo, s.hi);
  return s;
}

void Text(Figure& f, double x, double y, std::string text, double size, Anchor anchor,
          Colour colour = kInk, bool bold = false, double rotation = 0, std::string sup = "") {
  f.Add(TextMark{x, y, std::move(text), size, anchor, colour, bold, rotation, std::move(sup)});
}

double TickWidth(const Tick& t, double size) {
  return TextWidth(t.label, size) + TextWidth(t.superscript, size * 0.7);
}

}  // namespace

double BaseTextSize(const FigureSize& size) {
  return std::clamp(std::min(size.width, size.height * 1.6) / 64, 10.0, 40.0);
}

Colour PaletteColour(size_t i) {
  // Okabe and Ito's colours, readable by the colour-blind.
  static const Colour colours[] = {{213, 94, 0},    {0, 114, 178},  {0, 158, 115}, {230, 159, 0},
                                   {204, 121, 167}, {86, 180, 233}, {120, 80, 40}, {60, 60, 60}};
  return colours[i % 8];
}

Figure DrawChart(const ChartSpec& spec, const FigureSize& size) {
  Figure f;
  f.width = size.width;
  f.height = size.height;
  const double b = BaseTextSize(size);
  const double title_size = b * 1.3, tick_size = b * 0.9;

  std::vector<double> xs, ys;
  for (const ChartLine& l : spec.lines) {
    for (const auto& [x, y] : l.points) {
      xs.push_back(x);
      ys.push_back(y);
    }
  }
  for (const ChartBand& band : spec.bands) {
    xs.insert(xs.end(), band.x.begin(), band.x.end());
    ys.insert(ys.end(), band.lower.begin(), band.lower.end());
    ys.insert(ys.end(), band.upper.begin(), band.upper.end());
  }
  Scale sx = MakeScale(spec.x, xs), sy = MakeScale(spec.y, ys);

  // The frame: room for the title above, tick labels and axis labels left and below, the
  // legend to the right.
  double legend_width = sy.zero_row ? TextWidth("0: the row below the break", b * 0.85) : 0.0;
  for (const ChartLine& l : spec.lines)
    if (!l.label.empty()) legend_width = std::max(legend_width, TextWidth(l.label, b) + 2.6 * b);
  for (const ChartBand& band : spec.bands)
    if (!band.label.empty())
      legend_width = std::max(legend_width, TextWidth(band.label, b) + 2.6 * b);
  for (const std::string& note : spec.notes)
    legend_width = std::max(legend_width, TextWidth(note, b * 0.85));
  legend_width = std::min(legend_width, size.width * 0.35);
  double tick_width = 0;
  for (const Tick& t : sy.ticks) tick_width = std::max(tick_width, TickWidth(t, tick_size));
  if (sy.zero_row) tick_width = std::max(tick_width, TextWidth("0", tick_size));
  const double top = b * 1.2 + title_size + (spec.subtitle.empty() ? 0 : b * 1.5) + b;
  const double left = b * 1.6 + tick_width + b * 0.8;
  const double bottom = tick_size * 1.4 + b * 2.2;
  const double right = legend_width > 0 ? legend_width + b * 1.5 : b * 1.2;
  const double zero_gap = sy.zero_row ? b * 1.8 : 0;
  const double x0 = left, x1 = size.width - right;
  const double y1 = top, y0 = size.height - bottom - zero_gap;
  sx.from = x0;
  sx.to = x1;
  sy.from = y0;
  sy.to = y1;
  sy.zero_at = y0 + zero_gap * 0.7;

  Text(f, b, b * 1.2 + title_size * 0.8, spec.title, title_size, Anchor::kStart, kInk, true);
  if (!spec.subtitle.empty())
    Text(f, b, b * 1.2 + title_size + b * 1.1, spec.subtitle, b * 0.9, Anchor::kStart, kMuted);

  // Grid and ticks.
  for (const Tick& t : sy.ticks) {
    const double y = sy.At(t.value);
    f.Add(LineMark{{{x0, y}, {x1, y}}, kGrid, 0.8});
    f.Add(LineMark{{{x0 - b * 0.35, y}, {x0, y}}, kInk, 1});
    Text(f, x0 - b * 0.5, y + tick_size * 0.35, t.label, tick_size, Anchor::kEnd, kInk, false, 0,
         t.superscript);
  }
  if (sy.zero_row) {
    const double y = sy.zero_at;
    f.Add(LineMark{{{x0 - b * 0.35, y}, {x0, y}}, kInk, 1});
    Text(f, x0 - b * 0.5, y + tick_size * 0.35, "0", tick_size, Anchor::kEnd);
    // The axis breaks between the lowest decade and zero.
    const double mid = (y0 + y) / 2 - zero_gap * 0.15;
    for (double d : {-b * 0.2, b * 0.2})
      f.Add(LineMark{
          {{x0 - b * 0.4, mid + d + b * 0.15}, {x0 + b * 0.4, mid + d - b * 0.15}}, kInk, 1});
  }
  for (const Tick& t : sx.ticks) {
    const double x = sx.At(t.value);
    f.Add(LineMark{{{x, y1}, {x, y0}}, kGrid, 0.8});
    const double axis_y = sy.zero_row ? sy.zero_at : y0;
    f.Add(LineMark{{{x, axis_y}, {x, axis_y + b * 0.35}}, kInk, 1});
    Text(f, x, axis_y + b * 0.45 + tick_size, t.label, tick_size, Anchor::kMiddle);
  }
  const double axis_bottom = sy.zero_row ? sy.zero_at : y0;
  f.Add(LineMark{{{x0, y1}, {x0, axis_bottom}}, kInk, 1});
  f.Add(LineMark{{{x0, axis_bottom}, {x1, axis_bottom}}, kInk, 1});
  const std::string x_label = sx.unit.empty() ? spec.x.label : spec.x.label + " (" + sx.unit + ")";
  Text(f, (x0 + x1) / 2, size.height - b * 0.8, x_label, b, Anchor::kMiddle);
  Text(f, b * 1.2, (y0 + y1) / 2, spec.y.label, b, Anchor::kMiddle, kInk, false, 90);

  // Data: bands, then lines.
  for (const ChartBand& band : spec.bands) {
    AreaMark area{{}, band.colour, 0.22};
    for (size_t i = 0; i < band.x.size(); ++i)
      area.points.push_back({sx.At(band.x[i]), sy.At(band.upper[i])});
    for (size_t i = band.x.size(); i-- > 0;)
      area.points.push_back({sx.At(band.x[i]), sy.At(band.lower[i])});
    f.Add(std::move(area));
  }
  for (const ChartLine& l : spec.lines) {
    LineMark line{{}, l.colour, l.width * b / 12, l.dashed};
    for (const auto& [x, y] : l.points) line.points.push_back({sx.At(x), sy.At(y)});
    if (line.points.size() == 1) {
      f.Add(CircleMark{line.points[0].first, line.points[0].second, l.width * b / 8, l.colour,
                       std::nullopt, 1});
    } else {
      f.Add(std::move(line));
    }
  }

  // Legend, beside the frame.
  double ly = y1 + b * 0.4;
  const double lx = x1 + b * 1.2;
  for (const ChartBand& band : spec.bands) {
    if (band.label.empty()) continue;
    f.Add(AreaMark{{{lx, ly - b * 0.55},
                    {lx + b * 1.8, ly - b * 0.55},
                    {lx + b * 1.8, ly + b * 0.15},
                    {lx, ly + b * 0.15}},
                   band.colour,
                   0.22});
    Text(f, lx + b * 2.3, ly + b * 0.1, band.label, b, Anchor::kStart);
    ly += b * 1.5;
  }
  for (const ChartLine& l : spec.lines) {
    if (l.label.empty()) continue;
    f.Add(LineMark{
        {{lx, ly - b * 0.2}, {lx + b * 1.8, ly - b * 0.2}}, l.colour, l.width * b / 12, l.dashed});
    Text(f, lx + b * 2.3, ly + b * 0.1, l.label, b, Anchor::kStart);
    ly += b * 1.5;
  }
  ly += b * 0.4;
  std::vector<std::string> notes = spec.notes;
  if (sy.zero_row) notes.push_back("0: the row below the break");
  for (const std::string& note : notes) {
    Text(f, lx, ly, note, b * 0.85, Anchor::kStart, kMuted);
    ly += b * 1.25;
  }
  return f;
}

}  // namespace forage::figure
