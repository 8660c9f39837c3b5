// The genomes of the compact layout (schema version 10): each genome once, by integer id, as
// a zstd frame whose prefix is the canonical bytes of up to two earlier genomes, its parents'
// as the writer chooses them. A child differs from its parents by a few mutations or by where
// a crossover cut, so its frame holds little more than that difference: about 60 bytes instead
// of 1 KB. Unpacking a genome unpacks its references first, and theirs, each once: the genomes
// read are its closure. A genome is stored against references only while its closure stays
// within kMaxUnpackReads genomes, so reading any genome is a bounded number of point lookups
// however long the lineage (relatives share most of their closures).
//
// What identifies a genome is the XXH3-128 hash of its canonical bytes (genome_codec.h), never
// the frame: every unpacked genome is checked against its hash, so a damaged frame or a wrong
// reference is an error, not another genome.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "store/sqlite.h"

namespace forage::store {

inline constexpr int kMaxUnpackReads = 64;

// The zstd frame (magicless, no checksum or sizes: the row keeps the size and the hash) of
// `bytes` against `prefix`, and back. Deterministic for one zstd version; the frames are not
// part of what seals or replay compare, the canonical bytes are.
std::string PackGenomeBytes(std::string_view bytes, std::string_view prefix);
Result<std::string> UnpackGenomeBytes(std::string_view frame, size_t size, std::string_view prefix);

// 16 bytes from the 32 lowercase hex digits of a content hash, and back.
Result<std::string> HashBytes(std::string_view hex);

// The genome_rows table of one store, with a cache of the genomes it packed or unpacked last
// (a generation's parents are the genomes of the generations just before it).
class GenomeRows {
 public:
  explicit GenomeRows(Database& db) : db_(db) {}

  // The id of the genome with these canonical bytes. New bytes are stored as genome `id`, the
  // id of the organism that carries them first, so that a genome's id depends on the lineage
  // alone, never on which run committed first; packed against the genomes `parent1` and
  // `parent2` (ids, 0 for none) as far as kMaxUnpackReads allows.
  Result<int64_t> Add(std::string_view bytes, int64_t id, int64_t parent1, int64_t parent2);
  // The id of the genome with this content hash (32 hex digits), if stored.
  Result<std::optional<int64_t>> Find(std::string_view hash_hex);
  // The canonical bytes of genome `id`, checked against its hash.
  Result<std::string> Bytes(int64_t id);
  // The genome an organism carries.
  Result<std::optional<int64_t>> OfOrganism(int64_t organism);

 private:
  struct Unpacked {
    std::string bytes;
    std::vector<int64_t> closure;  // the genomes unpacking it reads, itself included; sorted
  };
  // Statements prepared once per GenomeRows: a cold read runs up to kMaxUnpackReads lookups.
  enum Query { kSelect, kFind, kOfOrganism, kInsert, kQueries };
  Result<Statement*> Prepared(Query which, const char* sql);
  static Result<std::optional<int64_t>> OneInteger(Statement& s);
  Result<const Unpacked*> Load(int64_t id, int depth);
  Status Insert(int64_t id, const std::string& hash, size_t size, int64_t reference1,
                int64_t reference2, size_t reads, const std::string& frame);
  void Remember(int64_t id, Unpacked u);

  Database& db_;
  std::optional<Statement> statements_[kQueries];
  std::unordered_map<int64_t, Unpacked> cache_;
};

// The genome of one birth: the organism, its canonical bytes and its parents' genome ids.
struct BornGenome {
  int64_t organism = 0;
  std::string bytes;
  int64_t parent1 = 0, parent2 = 0;  // genome ids, 0 for none
};

// Stores the genomes of one generation's births, in order, the way every writer does (the
// writer, merge and migration alike, so that they store the same rows): random genomes share
// their layout, so each random genome after the first is packed against the first. Returns
// each birth's genome id.
Result<std::vector<int64_t>> AddBirthGenomes(GenomeRows& rows,
                                             const std::vector<BornGenome>& births);

// Stores organisms' genomes handed over one by one in organism id order, a generation's births
// at a time (AddBirthGenomes), which is how the writer, merge and migration all store them.
// A parent's genome is the one stored for it through this batcher, else (when `parents_in_store`)
// the one organism_rows names, else none.
class BirthGenomeBatcher {
 public:
  BirthGenomeBatcher(GenomeRows& rows, bool parents_in_store)
      : rows_(rows), parents_in_store_(parents_in_store) {}
  // parent1, parent2: organism ids, 0 for none.
  Status Add(int64_t run, int64_t generation, int64_t organism, int64_t parent1, int64_t parent2,
             std::string bytes);
  // Stores the last generation's births.
  Status Finish();

 private:
  Result<int64_t> GenomeOf(int64_t organism);

  GenomeRows& rows_;
  bool parents_in_store_;
  std::pair<int64_t, int64_t> batch_of_ = {-1, -1};  // (run, generation)
  std::vector<BornGenome> batch_;
  std::unordered_map<int64_t, int64_t> genome_of_;  // organism -> genome id
};

// The canonical bytes of the genome `organism` carries, checked against its hash, from a store
// of the compact layout (through `rows`) or of the previous one (its genomes table).
Result<std::string> OrganismGenomeBytes(Database& db, GenomeRows& rows, int64_t organism,
                                        bool compact);

}  // namespace forage::store
