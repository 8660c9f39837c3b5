#include "store/verify.h"

#include <map>
#include <set>

#include "engine/genome/genome_codec.h"
#include "engine/rng/distributions.h"
#include "store/replay.h"
#include "store/seals.h"
#include "store/store_queries.h"

namespace forage::store {
namespace {

void Add(VerifyReport& report, const std::string& what, size_t problems_before) {
  report.checked.push_back(what +
                           (report.problems.size() == problems_before ? ": ok" : ": PROBLEMS"));
}

}  // namespace

Result<VerifyReport> Verify(LineageStore& store, uint32_t replay_per_generation, uint64_t seed,
                            unsigned threads) {
  VerifyReport report;
  Database& db = store.db();

  size_t before = report.problems.size();
  Result<Table> integrity = Collect(db, "PRAGMA integrity_check", {});
  if (!integrity.ok()) {
    report.problems.push_back("integrity check could not run: " + integrity.status().message());
  } else {
    for (const Row& row : integrity->rows) {
      const std::string line = std::get<std::string>(row[0]);
      if (line != "ok") report.problems.push_back("SQLite integrity check: " + line);
    }
  }
  Add(report, "SQLite integrity check", before);

  before = report.problems.size();
  Result<Table> fk = Collect(db, "PRAGMA foreign_key_check", {});
  if (fk.ok()) {
    for (const Row& row : fk->rows) {
      report.problems.push_back("table " + Show(row[0]) + " row " + Show(row[1]) +
                                " refers to a missing row of " + Show(row[2]));
    }
  }
  Result<Table> parents = Collect(
      db,
      "SELECT id, parent1, parent2 FROM organisms o WHERE "
      "(parent1 IS NOT NULL AND NOT EXISTS (SELECT 1 FROM organisms p WHERE p.id = o.parent1)) OR "
      "(parent2 IS NOT NULL AND NOT EXISTS (SELECT 1 FROM organisms p WHERE p.id = o.parent2))",
      {});
  if (parents.ok()) {
    for (const Row& row : parents->rows) {
      report.problems.push_back("organisms row id " + Show(row[0]) + ": a parent (" + Show(row[1]) +
                                ", " + Show(row[2]) + ") is not in the store");
    }
  }
  Add(report, "every reference resolves", before);

  before = report.problems.size();
  Result<Statement> genomes = db.Prepare("SELECT hash, bytes FROM genomes ORDER BY hash");
  if (!genomes.ok()) return genomes.status();
  size_t genome_count = 0;
  for (;;) {
    Result<bool> row = genomes->Step();
    if (!row.ok()) return row.status();
    if (!*row) break;
    ++genome_count;
    const std::string hash = genomes->Text(0);
    Result<Genome> g = DecodeBinary(genomes->Blob(1), "genome " + hash);
    if (!g.ok()) {
      report.problems.push_back("genomes row hash " + hash +
                                ": the bytes do not decode: " + g.status().message());
    } else if (ContentHash(*g) != hash) {
      report.problems.push_back("genomes row hash " + hash + ": the bytes hash to " +
                                ContentHash(*g));
    }
  }
  Add(report, std::to_string(genome_count) + " genome(s) match their hashes", before);

  Result<std::vector<RunInfo>> runs = store.Runs();
  if (!runs.ok()) return runs.status();
  for (const RunInfo& run : *runs) {
    const std::string name = "run " + std::to_string(run.id);
    before = report.problems.size();
    Result<Table> gens = Collect(
        db, "SELECT generation FROM generations WHERE run_id = ? ORDER BY generation", {run.id});
    if (!gens.ok()) return gens.status();
    for (size_t i = 0; i < gens->rows.size(); ++i) {
      if (std::get<int64_t>(gens->rows[i][0]) != static_cast<int64_t>(i)) {
        report.problems.push_back(name + ": generation " + std::to_string(i) +
                                  " is missing (next stored: " + Show(gens->rows[i][0]) + ")");
        break;
      }
    }
    Result<std::string> text = store.ExperimentConfigText(run.experiment_id);
    Result<ExperimentConfig> config = text.ok() ? ParseExperimentConfig(*text, "stored config")
                                                : Result<ExperimentConfig>(text.status());
    if (!config.ok()) {
      report.problems.push_back(
          name + ": its experiment's config does not parse: " + config.status().message());
      continue;
    }
    Result<Table> sizes = Collect(
        db,
        "SELECT g.generation, (SELECT COUNT(*) FROM population p WHERE p.run_id = g.run_id AND "
        "p.generation = g.generation) FROM generations g WHERE g.run_id = ? ORDER BY 1",
        {run.id});
    if (sizes.ok()) {
      for (const Row& row : sizes->rows) {
        if (std::get<int64_t>(row[1]) != config->population) {
          report.problems.push_back(name + ", generation " + Show(row[0]) + ": population has " +
                                    Show(row[1]) + " slot(s), the config says " +
                                    std::to_string(config->population));
        }
      }
    }
    Result<Table> unborn = Collect(db,
                                   "SELECT o.id, o.birth_generation, o.birth_slot FROM organisms o "
                                   "WHERE o.run_id = ? AND NOT EXISTS "
                                   "(SELECT 1 FROM population p WHERE p.run_id = o.run_id AND "
                                   "p.generation = o.birth_generation "
                                   "AND p.slot = o.birth_slot AND p.organism_id = o.id)",
                                   {run.id});
    if (unborn.ok()) {
      for (const Row& row : unborn->rows) {
        report.problems.push_back("organisms row id " + Show(row[0]) +
                                  ": not in the population of its birth generation " +
                                  Show(row[1]) + " at slot " + Show(row[2]));
      }
    }
    Result<Table> strangers = Collect(
        db,
        "SELECT p.generation, p.slot, p.organism_id FROM population p LEFT JOIN organisms o ON "
        "o.id = p.organism_id WHERE p.run_id = ? AND (o.id IS NULL OR o.run_id <> p.run_id OR "
        "o.birth_generation > p.generation)",
        {run.id});
    if (strangers.ok()) {
      for (const Row& row : strangers->rows) {
        report.problems.push_back(name + ", generation " + Show(row[0]) + ", slot " + Show(row[1]) +
                                  ": organism " + Show(row[2]) +
                                  " was not born in this run before this generation");
      }
    }
    Add(report,
        name + ": contiguous generations, full populations, every organism born once in its slot",
        before);

    // The seal chain.
    before = report.problems.size();
    const int64_t commits = run.last_generation + 1 + (run.ended ? 1 : 0);
    Result<Table> seals = Collect(
        db, "SELECT commit_index, tables, chain FROM seals WHERE run_id = ? ORDER BY commit_index",
        {run.id});
    if (!seals.ok()) return seals.status();
    std::string chain;
    for (int64_t c = 0; c < commits; ++c) {
      const Row* stored = nullptr;
      for (const Row& row : seals->rows) {
        if (std::get<int64_t>(row[0]) == c) stored = &row;
      }
      Result<Seal> seal = ComputeSeal(db, run.id, c, chain);
      if (!seal.ok()) return seal.status();
      const std::string commit = name + ", commit " + std::to_string(c) + " (" +
                                 (c == 0 ? std::string("creation of generation 0")
                                         : "evaluation of generation " + std::to_string(c - 1) +
                                               ", births of generation " + std::to_string(c)) +
                                 ")";
      if (stored == nullptr) {
        report.problems.push_back(commit + ": no seal (a commit was lost or never sealed)");
        chain = seal->chain;
        continue;
      }
      const std::string stored_tables = std::get<std::string>((*stored)[1]);
      if (stored_tables != seal->tables) {
        std::string which;
        size_t a = 0, b = 0;
        while (a < stored_tables.size() && b < seal->tables.size()) {
          const size_t ea = stored_tables.find(';', a), eb = seal->tables.find(';', b);
          const std::string sa = stored_tables.substr(a, ea - a),
                            sb = seal->tables.substr(b, eb - b);
          if (sa != sb) which += (which.empty() ? "" : ", ") + sb.substr(0, sb.find('='));
          a = ea + 1;
          b = eb + 1;
        }
        report.problems.push_back(commit + ": the stored rows of " + which +
                                  " differ from what was sealed");
      } else if (std::get<std::string>((*stored)[2]) != seal->chain) {
        report.problems.push_back(
            commit + ": the seal chain breaks here (an earlier commit was altered or lost)");
      }
      chain = std::get<std::string>((*stored)[2]);
    }
    if (static_cast<int64_t>(seals->rows.size()) > commits) {
      report.problems.push_back(name + ": " + std::to_string(seals->rows.size()) + " seals for " +
                                std::to_string(commits) + " commits (a generation is missing)");
    }
    Add(report, name + ": seal chain over " + std::to_string(commits) + " commit(s)", before);

    if (replay_per_generation == 0) continue;
    before = report.problems.size();
    size_t replayed = 0;
    for (int64_t g = 0; g <= run.last_generation; ++g) {
      Result<Table> evaluated = Collect(db,
                                        "SELECT organism_id FROM evaluations WHERE run_id = ? AND "
                                        "generation = ? ORDER BY organism_id",
                                        {run.id, g});
      if (!evaluated.ok()) return evaluated.status();
      std::vector<int64_t> ids;
      for (const Row& row : evaluated->rows) ids.push_back(std::get<int64_t>(row[0]));
      RandomStream pick(seed, Purpose::kValidation, static_cast<uint64_t>(run.id),
                        static_cast<uint64_t>(g));
      for (uint32_t k = 0; k < replay_per_generation && !ids.empty(); ++k) {
        const auto i =
            static_cast<size_t>(UniformInt(pick, 0, static_cast<int64_t>(ids.size()) - 1));
        Result<ReplayReport> r = ReplayOrganism(store, ids[i], g, threads);
        if (!r.ok()) {
          report.problems.push_back(r.status().message());
        } else {
          for (const std::string& line : r->lines) {
            if (line.find("differs") != std::string::npos) report.problems.push_back(line);
          }
        }
        ids.erase(ids.begin() + static_cast<long>(i));
        ++replayed;
      }
    }
    Add(report, name + ": " + std::to_string(replayed) + " evaluation(s) re-simulated bit for bit",
        before);
  }
  return report;
}

}  // namespace forage::store
