#include "figure/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/util/number_format.h"
#include "figure/axis_ticks.h"
#include "figure/chart.h"

namespace forage::figure {

namespace {

constexpr Colour kInk{25, 25, 25};
constexpr Colour kMuted{90, 90, 90};
constexpr Colour kWhite{255, 255, 255};

Colour Of(Rgb c) {
  return Colour{c.r, c.g, c.b};
}

std::string Fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

void Text(Figure& f, double x, double y, std::string text, double size,
          Anchor anchor = Anchor::kStart, Colour colour = kInk, bool bold = false,
          double rotation = 0) {
  f.Add(TextMark{x, y, std::move(text), size, anchor, colour, bold, rotation, ""});
}

// The title and the line under it; returns where the drawing below them may start.
double Heading(Figure& f, double b, const std::string& title, const std::string& subtitle) {
  const double title_size = b * 1.3;
  Text(f, b, b * 1.2 + title_size * 0.8, title, title_size, Anchor::kStart, kInk, true);
  if (!subtitle.empty())
    Text(f, b, b * 1.2 + title_size + b * 1.1, subtitle, b * 0.9, Anchor::kStart, kMuted);
  return b * 1.2 + title_size + (subtitle.empty() ? 0 : b * 1.5) + b;
}

ChartLine Line(std::string label, Colour colour, const FitnessPoints& points, double width = 1.6,
               bool dashed = false) {
  ChartLine line{std::move(label), colour, {}, width, dashed};
  for (const auto& [g, v] : points) line.points.push_back({static_cast<double>(g), v});
  return line;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace

Figure MapFigure(const ForagingMap& map, const std::string& label, const ColourScale& scale,
                 const FigureSize& size) {
  Figure f;
  f.width = size.width;
  f.height = size.height;
  const double b = BaseTextSize(size), tick = b * 0.9;
  const uint32_t n = map.settings.resolution;
  const std::string title =
      label + ": " + (map.settings.conditional ? "conditional foraging map" : "foraging map");
  std::string subtitle = std::to_string(n) + " x " + std::to_string(n) + " grid, " +
                         std::to_string(map.cells.size()) + " cells (none within " +
                         FormatDouble(map.settings.min_distance) + " m), timer " +
                         FormatDouble(map.settings.timer) + " s";
  if (map.settings.ablation)
    subtitle += ", food sensors ablated (" + std::string(Name(*map.settings.ablation)) + ")";
  const double top = Heading(f, b, title, subtitle);
  const double w = map.settings.half_width;
  const double spacing = 2 * w / static_cast<double>(n - 1);
  const std::vector<Tick> ticks = LinearTicks(-w, w, 5);
  double tick_width = 0;
  for (const Tick& t : ticks) tick_width = std::max(tick_width, TextWidth(t.label, tick));
  const double left = b * 1.8 + tick_width + b * 0.6;
  const double legend = b * 7.5;
  const double side = std::max(50.0, std::min(size.width - left - b * 1.5,
                                              size.height - top - tick * 1.6 - b * 1.8 - legend));
  const double x0 = left, y0 = top;
  // Metres to figure units: the grid spans its cells' edges, half a spacing beyond the centres.
  const double extent = 2 * w + spacing;
  auto px = [&](double x) { return x0 + (x + w + spacing / 2) / extent * side; };
  auto py = [&](double y) { return y0 + side - (y + w + spacing / 2) / extent * side; };
  const double cell = side / n;
  f.Add(RectMark{x0, y0, side, side, Colour{205, 205, 205}});
  for (const MapCell& m : map.cells) {
    const double cx = px(m.position[0]), cy = py(m.position[1]);
    f.Add(RectMark{cx - cell / 2, cy - cell / 2, cell, cell,
                   Of(m.missed_first ? kMissedColour : scale.Of(m.speed))});
    if (m.missed_first)
      f.Add(LineMark{{{cx - cell / 2, cy - cell / 2}, {cx + cell / 2, cy + cell / 2}},
                     Colour{200, 230, 200},
                     std::max(0.5, cell / 16)});
  }
  for (const MapCell& m : map.cells) {
    if (m.absorbed)
      f.Add(CircleMark{px(m.position[0]), py(m.position[1]), std::max(1.2, cell * 0.16), kWhite,
                       Colour{0, 0, 0}, std::max(0.4, cell / 40)});
  }
  // The organism at the origin, heading +x; nothing is mapped within the minimum distance,
  // so the marker hides no cell.
  const double ox = px(0), oy = py(0),
               arrow = std::min(cell * 1.4, map.settings.min_distance / extent * side * 0.8);
  f.Add(LineMark{{{ox, oy}, {ox + arrow, oy}}, kInk, std::max(1.0, b / 6)});
  f.Add(LineMark{{{ox + arrow - b * 0.5, oy - b * 0.35},
                  {ox + arrow, oy},
                  {ox + arrow - b * 0.5, oy + b * 0.35}},
                 kInk,
                 std::max(1.0, b / 6)});
  f.Add(CircleMark{ox, oy, b * 0.35, kWhite, kInk, 1});
  if (map.settings.conditional) {
    const Vec2& first = *map.settings.conditional;
    const double fx = std::clamp(px(first[0]), x0, x0 + side),
                 fy = std::clamp(py(first[1]), y0, y0 + side);
    f.Add(CircleMark{fx, fy, b * 0.55, std::nullopt, kWhite, b / 5});
    f.Add(CircleMark{fx, fy, b * 0.55, std::nullopt, Colour{0, 0, 0}, b / 10});
  }
  // Axes in metres.
  f.Add(LineMark{{{x0, y0 + side}, {x0 + side, y0 + side}}, kInk, 1});
  f.Add(LineMark{{{x0, y0}, {x0, y0 + side}}, kInk, 1});
  for (const Tick& t : ticks) {
    f.Add(LineMark{{{px(t.value), y0 + side}, {px(t.value), y0 + side + b * 0.35}}, kInk, 1});
    Text(f, px(t.value), y0 + side + b * 0.45 + tick, t.label, tick, Anchor::kMiddle);
    f.Add(LineMark{{{x0 - b * 0.35, py(t.value)}, {x0, py(t.value)}}, kInk, 1});
    Text(f, x0 - b * 0.5, py(t.value) + tick * 0.35, t.label, tick, Anchor::kEnd);
  }
  const double below = y0 + side + b * 0.45 + tick;
  Text(f, x0 + side / 2, below + b * 1.5, "x (m)", b, Anchor::kMiddle);
  Text(f, b * 1.2, y0 + side / 2, "y (m)", b, Anchor::kMiddle, kInk, false, 90);
  // Legend under the map: the colour bar, then what each symbol means.
  const double ly = below + b * 2.6, lw = std::min(side, size.width - x0 - b) * 0.6;
  const int steps = 96;
  for (int i = 0; i < steps; ++i) {
    const double u = 2.0 * (i + 0.5) / steps - 1.0;
    f.Add(RectMark{x0 + lw * i / steps, ly, lw / steps + 0.3, b * 0.9,
                   Of(scale.Of(u < 0 ? u * scale.away : u * scale.toward))});
  }
  Text(f, x0, ly + b * 2, "-" + Fixed(scale.away, 2) + " (away)", tick);
  Text(f, x0 + lw / 2, ly + b * 2, "0", tick, Anchor::kMiddle);
  Text(f, x0 + lw, ly + b * 2, "+" + Fixed(scale.toward, 2) + " m/s (toward)", tick, Anchor::kEnd);
  Text(f, x0 + lw + b, ly + b * 0.8, "mean approach speed", tick);
  double kx = x0;
  const double ky = ly + b * 3.6;
  f.Add(CircleMark{kx + b * 0.4, ky - b * 0.3, b * 0.3, kWhite, Colour{0, 0, 0}, 1});
  Text(f, kx + b, ky, "food reached", tick);
  kx += b * 1.6 + TextWidth("food reached", tick);
  f.Add(CircleMark{kx + b * 0.4, ky - b * 0.3, b * 0.3, kWhite, kInk, 1});
  f.Add(LineMark{{{kx + b * 0.4, ky - b * 0.3}, {kx + b * 1.3, ky - b * 0.3}}, kInk, 1});
  Text(f, kx + b * 1.6, ky, "start, heading +x", tick);
  kx += b * 2.4 + TextWidth("start, heading +x", tick);
  if (map.settings.conditional) {
    f.Add(CircleMark{kx + b * 0.4, ky - b * 0.3, b * 0.35, std::nullopt, Colour{0, 0, 0}, 1.5});
    const std::string first = "first food at (" + FormatDouble((*map.settings.conditional)[0]) +
                              ", " + FormatDouble((*map.settings.conditional)[1]) + ") m";
    Text(f, kx + b, ky, first, tick);
    kx += b * 1.6 + TextWidth(first, tick);
    f.Add(RectMark{kx, ky - b * 0.7, b * 0.8, b * 0.8, Of(kMissedColour)});
    Text(f, kx + b, ky, "first food missed", tick);
  }
  return f;
}

Figure ProfileFigure(const ForagingProfile& p, const std::string& label, const FigureSize& size) {
  Figure f;
  f.width = size.width;
  f.height = size.height;
  const double b = BaseTextSize(size), tick = b * 0.9;
  const double top =
      Heading(f, b, label + ": foraging profile",
              std::to_string(p.settings.trials) + " trials of " + std::to_string(p.settings.foods) +
                  " random food sources, timer " + FormatDouble(p.settings.timer) + " s" +
                  (p.settings.ablation
                       ? ", food sensors ablated (" + std::string(Name(*p.settings.ablation)) + ")"
                       : ""));
  const std::vector<Tick> ticks = LinearTicks(0, 100, 5);
  const double left = b * 1.8 + TextWidth("100", tick) + b * 0.6;
  const double bottom = b * 6.5;
  const double x0 = left, x1 = size.width - b * 1.5, y1 = top + b, y0 = size.height - bottom;
  const size_t k_count = p.success.size();
  const double slot = (x1 - x0) / static_cast<double>(std::max<size_t>(k_count, 1));
  auto py = [&](double percent) { return y0 - percent / 100 * (y0 - y1); };
  for (const Tick& t : ticks) {
    f.Add(LineMark{{{x0, py(t.value)}, {x1, py(t.value)}}, Colour{225, 225, 225}, 0.8});
    f.Add(LineMark{{{x0 - b * 0.35, py(t.value)}, {x0, py(t.value)}}, kInk, 1});
    Text(f, x0 - b * 0.5, py(t.value) + tick * 0.35, t.label, tick, Anchor::kEnd);
  }
  for (size_t k = 0; k < k_count; ++k) {
    const double x = x0 + slot * static_cast<double>(k);
    const double percent = 100 * p.success[k];
    f.Add(RectMark{x + slot * 0.15, py(percent), slot * 0.7, y0 - py(percent), Colour{213, 94, 0}});
    // The value sits above its bar, inside the frame: the frame's top is 100 % plus a margin.
    Text(f, x + slot / 2, py(percent) - b * 0.3, Fixed(percent, 1), tick * 0.9, Anchor::kMiddle);
    Text(f, x + slot / 2, y0 + b * 0.45 + tick, std::to_string(k + 1), tick, Anchor::kMiddle);
    const bool defined = k == 0 || p.success[k - 1] > 0;
    if (defined)
      Text(f, x + slot / 2, y0 + b * 2.6, Fixed(p.ratio[k], 2), tick * 0.9, Anchor::kMiddle,
           kMuted);
  }
  f.Add(LineMark{{{x0, y1 - b}, {x0, y0}}, kInk, 1});
  f.Add(LineMark{{{x0, y0}, {x1, y0}}, kInk, 1});
  Text(f, x0 - b * 0.5, y0 + b * 2.6, "ratio", tick * 0.9, Anchor::kEnd, kMuted);
  Text(f, (x0 + x1) / 2, y0 + b * 4.1, "k, food sources reached", b, Anchor::kMiddle);
  Text(f, x0, y0 + b * 5.6,
       "bars: trials that reached at least k food sources; ratio: success(k) / success(k-1), "
       "absent where no trial reached k-1",
       tick * 0.9, Anchor::kStart, kMuted);
  Text(f, b * 1.2, (y0 + y1) / 2, "success (% of trials)", b, Anchor::kMiddle, kInk, false, 90);
  return f;
}

Figure RunHistoryFigure(const std::string& title, const FitnessPoints& best,
                        const FitnessPoints& median, const FitnessPoints& mean,
                        const FigureSize& size) {
  ChartSpec spec;
  spec.title = title;
  spec.subtitle = "fitness per generation, log scale";
  spec.x = ChartAxis{ChartAxis::Kind::kLinear, "generation", true, true};
  spec.y = ChartAxis{ChartAxis::Kind::kLog, "fitness", false, false};
  spec.lines = {Line("best", PaletteColour(0), best, 2.2),
                Line("median", PaletteColour(1), median, 1.6),
                Line("mean", Colour{110, 110, 110}, mean, 1.4, true)};
  return DrawChart(spec, size);
}

Figure DescentFigure(const std::string& title, const FitnessPoints& descent,
                     const FitnessPoints& run_best, const FitnessPoints& run_median,
                     const FigureSize& size) {
  ChartSpec spec;
  spec.title = title;
  spec.subtitle = "best fitness of each ancestor by its birth generation, log scale";
  spec.x = ChartAxis{ChartAxis::Kind::kLinear, "generation", true, true};
  spec.y = ChartAxis{ChartAxis::Kind::kLog, "fitness", false, false};
  spec.lines = {Line("run best", Colour{150, 150, 150}, run_best, 1.2),
                Line("run median", Colour{150, 150, 150}, run_median, 1.2, true),
                Line("its line of descent", PaletteColour(0), descent, 2.2)};
  return DrawChart(spec, size);
}

Figure StageHistoryFigure(const std::string& title, const std::vector<RepeatHistory>& repeats,
                          const FigureSize& size) {
  ChartSpec spec;
  spec.title = title;
  spec.subtitle = "best fitness per generation of each repeat, log scale";
  spec.x = ChartAxis{ChartAxis::Kind::kLinear, "generation", true, true};
  spec.y = ChartAxis{ChartAxis::Kind::kLog, "best fitness", false, false};
  const bool labelled = repeats.size() <= 8;
  for (size_t i = 0; i < repeats.size(); ++i) {
    spec.lines.push_back(Line(labelled ? repeats[i].label : "",
                              labelled ? PaletteColour(i) : Colour{150, 150, 150}, repeats[i].best,
                              1.1));
  }
  if (repeats.size() >= 2) {
    // Across repeats, per generation every repeat reached.
    size_t generations = SIZE_MAX;
    for (const RepeatHistory& r : repeats) generations = std::min(generations, r.best.size());
    ChartBand band{"lowest to highest repeat", Colour{0, 114, 178}, {}, {}, {}};
    FitnessPoints median;
    for (size_t g = 0; g < generations; ++g) {
      std::vector<double> values;
      for (const RepeatHistory& r : repeats) values.push_back(r.best[g].second);
      band.x.push_back(static_cast<double>(repeats[0].best[g].first));
      band.lower.push_back(*std::min_element(values.begin(), values.end()));
      band.upper.push_back(*std::max_element(values.begin(), values.end()));
      median.push_back({repeats[0].best[g].first, Median(values)});
    }
    spec.bands.push_back(std::move(band));
    spec.lines.push_back(
        Line("median of " + std::to_string(repeats.size()) + " repeats", kInk, median, 2.4));
  }
  if (!labelled)
    spec.notes.push_back(std::to_string(repeats.size()) + " repeats, one grey line each");
  return DrawChart(spec, size);
}

Figure CensusFigure(const std::vector<CensusPoint>& rows, const std::string& title,
                    const FigureSize& size, const std::array<std::string, 2>* line_names) {
  ChartSpec spec;
  spec.title = title;
  spec.subtitle = "organisms alive, and births and deaths per census";
  spec.x = ChartAxis{ChartAxis::Kind::kTime, "simulated time", false, true};
  spec.y = ChartAxis{ChartAxis::Kind::kLinear, "organisms", true, true};
  ChartLine population{"population", PaletteColour(1), {}, 2.2, false};
  ChartLine births{"births", PaletteColour(2), {}, 1.4, false};
  ChartLine deaths{"deaths", PaletteColour(0), {}, 1.4, true};
  for (const CensusPoint& r : rows) {
    population.points.push_back({r.seconds, static_cast<double>(r.population)});
    births.points.push_back({r.seconds, static_cast<double>(r.births)});
    deaths.points.push_back({r.seconds, static_cast<double>(r.deaths)});
  }
  spec.lines = {population, births, deaths};
  if (line_names != nullptr) {
    spec.subtitle = "organisms alive in all and in each founding group's line; births and deaths";
    for (int line = 0; line < 2; ++line) {
      ChartLine l{(*line_names)[line], PaletteColour(3 + line), {}, 1.8, false};
      for (const CensusPoint& r : rows)
        l.points.push_back({r.seconds, static_cast<double>(r.lines[line])});
      spec.lines.push_back(std::move(l));
    }
  }
  return DrawChart(spec, size);
}

}  // namespace forage::figure
