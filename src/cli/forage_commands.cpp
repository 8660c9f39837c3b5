#include "cli/forage_commands.h"

#include <signal.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <variant>

#include "cli/arguments.h"
#include "cli/file_input.h"
#include "cli/interrupts.h"
#include "cli/organism_target.h"
#include "cli/output_file.h"
#include "cli/png_canvas.h"
#include "cli/progress_line.h"
#include "cli/table_output.h"
#include "engine/evolve/experiment_config.h"
#include "engine/forage/foraging_map.h"
#include "engine/forage/knockout.h"
#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/limits.h"
#include "engine/math/det_math.h"
#include "engine/util/number_format.h"
#include "engine/util/stop_request.h"
#include "engine/util/text_checks.h"
#include "run/measurements.h"
#include "run/plugin_loader.h"
#include "store/foraging_store.h"
#include "store/lineage_store.h"

namespace forage::cli {
namespace {

constexpr const char* kTargetHelp =
    "Organism id in --db, best (the store's best organism), or a genome file";

struct ForageOptions {
  std::string target;  // an organism id in --db, or a genome file
  std::string db = "lineage.db";
  std::string resolution = "11";
  std::string timer = "60";
  std::string threads = "0";
  std::string out;
  std::string conditional;
  std::string scale;
  std::string data;  // CSV of the plotted numbers
  std::string foods = "10";
  std::string trials = "100";
  std::string seed = "1";
  std::string ablation;  // map, profile: empty (intact); knockout: the default mode
  std::string seeds = "1-5";
  std::string directions = "8";
  bool json = false;
};

// What the command measures (run::Subject): organism N of the store (its experiment's physics
// and description; the store kept open, and owned here, to store what is computed), or a
// genome file (the built-in physics and description).
struct TargetGenome : run::Subject {
  std::unique_ptr<store::LineageStore> owned_store;
};

// What a target is knocked out and assayed under: a stored organism, its experiment's own
// protocol (timer, distance, noise, sensors; an engine-4 experiment's as it ran); a genome file,
// the built-in one.
Result<EvaluationSpec> TargetProtocol(const TargetGenome& target) {
  if (!target.organism) return EvaluationSpec{};
  Result<ExperimentConfig> config =
      target.store->StoredExperimentConfig(target.organism->experiment_id);
  if (!config.ok()) return config.status();
  return config->evaluation;
}

// The colour scale of a map: speeds toward the food up to `toward` m/s are red, away up to
// `away` m/s blue (both > 0); --scale MIN,MAX sets them to MAX and -MIN.
struct ColourScale {
  double away = 1, toward = 1;
  Rgb Of(double speed) const { return SpeedColour(speed, speed > 0 ? toward : away); }
};

Result<TargetGenome> Target(const ForageOptions& o) {
  TargetGenome t;
  if (std::optional<OrganismId> id = OrganismId::IfId(o.target)) {
    Result<std::unique_ptr<store::LineageStore>> s =
        store::LineageStore::Open(o.db, store::LineageStore::Mode::kAppend);
    if (!s.ok()) return s.status();
    if (Result<int64_t> experiment = (*s)->ExperimentOf(*id); experiment.ok()) {
      if (Status st = run::RequirePlugins(**s, *experiment); !st.ok()) return st;
    }
    Result<store::OrganismContext> organism = (*s)->Organism(*id);
    if (!organism.ok()) return organism.status();
    t.genome = organism->genome;
    t.physics = organism->physics;
    t.description = organism->description;
    t.label = "organism " + o.target;
    t.organism = std::move(organism).value();
    t.owned_store = std::move(s).value();
    t.store = t.owned_store.get();  // the store itself does not move with `t`
    return t;
  }
  Result<std::string> bytes = ReadInputFile(o.target, limits::kMaxGenomeFileBytes);
  if (!bytes.ok()) return bytes.status();
  Result<Genome> g = DecodeAny(*bytes, o.target);
  if (!g.ok()) return g.status();
  t.label = "genome " + ContentHash(*g).substr(0, 12);
  t.genome = std::move(g).value();
  return t;
}

// --out and --data must not reach the store or the genome file the target was read from.
Status CheckOut(const ForageOptions& o) {
  if (o.out.empty() && o.data.empty()) return Status::Ok();
  OutputGuard guard;
  if (std::optional<int64_t> id = ParseInt64(o.target); id && *id > 0) {
    guard.ProtectStore(o.db);
  } else {
    guard.ProtectInput(o.target);
  }
  if (!o.out.empty()) {
    if (Status s = guard.Check("--out", o.out); !s.ok()) return s;
    if (Status s = Canvas::CheckFormat("--out", o.out); !s.ok()) return s;
  }
  if (o.data.empty()) return Status::Ok();
  if (!o.out.empty()) guard.ProtectInput(o.out);  // the two outputs must differ too
  return guard.Check("--data", o.data);
}

// --scale V (the same both ways) or MIN,MAX (MIN < 0 < MAX), in m/s.
Result<std::optional<ColourScale>> ParseScale(const std::string& text) {
  if (text.empty()) return std::optional<ColourScale>();
  const size_t comma = text.find(',');
  if (comma == std::string::npos) {
    std::optional<double> v = ParseFiniteDouble(text);
    if (!v || !(*v > 0))
      return Status::InvalidInput("--scale: '" + text + "' is not a speed > 0 in m/s, nor MIN,MAX");
    return std::optional<ColourScale>(ColourScale{*v, *v});
  }
  std::optional<double> lo = ParseFiniteDouble(text.substr(0, comma));
  std::optional<double> hi = ParseFiniteDouble(text.substr(comma + 1));
  if (!lo || !hi || !(*lo < 0) || !(*hi > 0)) {
    return Status::InvalidInput(
        "--scale: '" + text + "' is not MIN,MAX in m/s with MIN < 0 < MAX (for example -0.5,0.5)");
  }
  return std::optional<ColourScale>(ColourScale{-*lo, *hi});
}

ProgressCallback Progress(const char* what) {
  return ProgressLine(what, "simulations");
}

// What a measurement's hooks say: its progress, and at once when it goes on from kept work.
run::MeasurementHooks HooksFor(const char* what, const std::string& db) {
  return {Progress(what), [what, db](size_t resumed) {
            std::fprintf(stderr,
                         "%s: going on from an interrupted run: %zu simulation(s) kept in %s\n",
                         what, resumed, EscapeControl(db).c_str());
          }};
}

// After a measurement: kept results that belonged to another job are said; an interruption
// says what was kept and how to go on (exit 128 + N); a failure is reported. nullopt when the
// measurement is there to show.
std::optional<int> AfterMeasuring(const char* what, const Status& outcome,
                                  const run::MeasurementReport& r, const std::string& db) {
  if (r.discarded > 0)
    std::fprintf(stderr,
                 "%s: %zu kept simulation(s) did not match their job (other settings or another "
                 "forage) and were simulated again\n",
                 what, r.discarded);
  if (outcome.code() != Status::Code::kInterrupted) {
    if (outcome.ok()) return std::nullopt;
    return Fail(outcome);
  }
  const int signal_number = StopRequested() > 0 ? StopRequested() : SIGINT;
  const std::string by = sigabbrev_np(signal_number) != nullptr
                             ? std::string("SIG") + sigabbrev_np(signal_number)
                             : std::string("a signal");
  if (!r.keep_failed.empty()) {
    std::fprintf(stderr,
                 "forage: %s interrupted by %s, and its finished simulations could not be "
                 "kept: %s\n",
                 what, by.c_str(), r.keep_failed.c_str());
  } else if (!r.kept) {
    std::fprintf(stderr, "forage: %s interrupted by %s: nothing is kept, since %s\n", what,
                 by.c_str(), r.not_kept_because.c_str());
  } else {
    std::fprintf(stderr,
                 "forage: %s interrupted by %s: %zu of %zu simulation(s) finished and are kept "
                 "in %s\nforage: run the same command again to simulate only the other %zu\n",
                 what, by.c_str(), r.finished, r.total, EscapeControl(db).c_str(),
                 r.total - std::min(r.total, r.finished));
  }
  return 128 + signal_number;
}

// What a found or unstorable measurement says once it is there.
void SayWhereItCameFrom(const char* what, const char* shown, const run::MeasurementReport& r,
                        const std::string& db) {
  if (r.found)
    std::fprintf(stderr, "%s: found in %s, %s without simulating\n", what,
                 EscapeControl(db).c_str(), shown);
  if (r.older_kept)
    std::fprintf(stderr,
                 "%s: not stored: %s holds a %s of these settings made by an older forage under "
                 "the built-in physics\n",
                 what, EscapeControl(db).c_str(), what);
}

std::string Fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

Status DrawMap(const ForagingMap& map, const std::string& label, const ColourScale& scale,
               const std::string& path) {
  const uint32_t n = map.settings.resolution;
  const int cell = std::max(2, 600 / static_cast<int>(n));
  const int side = cell * static_cast<int>(n);
  const int left = 60, right = 30, title = 56, axis = 44, legend = 70;
  Canvas c(left + side + right, title + side + axis + legend, Rgb{245, 245, 245});
  const Rgb ink{20, 20, 20};
  std::string heading = label + " - " +
                        (map.settings.conditional ? "conditional foraging map" : "foraging map") +
                        " " + std::to_string(n) + " x " + std::to_string(n) + ", timer " +
                        FormatDouble(map.settings.timer) + " s";
  c.Text(left, 10, heading, Canvas::TextWidth(heading, 2) <= c.width() - left - 10 ? 2 : 1, ink);
  std::string sub = std::to_string(map.cells.size()) +
                    " cells, none within 4 m; colour: mean approach speed; dot: food reached";
  if (map.settings.conditional) {
    sub = "first food (ring) at (" + FormatDouble((*map.settings.conditional)[0]) + ", " +
          FormatDouble((*map.settings.conditional)[1]) +
          ") m; cells: the second food, from where the first was reached";
  }
  c.Text(left, 34, sub, 1, ink);
  const double w = map.settings.half_width;
  const double spacing = 2 * w / static_cast<double>(n - 1);
  // Cell centres sit at -w + spacing * index, so metre x maps to the pixel below.
  auto px = [&](double x) {
    return left + static_cast<int>(std::lround((x + w) / spacing * cell + cell / 2.0));
  };
  auto py = [&](double y) {
    return title + side - static_cast<int>(std::lround((y + w) / spacing * cell + cell / 2.0));
  };
  c.Fill(left, title, side, side, Rgb{200, 200, 200});
  for (const MapCell& m : map.cells) {
    const int col = static_cast<int>(std::lround((m.position[0] + w) / spacing));
    const int row =
        static_cast<int>(n) - 1 - static_cast<int>(std::lround((m.position[1] + w) / spacing));
    const Rgb colour = m.missed_first ? kMissedColour : scale.Of(m.speed);
    c.Fill(left + col * cell, title + row * cell, cell, cell, colour);
    if (m.missed_first && cell >= 6)
      c.Line(left + col * cell, title + row * cell, left + (col + 1) * cell - 1,
             title + (row + 1) * cell - 1, Rgb{200, 230, 200});
    if (m.absorbed) {
      const int d = std::max(1, cell / 4);
      c.Fill(left + col * cell + cell / 2 - d / 2, title + row * cell + cell / 2 - d / 2, d, d,
             Rgb{255, 255, 255});
    }
  }
  // Axes in metres, the organism's start at the origin.
  c.Line(left, title + side, left + side, title + side, ink);
  c.Line(left - 1, title, left - 1, title + side, ink);
  const double step = w >= 8 ? 5 : w >= 4 ? 2 : 1;
  for (double v = -std::floor(w / step) * step; v <= w + 1e-9; v += step) {
    const std::string t = FormatDouble(v);
    c.Line(px(v), title + side, px(v), title + side + 5, ink);
    c.Text(px(v) - Canvas::TextWidth(t, 1) / 2, title + side + 8, t, 1, ink);
    c.Line(left - 6, py(v), left - 1, py(v), ink);
    c.Text(left - 10 - Canvas::TextWidth(t, 1), py(v) - 4, t, 1, ink);
  }
  c.Text(left + side / 2 - 14, title + side + 22, "x (m)", 1, ink);
  c.Text(6, title - 14, "y (m)", 1, ink);
  // The organism at the origin, heading +x (right).
  const int cx = px(0), cy = py(0);
  c.Fill(cx - 4, cy - 4, 9, 9, Rgb{255, 255, 255});
  for (int t = -1; t <= 1; ++t)
    c.Line(cx, cy + t, cx + std::max(24, cell * 2), cy + t, Rgb{255, 255, 255});
  c.Text(cx + std::max(26, cell * 2 + 2), cy - 6, "heading", 1, Rgb{255, 255, 255});
  if (map.settings.conditional) {
    const Vec2& f = *map.settings.conditional;
    const int fx = std::clamp(px(f[0]), left, left + side - 1);
    const int fy = std::clamp(py(f[1]), title, title + side - 1);
    for (int a = 0; a < 64; ++a) {  // a ring 8 px across, in black and white
      const double t = 2 * M_PI * a / 64;
      c.Fill(fx + static_cast<int>(std::lround(8 * det::Cos(t))),
             fy + static_cast<int>(std::lround(8 * det::Sin(t))), 2, 2, Rgb{0, 0, 0});
    }
    c.Text(fx + 11, fy - 4, "first food", 1, Rgb{0, 0, 0});
  }
  // Legend: away (blue) .. slow (dark) .. toward (red).
  const int ly = title + side + axis, lw = side / 2;
  for (int i = 0; i < lw; ++i) {
    const double u = 2.0 * i / (lw - 1) - 1.0;
    c.Fill(left + i, ly, 1, 16, scale.Of(u < 0 ? u * scale.away : u * scale.toward));
  }
  c.Text(left, ly + 22, "-" + Fixed(scale.away, 2) + " m/s (away)", 1, ink);
  c.Text(left + lw / 2 - 4, ly + 22, "0", 1, ink);
  const std::string toward = "+" + Fixed(scale.toward, 2) + " m/s (toward)";
  c.Text(left + lw - Canvas::TextWidth(toward, 1), ly + 22, toward, 1, ink);
  c.Text(left, ly + 38, "mean approach speed to the cell's food", 1, ink);
  if (map.settings.conditional) {
    c.Fill(left + lw + 30, ly, 16, 16, kMissedColour);
    c.Text(left + lw + 52, ly + 4, "first food missed", 1, ink);
  }
  return c.Write(path);
}

int RunMap(const ForageOptions& o) {
  MapSettings settings;
  Result<uint64_t> n = Integer("--resolution", o.resolution, 2, 1001);
  if (!n.ok()) return Fail(n.status());
  settings.resolution = static_cast<uint32_t>(*n);
  Result<double> timer = TimerSeconds("--timer", o.timer);
  if (!timer.ok()) return Fail(timer.status());
  settings.timer = *timer;
  if (!o.conditional.empty()) {
    const size_t comma = o.conditional.find(',');
    std::optional<double> x, y;
    if (comma != std::string::npos) {
      x = ParseFiniteDouble(o.conditional.substr(0, comma));
      y = ParseFiniteDouble(o.conditional.substr(comma + 1));
    }
    if (!x || !y)
      return Fail(
          Status::InvalidInput("--conditional: '" + o.conditional + "' is not X,Y in metres"));
    settings.conditional = Vec2{*x, *y};
  }
  Result<std::optional<FoodAblation>> ablation = AblationOption(o.ablation);
  if (!ablation.ok()) return Fail(ablation.status());
  settings.ablation = *ablation;
  Result<std::optional<ColourScale>> fixed_scale = ParseScale(o.scale);
  if (!fixed_scale.ok()) return Fail(fixed_scale.status());
  Result<std::unique_ptr<Evaluator>> evaluator = EvaluatorFor(o.threads);
  if (!evaluator.ok()) return Fail(evaluator.status());
  if (Status s = CheckOut(o); !s.ok()) return Fail(s);
  auto target = Target(o);
  if (!target.ok()) return Fail(target.status());
  // The store keeps intact maps; an ablated one is the control, drawn and not stored.
  const bool storable = target->store && !settings.ablation;
  if (settings.ablation && target->store)
    std::fprintf(stderr, "map: the food sensors ablated (%s): drawn, not stored\n",
                 std::string(Name(*settings.ablation)).c_str());
  StopSafelyOnSignals();
  run::MeasurementReport said;
  Result<ForagingMap> map =
      run::MeasureMap(*target, settings, storable, **evaluator, HooksFor("map", o.db), said);
  if (std::optional<int> code = AfterMeasuring("map", map.status(), said, o.db)) return *code;
  SayWhereItCameFrom("map", "drawn", said, o.db);
  double scale = 0, mean = 0;
  size_t reached = 0, missed = 0;
  for (const MapCell& c : map->cells) {
    if (!c.missed_first) scale = std::max(scale, std::fabs(c.speed));
    mean += c.speed;
    reached += c.absorbed ? 1 : 0;
    missed += c.missed_first ? 1 : 0;
  }
  if (!(scale > 0)) scale = 1.0;
  const ColourScale colours = fixed_scale->value_or(ColourScale{scale, scale});
  if (o.json) {
    std::printf("[");
    for (size_t i = 0; i < map->cells.size(); ++i) {
      const MapCell& c = map->cells[i];
      std::printf(
          "%s{\"x\": %s, \"y\": %s, \"speed\": %s, \"absorbed\": %s, \"missed_first\": %s, "
          "\"seconds\": %s}",
          i ? ", " : "", FormatDouble(c.position[0]).c_str(), FormatDouble(c.position[1]).c_str(),
          FormatDouble(c.speed).c_str(), c.absorbed ? "true" : "false",
          c.missed_first ? "true" : "false", FormatDouble(c.seconds).c_str());
    }
    std::printf("]\n");
  } else {
    std::printf(
        "%s: %zu cells, %zu reached (%.1f %%), %zu with the first food missed, mean approach speed "
        "%.3f m/s\n",
        target->label.c_str(), map->cells.size(), reached,
        100.0 * static_cast<double>(reached) / static_cast<double>(map->cells.size()), missed,
        mean / static_cast<double>(map->cells.size()));
  }
  if (!o.out.empty()) {
    if (Status s = DrawMap(*map, target->label, colours, o.out); !s.ok()) return Fail(s);
    if (!o.json)
      std::printf("map written to %s (colour scale -%s to +%s m/s)\n", EscapeControl(o.out).c_str(),
                  Fixed(colours.away, 3).c_str(), Fixed(colours.toward, 3).c_str());
  }
  if (!o.data.empty()) {
    store::Table t;
    t.columns = {"cell", "x_m", "y_m", "speed_m_per_s", "absorbed", "missed_first", "seconds"};
    for (size_t i = 0; i < map->cells.size(); ++i) {
      const MapCell& m = map->cells[i];
      t.rows.push_back({static_cast<int64_t>(i), m.position[0], m.position[1], m.speed,
                        int64_t{m.absorbed ? 1 : 0}, int64_t{m.missed_first ? 1 : 0}, m.seconds});
    }
    if (Status s = WriteOutputFile(o.data, CsvText(t)); !s.ok()) return Fail(s);
  }
  return 0;
}

// ratio(k) = success(k) / success(k-1) says nothing when no trial reached k-1 foods: such a
// ratio is shown as absent (JSON null, "-", no number on the chart), not as 0.
bool RatioDefined(const ForagingProfile& p, size_t k) {
  return k == 0 || p.success[k - 1] > 0;
}

Status DrawProfile(const ForagingProfile& p, const std::string& label, const std::string& path) {
  const int bars = static_cast<int>(p.settings.foods);
  const int bw = 48, gap = 16, left = 70, top = 76, height = 300;
  Canvas c(std::max(left + bars * (bw + gap) + 40, 760), top + height + 86, Rgb{245, 245, 245});
  const Rgb ink{20, 20, 20};
  const std::string heading = label + " - foraging profile, " + std::to_string(p.settings.trials) +
                              " trials of " + std::to_string(p.settings.foods) +
                              " random food sources, timer " + FormatDouble(p.settings.timer) +
                              " s";
  c.Text(20, 10, heading, Canvas::TextWidth(heading, 2) <= c.width() - 40 ? 2 : 1, ink);
  c.Text(20, 36,
         "bars: share of trials that reached at least k food sources; below: chance to go on after "
         "k-1",
         1, ink);
  c.Line(left - 4, top, left - 4, top + height, ink);
  c.Line(left - 4, top + height, left + bars * (bw + gap), top + height, ink);
  for (int tick = 0; tick <= 4; ++tick) {
    const int y = top + height - tick * height / 4;
    c.Line(left - 8, y, left - 4, y, ink);
    const std::string t = std::to_string(tick * 25) + " %";
    c.Text(left - 12 - Canvas::TextWidth(t, 1), y - 4, t, 1, ink);
  }
  c.Text(8, top - 18, "success (% of trials)", 1, ink);
  for (int k = 0; k < bars; ++k) {
    const int x = left + k * (bw + gap);
    const int h = static_cast<int>(std::lround(p.success[static_cast<size_t>(k)] * height));
    c.Fill(x, top + height - h, bw, h, Rgb{200, 60, 50});
    c.Text(x + 8, top + height - h - 12, Fixed(100 * p.success[static_cast<size_t>(k)], 1), 1, ink);
    c.Text(x + bw / 2 - 4, top + height + 8, std::to_string(k + 1), 1, ink);
    if (RatioDefined(p, static_cast<size_t>(k)))
      c.Text(x + 6, top + height + 28, Fixed(p.ratio[static_cast<size_t>(k)], 2), 1,
             Rgb{90, 90, 90});
  }
  c.Text(8, top + height + 8, "k", 1, ink);
  c.Text(8, top + height + 28, "ratio", 1, Rgb{90, 90, 90});
  c.Text(left, top + height + 48,
         "k: food sources reached; ratio: success(k) / success(k-1), absent where no trial "
         "reached k-1",
         1, ink);
  return c.Write(path);
}

int RunProfile(const ForageOptions& o) {
  ProfileSettings settings;
  Result<uint64_t> foods = Integer("--foods", o.foods, 1, 100);
  if (!foods.ok()) return Fail(foods.status());
  settings.foods = static_cast<uint32_t>(*foods);
  Result<uint64_t> trials = Integer("--trials", o.trials, 1, 100000);
  if (!trials.ok()) return Fail(trials.status());
  settings.trials = static_cast<uint32_t>(*trials);
  Result<double> timer = TimerSeconds("--timer", o.timer);
  if (!timer.ok()) return Fail(timer.status());
  settings.timer = *timer;
  Result<uint64_t> seed = Integer("--seed", o.seed, 0, UINT64_MAX);
  if (!seed.ok()) return Fail(seed.status());
  settings.seed = *seed;
  Result<std::optional<FoodAblation>> ablation = AblationOption(o.ablation);
  if (!ablation.ok()) return Fail(ablation.status());
  settings.ablation = *ablation;
  Result<std::unique_ptr<Evaluator>> evaluator = EvaluatorFor(o.threads);
  if (!evaluator.ok()) return Fail(evaluator.status());
  if (Status s = CheckOut(o); !s.ok()) return Fail(s);
  auto target = Target(o);
  if (!target.ok()) return Fail(target.status());
  const bool storable = target->store && !settings.ablation;
  if (settings.ablation && target->store)
    std::fprintf(stderr, "profile: the food sensors ablated (%s): shown, not stored\n",
                 std::string(Name(*settings.ablation)).c_str());
  StopSafelyOnSignals();
  run::MeasurementReport said;
  Result<ForagingProfile> p = run::MeasureProfile(*target, settings, storable, **evaluator,
                                                  HooksFor("profile", o.db), said);
  if (std::optional<int> code = AfterMeasuring("profile", p.status(), said, o.db)) return *code;
  SayWhereItCameFrom("profile", "shown", said, o.db);
  if (o.json) {
    std::printf("[");
    for (size_t k = 0; k < p->success.size(); ++k) {
      std::printf("%s{\"k\": %zu, \"success\": %s, \"ratio\": %s}", k ? ", " : "", k + 1,
                  FormatDouble(p->success[k]).c_str(),
                  RatioDefined(*p, k) ? FormatDouble(p->ratio[k]).c_str() : "null");
    }
    std::printf("]\n");
  } else {
    std::printf("%s: %u trials of up to %u food sources\nk   success  ratio\n",
                target->label.c_str(), settings.trials, settings.foods);
    for (size_t k = 0; k < p->success.size(); ++k) {
      std::printf("%-3zu %6.1f %%  %s\n", k + 1, 100 * p->success[k],
                  RatioDefined(*p, k) ? Fixed(p->ratio[k], 3).c_str() : "-");
    }
  }
  if (!o.out.empty()) {
    if (Status s = DrawProfile(*p, target->label, o.out); !s.ok()) return Fail(s);
    if (!o.json) std::printf("profile written to %s\n", EscapeControl(o.out).c_str());
  }
  if (!o.data.empty()) {
    store::Table t;
    t.columns = {"k", "success", "ratio"};
    for (size_t k = 0; k < p->success.size(); ++k) {
      t.rows.push_back({static_cast<int64_t>(k + 1), p->success[k],
                        RatioDefined(*p, k) ? store::Value(p->ratio[k]) : store::Value()});
    }
    if (Status s = WriteOutputFile(o.data, CsvText(t)); !s.ok()) return Fail(s);
  }
  return 0;
}

std::string KnockoutName(const KnockoutEntry& e, FoodAblation ablation) {
  if (e.food_sensors) return "food sensors (" + std::string(Name(ablation)) + ")";
  return "neuron " + std::to_string(e.neuron) + " (" + std::string(Info(e.type).name) + ", " +
         (e.block >= 0 ? "block " + std::to_string(e.block) : std::string("global")) + ")";
}

int RunKnockout(const ForageOptions& o) {
  Result<uint64_t> seed = Integer("--seed", o.seed, 0, UINT64_MAX);
  if (!seed.ok()) return Fail(seed.status());
  Result<std::optional<FoodAblation>> chosen = AblationOption(o.ablation);
  if (!chosen.ok()) return Fail(chosen.status());
  const FoodAblation ablation = chosen->value_or(kDefaultFoodAblation);
  Result<std::unique_ptr<Evaluator>> evaluator = EvaluatorFor(o.threads);
  if (!evaluator.ok()) return Fail(evaluator.status());
  auto target = Target(o);
  if (!target.ok()) return Fail(target.status());
  Result<EvaluationSpec> protocol = TargetProtocol(*target);
  if (!protocol.ok()) return Fail(protocol.status());
  EvaluationSpec spec = *protocol;
  spec.food_seed = *seed;
  // The store keeps knockouts of the default ablation; another mode is shown, not stored.
  const bool storable = target->store && ablation == kDefaultFoodAblation;
  if (target->store && !storable)
    std::fprintf(stderr, "knockout: food sensors ablated as %s: shown, not stored\n",
                 std::string(Name(ablation)).c_str());
  StopSafelyOnSignals();
  run::MeasurementReport said;
  Result<KnockoutReport> report = run::MeasureKnockouts(
      *target, spec, ablation, storable, **evaluator, HooksFor("knockout", o.db), said);
  if (std::optional<int> code = AfterMeasuring("knockout", report.status(), said, o.db))
    return *code;
  SayWhereItCameFrom("knockout", "shown", said, o.db);
  if (o.json) {
    std::printf("{\"fitness\": %s, \"foods_absorbed\": %u, \"knockouts\": [",
                FormatDouble(report->fitness).c_str(), report->foods_absorbed);
    for (size_t i = 0; i < report->knockouts.size(); ++i) {
      const KnockoutEntry& e = report->knockouts[i];
      if (e.food_sensors) {
        std::printf(
            "%s{\"target\": \"food sensors\", \"ablation\": \"%s\", \"neuron\": null, "
            "\"block\": null, \"type\": null, ",
            i ? ", " : "", std::string(Name(ablation)).c_str());
      } else {
        std::printf("%s{\"target\": \"neuron\", \"neuron\": %u, \"block\": %s, \"type\": \"%s\", ",
                    i ? ", " : "", e.neuron,
                    e.block >= 0 ? std::to_string(e.block).c_str() : "null",
                    std::string(Info(e.type).name).c_str());
      }
      std::printf("\"fitness\": %s, \"foods_absorbed\": %u}", FormatDouble(e.fitness).c_str(),
                  e.foods_absorbed);
    }
    std::printf("]}\n");
    return 0;
  }
  std::printf("%s: intact fitness %s, %u food(s) absorbed (food seed %llu)\n",
              target->label.c_str(), FormatDouble(report->fitness).c_str(), report->foods_absorbed,
              static_cast<unsigned long long>(*seed));
  std::printf("%-34s %14s %10s %6s\n", "knocked out", "fitness", "change", "foods");
  size_t neutral = 0;
  for (const KnockoutEntry& e : report->knockouts) {
    const double change = report->fitness != 0 ? e.fitness / report->fitness - 1.0 : 0.0;
    if (e.fitness == report->fitness && !e.food_sensors) ++neutral;
    std::printf("%-34s %14.6g %+9.1f%% %6u\n", KnockoutName(e, ablation).c_str(), e.fitness,
                100.0 * change, e.foods_absorbed);
  }
  std::printf("%zu of %zu neuron(s) neutral (the same fitness without them)\n", neutral,
              report->knockouts.size() - 1);
  return 0;
}

// "A-B" or "A": the assay's food seeds.
Result<std::pair<uint64_t, uint64_t>> SeedRange(const std::string& text) {
  const size_t dash = text.find('-');
  const std::string first = dash == std::string::npos ? text : text.substr(0, dash);
  const std::string last = dash == std::string::npos ? text : text.substr(dash + 1);
  Result<uint64_t> a = Integer("--seeds", first, 0, static_cast<uint64_t>(INT64_MAX));
  Result<uint64_t> b = Integer("--seeds", last, 0, static_cast<uint64_t>(INT64_MAX));
  if (!a.ok() || !b.ok() || *b < *a || *b - *a >= 1000) {
    return Status::InvalidInput("--seeds: '" + text +
                                "' is not A-B with A <= B, at most 1000 seeds (e.g. 1-5)");
  }
  return std::make_pair(*a, *b);
}

std::string Metres(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%+.2f", v);
  return text;
}

int RunAssay(const ForageOptions& o) {
  AssaySettings settings;
  Result<std::pair<uint64_t, uint64_t>> seeds = SeedRange(o.seeds);
  if (!seeds.ok()) return Fail(seeds.status());
  settings.first_seed = seeds->first;
  settings.last_seed = seeds->second;
  Result<uint64_t> k = Integer("--directions", o.directions, 1, 8);
  if (!k.ok()) return Fail(k.status());
  settings.directions = static_cast<uint32_t>(*k);
  Result<std::optional<FoodAblation>> chosen = AblationOption(o.ablation);
  if (!chosen.ok()) return Fail(chosen.status());
  settings.ablation = chosen->value_or(kDefaultFoodAblation);
  if (Status s = Validate(settings); !s.ok()) return Fail(s.WithContext("assay"));
  Result<std::unique_ptr<Evaluator>> evaluator = EvaluatorFor(o.threads);
  if (!evaluator.ok()) return Fail(evaluator.status());
  auto target = Target(o);
  if (!target.ok()) return Fail(target.status());
  Result<EvaluationSpec> own = TargetProtocol(*target);
  if (!own.ok()) return Fail(own.status());
  const EvaluationSpec& spec = *own;
  StopSafelyOnSignals();
  run::MeasurementReport said;
  Result<run::MeasuredAssay> measured =
      run::MeasureAssay(*target, spec, settings, **evaluator, HooksFor("assay", o.db), said);
  if (std::optional<int> code = AfterMeasuring("assay", measured.status(), said, o.db))
    return *code;
  SayWhereItCameFrom("assay", "shown", said, o.db);
  const AssayReport& report = measured->report;
  const std::string& json = measured->json;
  if (o.json) {
    std::printf("%s\n", json.c_str());
    return 0;
  }
  std::printf(
      "%s: steering assay, %u direction(s) x %llu seed(s) (%llu-%llu), one food %s m away, "
      "timer %s s\n",
      target->label.c_str(), settings.directions, static_cast<unsigned long long>(settings.seeds()),
      static_cast<unsigned long long>(settings.first_seed),
      static_cast<unsigned long long>(settings.last_seed), FormatDouble(spec.food_distance).c_str(),
      FormatDouble(spec.timer).c_str());
  std::printf("%-10s %16s %16s %8s %8s\n", "direction", "intact (m)", "ablated (m)", "reached",
              "ablated");
  for (uint32_t d = 0; d < settings.directions; ++d) {
    const double degrees = 360.0 * d / settings.directions;
    char angle[16];
    std::snprintf(angle, sizeof angle, "%.0f deg", degrees);
    std::printf("%-10s %16s %16s %5u/%-2llu %5u/%-2llu\n", angle, Metres(report.intact[d]).c_str(),
                Metres(report.ablated[d]).c_str(), report.intact_absorbed[d],
                static_cast<unsigned long long>(settings.seeds()), report.ablated_absorbed[d],
                static_cast<unsigned long long>(settings.seeds()));
  }
  std::printf("%s\n", report.reading.c_str());
  return 0;
}

// Runs `command` with "best" resolved to the store's best organism.
int OnTarget(ForageOptions o, int (*command)(const ForageOptions&)) {
  Result<std::string> target = ResolveOrganismTarget(o.target, o.db);
  if (!target.ok()) return Fail(target.status());
  o.target = std::move(target).value();
  return command(o);
}

}  // namespace

void AddForagingCommands(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<ForageOptions>();
  CLI::App* map = app.add_subcommand(
      "map", "Foraging map: one simulation per grid cell, coloured by approach speed");
  map->add_option("TARGET", o->target, kTargetHelp)->check(NonEmptyPath())->required();
  map->add_option("--db", o->db, "Lineage store")->check(NonEmptyPath())->capture_default_str();
  map->add_option("--resolution", o->resolution, "n of the n x n grid (11: 112 cells, 101: 8956)")
      ->capture_default_str();
  map->add_option("--timer", o->timer, "Seconds to reach each food source")->capture_default_str();
  map->add_option("--conditional", o->conditional, "X,Y of the first food: map the second one");
  map->add_option("--scale", o->scale,
                  "Colour scale in m/s, V or MIN,MAX, so maps compare (default: the fastest cell)");
  map->add_option("--data", o->data, "CSV file of every cell drawn")->check(NonEmptyPath());
  map->add_option("--threads", o->threads, "Threads (0: every core)")->capture_default_str();
  map->add_option("--out", o->out, "PNG file to draw (SVG if it ends in .svg)")
      ->check(NonEmptyPath());
  map->add_option("--ablation", o->ablation,
                  "Ablate the food sensors (zero, frozen or decoy): the map's control, not stored");
  map->add_flag("--json", o->json, "Every cell as JSON");
  map->callback([o, exit_code] { *exit_code = OnTarget(*o, RunMap); });

  CLI::App* profile = app.add_subcommand(
      "profile", "Foraging profile: success rates over sequences of random food");
  profile->add_option("TARGET", o->target, kTargetHelp)->check(NonEmptyPath())->required();
  profile->add_option("--db", o->db, "Lineage store")->check(NonEmptyPath())->capture_default_str();
  profile->add_option("--foods", o->foods, "Food sources per trial")->capture_default_str();
  profile->add_option("--trials", o->trials, "Trials")->capture_default_str();
  profile->add_option("--timer", o->timer, "Seconds to reach each food source")
      ->capture_default_str();
  profile->add_option("--seed", o->seed, "Seed of the trials' food")->capture_default_str();
  profile->add_option("--threads", o->threads, "Threads (0: every core)")->capture_default_str();
  profile->add_option("--out", o->out, "PNG file to draw (SVG if it ends in .svg)")
      ->check(NonEmptyPath());
  profile->add_option("--data", o->data, "CSV file of the rates drawn")->check(NonEmptyPath());
  profile->add_option("--ablation", o->ablation,
                      "Ablate the food sensors (zero, frozen or decoy): the control, not stored");
  profile->add_flag("--json", o->json, "Rates as JSON");
  profile->callback([o, exit_code] { *exit_code = OnTarget(*o, RunProfile); });

  CLI::App* knockout = app.add_subcommand(
      "knockout", "Knockout analysis: fitness with each neuron, and the food sensors, silenced");
  knockout->add_option("TARGET", o->target, kTargetHelp)->check(NonEmptyPath())->required();
  knockout->add_option("--db", o->db, "Lineage store")
      ->check(NonEmptyPath())
      ->capture_default_str();
  knockout->add_option("--seed", o->seed, "Food seed of every evaluation")->capture_default_str();
  knockout->add_option("--threads", o->threads, "Threads (0: every core)")->capture_default_str();
  knockout->add_option("--ablation", o->ablation,
                       "How the food sensors' entry ablates them: zero, frozen or decoy "
                       "(default decoy; only the default is stored)");
  knockout->add_flag("--json", o->json, "The result as JSON");
  knockout->callback([o, exit_code] { *exit_code = OnTarget(*o, RunKnockout); });

  CLI::App* assay = app.add_subcommand(
      "assay", "Does it steer? Approach toward food in K directions, intact and food-blind");
  assay->add_option("TARGET", o->target, kTargetHelp)->check(NonEmptyPath())->required();
  assay->add_option("--db", o->db, "Lineage store")->check(NonEmptyPath())->capture_default_str();
  assay->add_option("--seeds", o->seeds, "Food seeds A-B: each gives one food per direction")
      ->capture_default_str();
  assay->add_option("--directions", o->directions, "K primary directions: 1, 2, 4 or 8")
      ->capture_default_str();
  assay->add_option("--ablation", o->ablation,
                    "How the control's food sensors are ablated: zero, frozen or decoy (default "
                    "decoy)");
  assay->add_option("--threads", o->threads, "Threads (0: every core)")->capture_default_str();
  assay->add_flag("--json", o->json, "The result as JSON");
  assay->callback([o, exit_code] { *exit_code = OnTarget(*o, RunAssay); });
}

}  // namespace forage::cli
