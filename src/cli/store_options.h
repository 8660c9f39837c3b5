// What the store commands share: their options, the --db option, and opening a store to read.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "run/evolution_driver.h"
#include "store/lineage_store.h"

namespace forage::cli::store_command {

struct StoreOptions {
  std::string db = "lineage.db";
  bool json = false;
  bool csv = false;
  std::string data;  // CSV of what a plot draws
  std::string config_file;
  std::string seed, repeats, generations, population, threads = "0";
  std::string id, run, sql, generation, replay_count = "0", verify_seed = "1";
  std::string stage, validation_seed = "2012", plot;
  std::string figure_size, dpi;     // --size WxH, --dpi N of a --plot figure
  std::string shard;                // evolve --shard I/N
  std::vector<std::string> shards;  // merge SHARD...
  bool genome_text = false;
  double time_limit = 10.0;
  bool world = false;         // history --world
  std::string world_seconds;  // resume --seconds: extends worlds
};

void AddDb(CLI::App* cmd, StoreOptions& o);
Result<std::unique_ptr<store::LineageStore>> OpenForReading(const StoreOptions& o);
// "I/N": the repeats r with r mod N == I (evolve --shard, merge).
Result<run::Shard> ParseShard(const std::string& text);

}  // namespace forage::cli::store_command
