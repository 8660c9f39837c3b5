#include "cli/reading_commands.h"

#include "cli/store_options.h"

#include <signal.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <thread>

#include "cli/arguments.h"
#include "cli/figure_output.h"
#include "cli/file_input.h"
#include "cli/interrupts.h"
#include "cli/organism_target.h"
#include "cli/output_file.h"
#include "cli/progress_line.h"
#include "cli/table_output.h"
#include "cli/world_commands.h"
#include "engine/evolve/experiment_config.h"
#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/genome_summary.h"
#include "engine/genome/limits.h"
#include "engine/math/det_math.h"
#include "engine/util/number_format.h"
#include "engine/util/stop_request.h"
#include "engine/util/text_checks.h"
#include "figure/plots.h"
#include "run/evolution_driver.h"
#include "run/key_ranking.h"
#include "run/plugin_loader.h"
#include "run/replay.h"
#include "run/verify.h"
#include "store/executions.h"
#include "store/file_identity.h"
#include "store/file_placement.h"
#include "store/merge.h"
#include "store/seals.h"
#include "store/store_queries.h"
#include "store/writer_lock.h"

namespace forage::cli {
namespace {

using store_command::AddDb;
using store_command::OpenForReading;
using store_command::StoreOptions;

// The organism a reading command names (an id or best) and its store, open to read.
struct NamedOrganism {
  OrganismId id;
  std::unique_ptr<store::LineageStore> store;
};

Result<NamedOrganism> OpenNamedOrganism(const StoreOptions& o) {
  Result<std::string> target = ResolveOrganismTarget(o.id, o.db);
  if (!target.ok()) return target.status();
  Result<OrganismId> id = OrganismId::Parse(*target, "organism");
  if (!id.ok()) return id.status();
  Result<std::unique_ptr<store::LineageStore>> s = OpenForReading(o);
  if (!s.ok()) return s.status();
  return NamedOrganism{*id, std::move(s).value()};
}

int RunShow(const StoreOptions& o) {
  Result<NamedOrganism> named = OpenNamedOrganism(o);
  if (!named.ok()) return Fail(named.status());
  const OrganismId id = named->id;
  store::LineageStore& s = *named->store;
  Result<store::Table> birth = store::BirthOf(s, id);
  if (!birth.ok()) return Fail(birth.status());
  Result<store::Table> mutations = store::MutationsOf(s, id);
  Result<store::Table> evaluations = store::EvaluationsOf(s, id);
  Result<store::OrganismContext> organism = s.Organism(id);
  if (!mutations.ok()) return Fail(mutations.status());
  if (!evaluations.ok()) return Fail(evaluations.status());
  if (!organism.ok()) return Fail(organism.status());
  const Genome& genome = organism->genome;
  if (o.genome_text) {
    std::printf("%s", EncodeText(genome).c_str());
    return 0;
  }
  if (o.json) {
    std::printf("{\"controller\": \"%s\", \"birth\": ", genome.controller.c_str());
    PrintTable(*birth, true);
    std::printf(", \"mutations\": ");
    PrintTable(*mutations, true);
    std::printf(", \"evaluations\": ");
    PrintTable(*evaluations, true);
    std::printf("}\n");
    return 0;
  }
  const GenomeSummary summary =
      Summarize(genome, Grow(genome, GrowthOptions::FromDescription(organism->description)));
  std::printf("organism %s\n\nbirth\n", id.text().c_str());
  PrintTable(*birth, false);
  std::printf(
      "\ngenome %s: %s controller, %u node(s), %u block(s) grown, %u joint DOF(s), %u neuron(s), "
      "%u sensor(s)\n",
      summary.hash.c_str(), genome.controller.c_str(), summary.nodes, summary.blocks, summary.dofs,
      summary.neurons(), summary.sensors());
  std::printf("\nmutations (%zu)\n", mutations->rows.size());
  PrintTable(*mutations, false);
  std::printf("\nevaluations (%zu)\n", evaluations->rows.size());
  PrintTable(*evaluations, false);
  // Its fitness came from a plugin's components: re-simulating it needs that very plugin.
  if (Status plugins = run::RequirePlugins(s, organism->experiment_id); !plugins.ok()) {
    const std::string& m = plugins.message();
    const size_t list = m.find(':', m.find("was evolved with plugins"));
    std::printf("\nre-simulating it (replay, map, watch, eval --organism) needs:\n");
    std::string rest = list != std::string::npos ? m.substr(list + 1) : m;
    for (size_t at = 0; at < rest.size();) {
      size_t end = rest.find('\n', at);
      if (end == std::string::npos) end = rest.size();
      if (end > at) std::printf("%s\n", EscapeControl(rest.substr(at, end - at)).c_str());
      at = end + 1;
    }
  }
  return 0;
}

int RunLineage(const StoreOptions& o) {
  Result<NamedOrganism> named = OpenNamedOrganism(o);
  if (!named.ok()) return Fail(named.status());
  const OrganismId id = named->id;
  store::LineageStore& s = *named->store;
  Result<store::Table> t = store::LineageOf(s, id);
  if (!t.ok()) return Fail(t.status());
  PrintTable(*t, o.json);
  return 0;
}

// The --plot file, checked (format, --size, --dpi, never the store) before anything is read.
Result<std::optional<FigureOutput>> CheckPlot(const StoreOptions& o) {
  OutputGuard guard;
  guard.ProtectStore(o.db);
  std::optional<FigureOutput> plot;
  if (!o.plot.empty()) {
    if (Status st = guard.Check("--plot", o.plot); !st.ok()) return st;
    Result<FigureOutput> checked = CheckFigureOutput("--plot", o.plot, o.figure_size, o.dpi);
    if (!checked.ok()) return checked.status();
    plot = *checked;
    guard.ProtectInput(o.plot);
  } else if (!o.figure_size.empty() || !o.dpi.empty()) {
    return Status::InvalidInput("--size and --dpi shape the --plot figure; give --plot FILE too");
  }
  if (!o.data.empty()) {
    if (Status st = guard.Check("--data", o.data); !st.ok()) return st;
  }
  return plot;
}

int RunStageHistory(const StoreOptions& o) {
  Result<std::optional<FigureOutput>> plot = CheckPlot(o);
  if (!plot.ok()) return Fail(plot.status());
  auto s = OpenForReading(o);
  if (!s.ok()) return Fail(s.status());
  Result<int64_t> experiment = store::FindStage(**s, o.stage);
  if (!experiment.ok()) return Fail(experiment.status());
  Result<std::vector<int64_t>> runs = store::RunIdsOf(**s, *experiment);
  if (!runs.ok()) return Fail(runs.status());
  Result<std::vector<store::RunInfo>> infos = (*s)->Runs();
  if (!infos.ok()) return Fail(infos.status());
  std::vector<figure::RepeatHistory> repeats;
  store::Table all;
  all.columns = {"run", "generation", "best", "mean", "median", "max_foods_absorbed", "organisms"};
  for (size_t i = 0; i < runs->size(); ++i) {
    const int64_t run = (*runs)[i];
    Result<store::Table> t = store::HistoryOf(**s, run);
    if (!t.ok()) return Fail(t.status());
    uint32_t repeat = static_cast<uint32_t>(i);
    for (const store::RunInfo& info : *infos)
      if (info.id == run) repeat = info.repeat;
    figure::RepeatHistory line{
        "repeat " + std::to_string(repeat) + " (run " + std::to_string(run) + ")", {}};
    for (const store::Row& row : t->rows) {
      line.best.push_back({std::get<int64_t>(row[0]), std::get<double>(row[1])});
      store::Row r{run};
      r.insert(r.end(), row.begin(), row.end());
      all.rows.push_back(r);
    }
    repeats.push_back(line);
  }
  PrintTable(all, o.json);
  if (!o.data.empty()) {
    if (Status st = WriteOutputFile(o.data, CsvText(all)); !st.ok()) return Fail(st);
  }
  if (*plot) {
    const std::string title = store::StageLabel(**s, *experiment) + ": " +
                              std::to_string(repeats.size()) +
                              (repeats.size() == 1 ? " repeat" : " repeats");
    if (Status st = WriteFigure(**plot, figure::StageHistoryFigure(title, repeats, (*plot)->size));
        !st.ok())
      return Fail(st);
    if (!o.json) std::printf("plot written to %s\n", EscapeControl(o.plot).c_str());
  }
  return 0;
}

int RunHistory(const StoreOptions& o) {
  if (o.world) {
    Result<std::optional<FigureOutput>> plot = CheckPlot(o);
    if (!plot.ok()) return Fail(plot.status());
    return RunWorldHistory(o.db, o.run, *plot, o.data, o.json);
  }
  if (!o.stage.empty()) return RunStageHistory(o);
  if (o.run.empty()) return Fail(Status::InvalidInput("history: give --run R or --stage S"));
  Result<int64_t> run = PositiveId("--run", o.run);
  if (!run.ok()) return Fail(run.status());
  Result<std::optional<FigureOutput>> plot = CheckPlot(o);
  if (!plot.ok()) return Fail(plot.status());
  auto s = OpenForReading(o);
  if (!s.ok()) return Fail(s.status());
  Result<store::Table> t = store::HistoryOf(**s, *run);
  if (!t.ok()) return Fail(t.status());
  PrintTable(*t, o.json);
  if (!o.data.empty()) {
    if (Status st = WriteOutputFile(o.data, CsvText(*t)); !st.ok()) return Fail(st);
  }
  if (*plot) {
    figure::FitnessPoints best, mean, median;
    for (const store::Row& row : t->rows) {
      best.push_back({std::get<int64_t>(row[0]), std::get<double>(row[1])});
      mean.push_back({std::get<int64_t>(row[0]), std::get<double>(row[2])});
      median.push_back({std::get<int64_t>(row[0]), std::get<double>(row[3])});
    }
    std::string title = "run " + std::to_string(*run);
    Result<std::vector<store::RunInfo>> runs = (*s)->Runs();
    if (!runs.ok()) return Fail(runs.status());
    for (const store::RunInfo& info : *runs) {
      if (info.id == *run)
        title += ": " + store::StageLabel(**s, info.experiment_id) + ", repeat " +
                 std::to_string(info.repeat);
    }
    if (Status st =
            WriteFigure(**plot, figure::RunHistoryFigure(title, best, median, mean, (*plot)->size));
        !st.ok())
      return Fail(st);
    if (!o.json) std::printf("plot written to %s\n", EscapeControl(o.plot).c_str());
  }
  return 0;
}

// SQLite checks the time limit between steps of its virtual machine, and one function call
// over large values (instr, replace, like with many '%') is a single step. Past the limit by a
// margin, the watchdog ends the process: the query only reads, so nothing is lost.
class SqlWatchdog {
 public:
  explicit SqlWatchdog(double limit_seconds)
      : thread_([this, limit_seconds] {
          std::unique_lock<std::mutex> lock(mutex_);
          const auto grace = std::chrono::duration<double>(1.0 + 0.1 * limit_seconds);
          if (done_.wait_for(lock, std::chrono::duration<double>(limit_seconds) + grace,
                             [this] { return finished_; }))
            return;
          std::fprintf(stderr,
                       "forage: error: sql: stopped after the time limit of %s s, inside one "
                       "function call (instr, replace, like over large values cannot be "
                       "interrupted); nothing was written\n",
                       FormatDouble(limit_seconds).c_str());
          std::fflush(stderr);
          std::_Exit(1);
        }) {}
  ~SqlWatchdog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      finished_ = true;
    }
    done_.notify_one();
    thread_.join();
  }

