// Checkpoints as the store keeps them (schema 14): the first 2 bytes of each 64-bit checkpoint
// in new rows, all 8 in rows stored before, each row rendered by the simulations view at its own
// width, and replay's full-width checkpoints compared with either.
#include <gtest/gtest.h>

#include "store/migrated_memory_store.h"
#include "store/sqlite.h"
#include "store/store_rows.h"

namespace forage::store {
namespace {

const std::vector<uint64_t> kTwo = {0x0123456789abcdefULL, 0xfedcba9876543210ULL};

TEST(ShortCheckpoints, TextHoldsTheFirstBytesOfEach) {
  EXPECT_EQ(CheckpointsText(kTwo, CheckpointWidth::kStored), "[\"0123\", \"fedc\"]");
  EXPECT_EQ(CheckpointsText(kTwo, CheckpointWidth::kFull),
            "[\"0123456789abcdef\", \"fedcba9876543210\"]");
  EXPECT_EQ(CheckpointsText({}, CheckpointWidth::kStored), "[]");
}

TEST(ShortCheckpoints, FullReplayedCheckpointsAgreeWithEitherWidth) {
  const std::string full = CheckpointsText(kTwo, CheckpointWidth::kFull);
  EXPECT_TRUE(CheckpointsAgree(full, "[\"0123\", \"fedc\"]"));
  EXPECT_TRUE(CheckpointsAgree(full, full));
  EXPECT_TRUE(CheckpointsAgree("[]", "[]"));
  EXPECT_FALSE(CheckpointsAgree(full, "[\"0123\", \"fedd\"]"));            // a later one differs
  EXPECT_FALSE(CheckpointsAgree(full, "[\"0123\"]"));                      // fewer stored
  EXPECT_FALSE(CheckpointsAgree(full, "[\"0123\", \"fedc\", \"0000\"]"));  // more stored
  EXPECT_FALSE(CheckpointsAgree("[\"01\", \"fe\"]", "[\"0123\", \"fedc\"]"));  // narrower
  EXPECT_FALSE(CheckpointsAgree(full, "[\"0123456789abcdef\", \"fedcba9876543211\"]"));
}

class StoredCheckpoints : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<Database> db = test::MigratedMemoryStore();
    ASSERT_TRUE(db.ok()) << db.status().message();
    db_.emplace(std::move(db).value());
  }

  // Inserts simulation `sim` with `checkpoints` through the view, as the writer and merge do
  // (foreign keys are off on this connection: no evaluation row is needed).
  Status Insert(int sim, const std::string& checkpoints) {
    Result<Statement> s = db_->Prepare(
        "INSERT INTO simulations (run_id, generation, organism_id, sim, direction, foods, "
        "foods_absorbed, steps, w_l, w_s, w_r, w, log_w, outcome, diverged_at_step, "
        "trajectory_hash, checkpoints, end_reason) VALUES (1, 0, 1, ?, 0, '[]', 0, 10, 0, '[]', "
        "0, 0, 0, 'completed', 0, '00000000000000aa', ?, '')");
    if (!s.ok()) return s.status();
    s->Bind(1, int64_t{sim}).Bind(2, checkpoints);
    return s->Run();
  }

  std::string Query(const std::string& sql) {
    Result<Statement> s = db_->Prepare(sql);
    EXPECT_TRUE(s.ok()) << s.status().message();
    if (!s.ok()) return "<error>";
    Result<bool> row = s->Step();
    EXPECT_TRUE(row.ok() && *row) << sql;
    return row.ok() && *row ? s->Text(0) : "<none>";
  }

  std::optional<Database> db_;
};

TEST_F(StoredCheckpoints, NewRowsKeepTwoBytesAndRenderAsWritten) {
  const std::string text = CheckpointsText(kTwo, CheckpointWidth::kStored);
  ASSERT_TRUE(Insert(0, text).ok());
  EXPECT_EQ(Query("SELECT hex(checkpoints) || ' ' || checkpoint_bytes FROM simulation_rows"),
            "0123FEDC 2");
  EXPECT_EQ(Query("SELECT checkpoints FROM simulations"), text);
}

TEST_F(StoredCheckpoints, FullWidthRowsKeepEightBytesAndRenderAsWritten) {
  // A row of a store made before schema 14, as merge copies it.
  const std::string text = CheckpointsText(kTwo, CheckpointWidth::kFull);
  ASSERT_TRUE(Insert(0, text).ok());
  EXPECT_EQ(Query("SELECT length(checkpoints) || ' ' || checkpoint_bytes FROM simulation_rows"),
            "16 8");
  EXPECT_EQ(Query("SELECT checkpoints FROM simulations"), text);
}

TEST_F(StoredCheckpoints, NoCheckpointsRenderAsAnEmptyList) {
  ASSERT_TRUE(Insert(0, "[]").ok());
  EXPECT_EQ(Query("SELECT checkpoints FROM simulations"), "[]");
}

TEST_F(StoredCheckpoints, MixedOrOddWidthsAreRefused) {
  const Status mixed = Insert(0, "[\"0123\", \"fedcba9876543210\"]");
  EXPECT_FALSE(mixed.ok());
  EXPECT_NE(mixed.message().find("checkpoints of unequal widths"), std::string::npos)
      << mixed.message();
  EXPECT_FALSE(Insert(1, "[\"012345\", \"fedcba\"]").ok());  // 3 bytes: neither 2 nor 8
  EXPECT_EQ(Query("SELECT count(*) FROM simulation_rows"), "0");
}

}  // namespace
}  // namespace forage::store
