#include "cli/store_options.h"

#include "cli/arguments.h"

namespace forage::cli::store_command {

void AddDb(CLI::App* cmd, StoreOptions& o) {
  cmd->add_option("--db", o.db, "Lineage store file")->check(NonEmptyPath())->capture_default_str();
}

Result<std::unique_ptr<store::LineageStore>> OpenForReading(const StoreOptions& o) {
  return store::LineageStore::Open(o.db, store::LineageStore::Mode::kRead);
}

Result<run::Shard> ParseShard(const std::string& text) {
  if (text.empty()) return run::Shard{};
  const size_t slash = text.find('/');
  const auto bad = [&] {
    return Status::InvalidInput("--shard: '" + text +
                                "' is not I/N with 0 <= I < N (for example 0/4 ... 3/4)");
  };
  if (slash == std::string::npos) return bad();
  Result<uint64_t> index = Integer("--shard", text.substr(0, slash), 0, 1000000);
  Result<uint64_t> count = Integer("--shard", text.substr(slash + 1), 1, 1000000);
  if (!index.ok() || !count.ok() || *index >= *count) return bad();
  return run::Shard{static_cast<uint32_t>(*index), static_cast<uint32_t>(*count), true};
}

}  // namespace forage::cli::store_command
