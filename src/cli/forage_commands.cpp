#include "cli/forage_commands.h"

#include <signal.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <variant>

#include "cli/arguments.h"
#include "cli/figure_output.h"
#include "cli/file_input.h"
#include "cli/interrupts.h"
#include "cli/organism_target.h"
#include "cli/output_file.h"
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
#include "figure/plots.h"
#include "run/measurements.h"
#include "run/plugin_loader.h"
#include "store/foraging_store.h"
#include "store/lineage_store.h"

namespace forage::cli {
namespace {

using figure::ColourScale;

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
  std::string data;              // CSV of the plotted numbers
  std::string figure_size, dpi;  // --size WxH and --dpi of --out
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

Result<TargetGenome> Target(const ForageOptions& o) {
  TargetGenome t;
  if (std::optional<OrganismId> id = OrganismId::IfId(o.target)) {
    Result<std::unique_ptr<store::LineageStore>> s =
        store::LineageStore::Open(o.db, store::LineageStore::Mode::kAppend);
    if (!s.ok()) return s.status();
    Result<run::Subject> subject = run::StoredSubject(**s, *id);
    if (!subject.ok()) return subject.status();
    static_cast<run::Subject&>(t) = std::move(subject).value();
    t.label = "organism " + o.target;
    t.owned_store = std::move(s).value();  // the store itself does not move with `t`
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

// --out and --data must not reach the store or the genome file the target was read from; the
// figure's format, --size and --dpi are checked too, before any work.
Result<std::optional<FigureOutput>> CheckOut(const ForageOptions& o,
                                             const figure::FigureSize& defaults) {
  if (o.out.empty() && (!o.figure_size.empty() || !o.dpi.empty()))
    return Status::InvalidInput("--size and --dpi shape the --out figure; give --out FILE too");
  std::optional<FigureOutput> figure;
  if (o.out.empty() && o.data.empty()) return figure;
  OutputGuard guard;
  if (std::optional<int64_t> id = ParseInt64(o.target); id && *id > 0) {
    guard.ProtectStore(o.db);
  } else {
    guard.ProtectInput(o.target);
  }
  if (!o.out.empty()) {
    if (Status s = guard.Check("--out", o.out); !s.ok()) return s;
    Result<FigureOutput> checked =
        CheckFigureOutput("--out", o.out, o.figure_size, o.dpi, defaults);
    if (!checked.ok()) return checked.status();
    figure = *checked;
  }
  if (o.data.empty()) return figure;
  if (!o.out.empty()) guard.ProtectInput(o.out);  // the two outputs must differ too
  if (Status s = guard.Check("--data", o.data); !s.ok()) return s;
  return figure;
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
  Result<std::optional<FigureOutput>> out = CheckOut(o, figure::kMapSize);
  if (!out.ok()) return Fail(out.status());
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
    if (Status s =
            WriteFigure(**out, figure::MapFigure(*map, target->label, colours, (*out)->size));
        !s.ok())
      return Fail(s);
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
  Result<std::optional<FigureOutput>> out = CheckOut(o, figure::FigureSize{});
  if (!out.ok()) return Fail(out.status());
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
    if (Status s = WriteFigure(**out, figure::ProfileFigure(*p, target->label, (*out)->size));
        !s.ok())
      return Fail(s);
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
  Result<EvaluationSpec> protocol = run::OwnProtocol(*target);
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
  Result<EvaluationSpec> own = run::OwnProtocol(*target);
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
  map->add_option("--out", o->out, "Figure file to draw: .png, .svg or .pdf")
      ->check(NonEmptyPath());
  map->add_option("--size", o->figure_size, "The figure's size, WxH pixels at 96 dpi (720x860)");
  map->add_option("--dpi", o->dpi, "PNG resolution, dots per inch (96)");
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
  profile->add_option("--out", o->out, "Figure file to draw: .png, .svg or .pdf")
      ->check(NonEmptyPath());
  profile->add_option("--size", o->figure_size,
                      "The figure's size, WxH pixels at 96 dpi (800x480)");
  profile->add_option("--dpi", o->dpi, "PNG resolution, dots per inch (96)");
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