 private:
  std::mutex mutex_;
  std::condition_variable done_;
  bool finished_ = false;
  std::thread thread_;
};

int RunSql(const StoreOptions& o) {
  if (!(o.time_limit > 0) || o.time_limit > 3600) {
    return Fail(Status::InvalidInput("--time-limit: must be in (0, 3600] seconds"));
  }
  if (o.json && o.csv) return Fail(Status::InvalidInput("--json and --csv exclude each other"));
  Result<store::Table> t = [&] {
    SqlWatchdog watchdog(o.time_limit);
    return store::ReadOnlySql(o.db, o.sql, o.time_limit,
                              o.csv ? store::BlobForm::kHex : store::BlobForm::kSize);
  }();
  if (!t.ok()) return Fail(t.status());
  if (o.csv) {
    const std::string csv = CsvText(*t);
    std::fwrite(csv.data(), 1, csv.size(), stdout);
  } else {
    PrintTable(*t, o.json);
  }
  return 0;
}

}  // namespace

void AddReadingCommands(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<StoreOptions>();
  CLI::App* show = app.add_subcommand("show", "An organism: birth, genome, mutations, evaluations");
  show->add_option("ID", o->id, "Organism id, or best (the store's best organism)")->required();
  AddDb(show, *o);
  show->add_flag("--json", o->json, "JSON output");
  show->add_flag("--genome", o->genome_text, "Print only the organism's genome, in text form");
  show->callback([o, exit_code] { *exit_code = RunShow(*o); });

  CLI::App* lineage = app.add_subcommand("lineage", "An organism's line of descent, oldest first");
  lineage->add_option("ID", o->id, "Organism id, or best (the store's best organism)")->required();
  AddDb(lineage, *o);
  lineage->add_flag("--json", o->json, "JSON output");
  lineage->callback([o, exit_code] { *exit_code = RunLineage(*o); });

  CLI::App* history = app.add_subcommand("history", "A run's fitness history per generation");
  history->add_option("--run", o->run, "Run id");
  history->add_option("--stage", o->stage, "Every repeat of a stage (experiment id or name)");
  history->add_flag("--world", o->world,
                    "A world's census (--run: its run id; default the newest world)");
  AddDb(history, *o);
  history->add_flag("--json", o->json, "JSON output");
  history
      ->add_option("--plot", o->plot,
                   "Draw the history (fitness on a log scale; --world: the census) to this file: "
                   ".png, .svg or .pdf")
      ->check(NonEmptyPath());
  history->add_option("--size", o->figure_size,
                      "The figure's size, WxH pixels at 96 dpi (800x480)");
  history->add_option("--dpi", o->dpi, "PNG resolution, dots per inch (96)");
  history->add_option("--data", o->data, "CSV file of the numbers drawn")->check(NonEmptyPath());
  history->callback([o, exit_code] { *exit_code = RunHistory(*o); });

  CLI::App* sql = app.add_subcommand("sql", "One read-only SQL query on a store");
  sql->add_option("QUERY", o->sql, "A single SELECT (or WITH ...) statement")->required();
  AddDb(sql, *o);
  sql->add_flag("--json", o->json, "JSON output");
  sql->add_flag("--csv", o->csv, "RFC 4180 CSV: a header, NULL empty, blobs as hex");
  sql->add_option("--time-limit", o->time_limit, "Seconds before the query is interrupted")
      ->capture_default_str();
  sql->callback([o, exit_code] { *exit_code = RunSql(*o); });
}

}  // namespace forage::cli
