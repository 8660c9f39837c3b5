// The compact layout's genome table: every genome comes back bit for bit however it was
// packed, unpacking stays within its bound, damage is caught, and the views of a migrated
// store show exactly what the previous layout's tables held.
#include "store/genome_rows.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/variation.h"
#include "engine/util/hex.h"
#include "store/lineage_store.h"
#include "store/migrations.h"
#include "store/scratch_folder.h"
#include "store/store_access.h"
#include "store/store_queries.h"

namespace forage::store {
namespace {

std::string Bytes(const Genome& g) {
  const std::vector<uint8_t> b = EncodeBinary(g);
  return std::string(reinterpret_cast<const char*>(b.data()), b.size());
}

Database Fresh() {
  Result<Database> db = Database::Open(":memory:", Database::Access::kReadWriteCreate);
  EXPECT_TRUE(db.ok());
  EXPECT_TRUE(Migrate(*db).ok());
  return std::move(db).value();
}

// A lineage of `count` genomes as evolution makes them: 100 random ones, then children of
// recent ones by mutation, crossover and grafting. Ids are organism ids (gaps where a child
// repeats its parent). Returns id -> canonical bytes.
std::map<int64_t, std::string> Lineage(GenomeRows& rows, int count, uint64_t seed) {
  const Description& d = DefaultDescription();
  RandomStream stream(seed, Purpose::kTest);
  std::map<int64_t, std::string> stored;
  std::vector<std::pair<int64_t, Genome>> recent;
  std::vector<BornGenome> batch;
  for (int64_t organism = 1; organism <= 100; ++organism) {
    Genome g = RandomGenome(d, stream);
    batch.push_back({organism, Bytes(g), 0, 0});
    recent.push_back({organism, std::move(g)});
  }
  Result<std::vector<int64_t>> ids = AddBirthGenomes(rows, batch);
  EXPECT_TRUE(ids.ok()) << ids.status().message();
  for (size_t i = 0; i < batch.size(); ++i) stored[(*ids)[i]] = batch[i].bytes;
  for (int64_t organism = 101; organism <= count; ++organism) {
    const size_t a = stream.NextU64() % recent.size(), b = stream.NextU64() % recent.size();
    const auto& [id_a, first] = recent[recent.size() - 1 - a % 100];
    const auto& [id_b, second] = recent[recent.size() - 1 - b % 100];
    Genome child;
    int64_t p2 = 0;
    switch (organism % 3) {
      case 0:
        child = first;
        break;
      case 1:
        child = Crossover(first, second, d, stream).child;
        p2 = id_b;
        break;
      default:
        child = Graft(first, second, d, stream).child;
        p2 = id_b;
        break;
    }
    (void)Mutate(child, d, stream);
    const std::string bytes = Bytes(child);
    Result<int64_t> id = rows.Add(bytes, organism, id_a, p2);
    EXPECT_TRUE(id.ok()) << id.status().message();
    if (!id.ok()) break;
    stored[*id] = bytes;
    recent.push_back({*id, std::move(child)});
  }
  return stored;
}

std::string Dump(Database& db, const std::string& sql) {
  Result<Table> t = Collect(db, sql, {});
  EXPECT_TRUE(t.ok()) << t.status().message();
  if (!t.ok()) return "<error>";
  std::string out;
  for (const Row& row : t->rows) {
    for (const Value& v : row) out += Show(v) + "|";
    out += "\n";
  }
  return out;
}

TEST(GenomeRows, ThousandsOfGenomesComeBackBitForBitFromAColdReader) {
  Database db = Fresh();
  GenomeRows writer(db);
  const std::map<int64_t, std::string> stored = Lineage(writer, 3000, 11);
  ASSERT_GT(stored.size(), 2500u);
  GenomeRows reader(db);  // nothing cached: every genome unpacked through its references
  for (const auto& [id, bytes] : stored) {
    Result<std::string> back = reader.Bytes(id);
    ASSERT_TRUE(back.ok()) << back.status().message();
    ASSERT_EQ(*back, bytes) << "genome " << id;
    Result<Genome> g = DecodeBinary(*back, "test");
    ASSERT_TRUE(g.ok());
    Result<std::optional<int64_t>> found = reader.Find(ContentHash(*g));
    ASSERT_TRUE(found.ok() && *found);
    EXPECT_EQ(**found, id);
  }
  // Random genomes, a generation's worth at a time, as the writer stores them.
  RandomStream stream(17, Purpose::kTest);
  std::map<int64_t, std::string> random;
  for (int64_t generation = 0; generation < 20; ++generation) {
    std::vector<BornGenome> batch;
    for (int64_t i = 0; i < 100; ++i) {
      const int64_t organism = 10000 + generation * 100 + i;
      batch.push_back({organism, Bytes(RandomGenome(DefaultDescription(), stream)), 0, 0});
    }
    Result<std::vector<int64_t>> ids = AddBirthGenomes(writer, batch);
    ASSERT_TRUE(ids.ok()) << ids.status().message();
    for (size_t i = 0; i < batch.size(); ++i) random[(*ids)[i]] = batch[i].bytes;
  }
  GenomeRows again(db);
  for (const auto& [id, bytes] : random) {
    Result<std::string> back = again.Bytes(id);
    ASSERT_TRUE(back.ok()) << back.status().message();
    ASSERT_EQ(*back, bytes) << "genome " << id;
  }
  EXPECT_EQ(*db.QueryInt("SELECT COUNT(*) FROM genome_rows WHERE id >= 10000"), 2000);
  // Bounded unpacking, and the point of it all: children cost a small part of their bytes.
  EXPECT_EQ(*db.QueryInt("SELECT COUNT(*) FROM genome_rows WHERE reads > 64 OR reads < 1"), 0);
  EXPECT_EQ(*db.QueryInt("SELECT MAX(reads) FROM genome_rows"), 64);
  const int64_t packed =
      *db.QueryInt("SELECT SUM(length(data)) FROM genome_rows WHERE id BETWEEN 101 AND 9999");
  const int64_t whole =
      *db.QueryInt("SELECT SUM(size) FROM genome_rows WHERE id BETWEEN 101 AND 9999");
  EXPECT_LT(packed * 5, whole) << packed << " bytes packed for " << whole;
}

TEST(GenomeRows, TheSameLineageIsStoredAsTheSameRows) {
  Database a = Fresh(), b = Fresh();
  GenomeRows rows_a(a), rows_b(b);
  Lineage(rows_a, 600, 5);
  Lineage(rows_b, 600, 5);
  const std::string sql =
      "SELECT id, hex(hash), size, reference1, reference2, reads, hex(data) "
      "FROM genome_rows ORDER BY id";
  EXPECT_EQ(Dump(a, sql), Dump(b, sql));
  EXPECT_FALSE(Dump(a, sql).empty());
}

TEST(GenomeRows, AGenomeAlreadyStoredKeepsItsRowAndId) {
  Database db = Fresh();
  GenomeRows rows(db);
  RandomStream stream(3, Purpose::kTest);
  const Genome g = RandomGenome(DefaultDescription(), stream);
  Result<int64_t> first = rows.Add(Bytes(g), 7, 0, 0);
  Result<int64_t> again = rows.Add(Bytes(g), 9, 0, 0);
  ASSERT_TRUE(first.ok() && again.ok());
  EXPECT_EQ(*first, 7);
  EXPECT_EQ(*again, 7);
  EXPECT_EQ(*db.QueryInt("SELECT COUNT(*) FROM genome_rows"), 1);
  // A reference must be an earlier genome: a later one would make a cycle possible.
  const Genome h = RandomGenome(DefaultDescription(), stream);
  EXPECT_FALSE(rows.Add(Bytes(h), 5, 7, 0).ok());
}

// Runs in flight commit in turn, and run ids order organism ids: a parent's genome may have been
// stored first by an organism of a later run (two runs seeded with the same organism grow the
// same mutants). Such a child is packed without that reference, never refused.
TEST(GenomeRows, AParentGenomeFirstStoredByALaterOrganismIsNotAReference) {
  Database db = Fresh();
  GenomeRows rows(db);
  RandomStream stream(5, Purpose::kTest);
  const Genome parent = RandomGenome(DefaultDescription(), stream);
  const Genome other = RandomGenome(DefaultDescription(), stream);
  Genome child = parent;
  child.nodes[0].size[0] *= 0.75;
  ASSERT_TRUE(rows.Add(Bytes(other), 3, 0, 0).ok());
  ASSERT_TRUE(rows.Add(Bytes(parent), 500, 0, 0).ok());  // the later run's organism 500
  Result<std::vector<int64_t>> ids =
      AddBirthGenomes(rows, {{40, Bytes(child), 500, 3}, {41, Bytes(child), 500, 0}});
  ASSERT_TRUE(ids.ok()) << ids.status().message();
  EXPECT_EQ((*ids)[0], 40);
  EXPECT_EQ((*ids)[1], 40);
  EXPECT_EQ(*db.QueryInt("SELECT COALESCE(reference1, 0) FROM genome_rows WHERE id = 40"), 3);
  GenomeRows cold(db);
  Result<std::string> back = cold.Bytes(40);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(*back, Bytes(child));
}

// Damage to any part of a packed genome is an error naming it, never another genome.
TEST(GenomeRows, DamageIsCaughtAndNamed) {
  struct Case {
    const char* name;
    const char* sql;  // on genome 150, a child packed against its parents
    const char* expected;
  };
  const Case cases[] = {
      {"a byte of the frame",
       "UPDATE genome_rows SET data = CAST(substr(data, 1, length(data) - 2) || x'5a' || "
       "substr(data, length(data)) AS BLOB) WHERE id = 150",
       "genome 150"},
      {"a cut frame", "UPDATE genome_rows SET data = substr(data, 1, 5) WHERE id = 150",
       "genome 150: the stored frame"},
      {"another reference",
       "UPDATE genome_rows SET reference1 = (SELECT MIN(id) FROM genome_rows WHERE id <> "
       "reference1) WHERE id = 150",
       "genome 150"},
      {"a later reference", "UPDATE genome_rows SET reference1 = 151 WHERE id = 150",
       "is not an earlier genome"},
      {"the size", "UPDATE genome_rows SET size = size + 1 WHERE id = 150", "its row says"},
      {"the hash", "UPDATE genome_rows SET hash = zeroblob(16) WHERE id = 150", "hash to"},
      {"the count of reads", "UPDATE genome_rows SET reads = reads + 1 WHERE id = 150",
       "its row says unpacking it reads"},
  };
  for (const Case& c : cases) {
    Database db = Fresh();
    GenomeRows writer(db);
    Lineage(writer, 300, 2);
    ASSERT_TRUE(
        db.Execute(
              "DROP TRIGGER genome_rows_append_only_update; PRAGMA ignore_check_constraints = ON")
            .ok());
    ASSERT_TRUE(db.Execute(c.sql).ok()) << c.name;
    GenomeRows reader(db);
    Result<std::string> bytes = reader.Bytes(150);
    ASSERT_FALSE(bytes.ok()) << c.name;
    EXPECT_NE(bytes.status().message().find(c.expected), std::string::npos)
        << c.name << ": " << bytes.status().message();
  }
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The logical tables the previous layout stored, as every query reads them.
const char* const kLogicalTables[] = {"experiments", "runs",       "organisms",       "mutations",
                                      "generations", "population", "evaluations",     "simulations",
                                      "selections",  "run_ends",   "seals",           "maps",
                                      "map_cells",   "knockouts",  "knockout_results"};

std::string Rows(Database& db, const std::string& table) {
  Result<Table> info = Collect(db, "SELECT COUNT(*) FROM pragma_table_info('" + table + "')", {});
  EXPECT_TRUE(info.ok());
  std::string order = "1";
  for (int64_t c = 2; c <= std::get<int64_t>(info->rows[0][0]); ++c)
    order += ", " + std::to_string(c);
  return Dump(db, "SELECT * FROM " + table + " ORDER BY " + order);
}

TEST(CompactLayout, AMigratedStoreShowsThePreviousLayoutsRowsUnchanged) {
  const std::string previous = test::ScratchPath("genome_rows_test", "previous.db");
  const std::string migrated = test::ScratchPath("genome_rows_test", "migrated.db");
  {
    Result<Database> db = Database::Open(previous, Database::Access::kReadWriteCreate);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE(
        db->Execute(ReadFile(std::string(FORAGE_SOURCE_DIR) + "/tests/data/engine3-store.sql"))
            .ok());
    // The fixture has no maps or knockouts: rows in the previous layout's form, so that their
    // hashes are converted too.
    ASSERT_TRUE(
        db->Execute("INSERT INTO maps VALUES (1, 5, 'map', 2, 1.5, 0.5, 0.3, 0, 0, 3, "
                    "'00112233445566778899aabbccddeeff');"
                    "INSERT INTO map_cells VALUES (1, 0, -1.5, 2.25, 0.125, 1, 3.5, 0, "
                    "'0123456789abcdef'), (1, 1, 1.5, 2.25, 0.0, 0, 0.0, 1, 'fedcba9876543210');"
                    "INSERT INTO knockouts VALUES (1, 5, 77, 3, 'ab', 12.5, 1, "
                    "'00000000000000ff');"
                    "INSERT INTO knockout_results VALUES (1, 0, 'neuron', 3, 1, 'sum', 4.25, 0, "
                    "'1111111111111111'), (1, 1, 'food sensors', NULL, NULL, NULL, 0.5, 0, "
                    "'ffffffffffffffff')")
            .ok());
  }
  std::ofstream(migrated, std::ios::binary) << ReadFile(previous);
  {
    Result<std::unique_ptr<LineageStore>> s =
        LineageStore::Open(migrated, LineageStore::Mode::kMigrate);
    ASSERT_TRUE(s.ok()) << s.status().message();
  }
  Result<Database> before = Database::Open(previous, Database::Access::kReadOnly);
  Result<Database> after = Database::Open(migrated, Database::Access::kReadOnly);
  ASSERT_TRUE(before.ok() && after.ok());
  EXPECT_EQ(*after->QueryInt("PRAGMA user_version"), CurrentSchemaVersion());
  for (const char* table : kLogicalTables) {
    const std::string rows = Rows(*before, table);
    EXPECT_EQ(Rows(*after, table), rows) << table;
    EXPECT_FALSE(rows.empty()) << table;
  }
  // Every genome the previous layout held, unpacked from the compact one.
  GenomeRows genomes(*after);
  Result<Statement> old = before->Prepare("SELECT hash, bytes FROM genomes ORDER BY hash");
  ASSERT_TRUE(old.ok());
  int compared = 0;
  while (*old->Step()) {
    const std::string hash = old->Text(0);
    Result<std::optional<int64_t>> id = genomes.Find(hash);
    ASSERT_TRUE(id.ok() && *id) << hash;
    Result<std::string> bytes = genomes.Bytes(**id);
    ASSERT_TRUE(bytes.ok()) << bytes.status().message();
    EXPECT_EQ(*bytes, old->Blob(1)) << hash;
    ++compared;
  }
  EXPECT_EQ(compared, *after->QueryInt("SELECT COUNT(*) FROM genome_rows"));
  EXPECT_GT(compared, 0);
  // Migrating seals what the previous store had not sealed (the rows added above), and keeps
  // every seal it had.
  EXPECT_EQ(*after->QueryInt("SELECT COUNT(*) FROM record_seals"),
            *before->QueryInt("SELECT COUNT(*) FROM record_seals") + 2);
  // The views have the previous tables' columns, in their order.
  for (const char* table : kLogicalTables) {
    const std::string columns = "SELECT name FROM pragma_table_info('" + std::string(table) + "')";
    EXPECT_EQ(Dump(*after, columns), Dump(*before, columns)) << table;
  }
}

}  // namespace
}  // namespace forage::store
