#include "cli/export_command.h"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "cli/arguments.h"
#include "cli/output_file.h"
#include "cli/table_output.h"
#include "engine/genome/genome_codec.h"
#include "engine/util/text_checks.h"
#include "store/exports.h"
#include "store/key_store.h"
#include "store/lineage_store.h"

namespace forage::cli {
namespace {

struct ExportOptions {
  std::string what;   // phylogeny, organisms, evaluations, history, genomes, table
  std::string table;  // what = table: the stored table's name
  std::string db = "lineage.db";
  std::string run;
  std::string stage;
  std::string format;
  std::string out;
};

int Run(const ExportOptions& o) {
  const bool phylogeny = o.what == "phylogeny";
  if (phylogeny && !o.format.empty() && o.format != "alife" && o.format != "newick") {
    return Fail(Status::InvalidInput("--format '" + o.format +
                                     "': the phylogeny is written as alife (the ALife data "
                                     "standard's CSV, the default) or newick"));
  }
  if (!phylogeny && !o.format.empty()) {
    return Fail(Status::InvalidInput(
        "--format applies to the phylogeny; " + o.what +
        (o.what == "genomes" ? " are written as JSON lines" : " are written as CSV")));
  }
  if ((o.what == "table") != !o.table.empty()) {
    return Fail(Status::InvalidInput(
        o.what == "table" ? "export table: name the table (forage export table NAME; 'forage "
                            "tables' lists them)"
                          : "export " + o.what + ": a table name ('" + o.table +
                                "') goes only with 'export table'"));
  }
  if (!o.run.empty() && !o.stage.empty())
    return Fail(Status::InvalidInput("--run and --stage exclude each other"));
  if (!o.out.empty()) {
    OutputGuard guard;
    guard.ProtectStore(o.db);
    if (Status s = guard.Check("--out", o.out); !s.ok()) return Fail(s);
  }
  Result<std::unique_ptr<store::LineageStore>> s =
      store::LineageStore::Open(o.db, store::LineageStore::Mode::kRead);
  if (!s.ok()) return Fail(s.status());
  store::ExportScope scope;
  if (!o.run.empty()) {
    Result<int64_t> run = PositiveId("--run", o.run);
    if (!run.ok()) return Fail(run.status());
    Result<std::vector<store::RunInfo>> runs = (*s)->Runs();
    if (!runs.ok()) return Fail(runs.status());
    if (std::none_of(runs->begin(), runs->end(),
                     [&](const store::RunInfo& r) { return r.id == *run; })) {
      if (Status world = store::RefuseWorldRun(
              **s, *run, "history --world --run " + std::to_string(*run) + " --data FILE.csv");
          !world.ok())
        return Fail(world);
      return Fail(Status::NotFound("no run " + std::to_string(*run) + " in " + o.db));
    }
    scope.run = *run;
  }
  if (!o.stage.empty()) {
    Result<int64_t> stage = store::FindStage(**s, o.stage);
    if (!stage.ok()) return Fail(stage.status());
    scope.experiment = *stage;
  }
  if (phylogeny && o.format == "newick") {
    Result<std::string> newick = store::PhylogenyNewick(**s, scope);
    if (!newick.ok()) return Fail(newick.status());
    if (o.out.empty()) {
      std::fwrite(newick->data(), 1, newick->size(), stdout);
      return 0;
    }
    if (Status st = WriteOutputFile(o.out, *newick); !st.ok()) return Fail(st);
    std::printf("wrote %s: %zu tree(s)\n", EscapeControl(o.out).c_str(),
                static_cast<size_t>(std::count(newick->begin(), newick->end(), '\n')));
    return 0;
  }
  if (o.what == "genomes") {
    // JSON lines: one organism a line, its genome in the text format `forage genome` reads.
    Result<store::Table> organisms = store::OrganismRows(**s, scope);
    if (!organisms.ok()) return Fail(organisms.status());
    std::string lines;
    for (const store::Row& row : organisms->rows) {
      const OrganismId id = OrganismId::Stored(std::get<int64_t>(row[0]));
      Result<Genome> genome = (*s)->OrganismGenome(id);
      if (!genome.ok()) return Fail(genome.status());
      lines += "{\"organism\": " + id.text() + ", \"genome_hash\": \"" + ContentHash(*genome) +
               "\", \"genome\": " + JsonString(EncodeText(*genome)) + "}\n";
    }
    if (o.out.empty()) {
      std::fwrite(lines.data(), 1, lines.size(), stdout);
      return 0;
    }
    if (Status st = WriteOutputFile(o.out, lines); !st.ok()) return Fail(st);
    std::printf("wrote %s: %zu genome(s)\n", EscapeControl(o.out).c_str(), organisms->rows.size());
    return 0;
  }
  Result<store::Table> table = phylogeny               ? store::PhylogenyRows(**s, scope)
                               : o.what == "table"     ? store::StoredTableRows(**s, o.table, scope)
                               : o.what == "organisms" ? store::OrganismRows(**s, scope)
                               : o.what == "evaluations" ? store::EvaluationExportRows(**s, scope)
                                                         : store::HistoryRows(**s, scope);
  if (!table.ok()) return Fail(table.status());
  const std::string csv = CsvText(*table);
  if (o.out.empty()) {
    std::fwrite(csv.data(), 1, csv.size(), stdout);
    return 0;
  }
  if (Status st = WriteOutputFile(o.out, csv); !st.ok()) return Fail(st);
  std::printf("wrote %s: %zu row(s)\n", EscapeControl(o.out).c_str(), table->rows.size());
  return 0;
}

}  // namespace

void AddExportCommand(CLI::App& app, int* exit_code) {
  auto o = std::make_shared<ExportOptions>();
  CLI::App* command = app.add_subcommand(
      "export",
      "Write a store's phylogeny (ALife standard), organisms, evaluations, history or any stored "
      "table as CSV, or its genomes as JSON lines");
  command
      ->add_option("WHAT", o->what, "phylogeny, organisms, evaluations, history, genomes or table")
      ->required()
      ->check(
          CLI::IsMember({"phylogeny", "organisms", "evaluations", "history", "genomes", "table"}));
  command->add_option("TABLE", o->table,
                      "With 'table': the stored table to write, in key order ('forage tables')");
  command->add_option("--db", o->db, "Lineage store")->capture_default_str();
  command->add_option("--run", o->run, "Only this run");
  command->add_option("--stage", o->stage, "Only this stage (experiment id or name)");
  command->add_option("--format", o->format,
                      "The phylogeny's format: alife (the default) or newick");
  command->add_option("--out", o->out, "File to write (default: standard output)")
      ->check(NonEmptyPath());
  command->callback([o, exit_code] { *exit_code = Run(*o); });
}

}  // namespace forage::cli
