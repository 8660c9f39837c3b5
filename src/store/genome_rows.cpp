#include "store/genome_rows.h"

#include <zstd.h>

#include <algorithm>
#include <iterator>
#include <memory>

#include "engine/util/hex.h"

namespace forage::store {
namespace {

// Measured on the demo store's crossover children against both parents (bytes, time): level 3
// 56.6 B in 2.9 us, 6 52.2 B in 7 us, 9 52.1 B in 53 us, 19 52.6 B in 213 us.
constexpr int kPackLevel = 6;
// The cache holds a few generations of a large population; it is emptied when full.
constexpr size_t kCacheLimit = 8192;

struct CompressorDeleter {
  void operator()(ZSTD_CCtx* c) const { ZSTD_freeCCtx(c); }
};
struct DecompressorDeleter {
  void operator()(ZSTD_DCtx* d) const { ZSTD_freeDCtx(d); }
};

ZSTD_CCtx* Compressor() {
  thread_local std::unique_ptr<ZSTD_CCtx, CompressorDeleter> c(ZSTD_createCCtx());
  return c.get();
}

ZSTD_DCtx* Decompressor() {
  thread_local std::unique_ptr<ZSTD_DCtx, DecompressorDeleter> d(ZSTD_createDCtx());
  return d.get();
}

}  // namespace

std::string PackGenomeBytes(std::string_view bytes, std::string_view prefix) {
  ZSTD_CCtx* c = Compressor();
  ZSTD_CCtx_reset(c, ZSTD_reset_session_and_parameters);
  ZSTD_CCtx_setParameter(c, ZSTD_c_compressionLevel, kPackLevel);
  ZSTD_CCtx_setParameter(c, ZSTD_c_contentSizeFlag, 0);
  ZSTD_CCtx_setParameter(c, ZSTD_c_checksumFlag, 0);
  ZSTD_CCtx_setParameter(c, ZSTD_c_dictIDFlag, 0);
  if (!prefix.empty()) ZSTD_CCtx_refPrefix(c, prefix.data(), prefix.size());
  std::string frame(ZSTD_compressBound(bytes.size()), '\0');
  const size_t n = ZSTD_compress2(c, frame.data(), frame.size(), bytes.data(), bytes.size());
  // Only a too-small buffer makes zstd fail here, and compressBound rules that out.
  frame.resize(ZSTD_isError(n) ? 0 : n);
  return frame;
}

Result<std::string> UnpackGenomeBytes(std::string_view frame, size_t size,
                                      std::string_view prefix) {
  ZSTD_DCtx* d = Decompressor();
  ZSTD_DCtx_reset(d, ZSTD_reset_session_and_parameters);
  if (!prefix.empty()) ZSTD_DCtx_refPrefix(d, prefix.data(), prefix.size());
  // One byte of room more than expected, so that a frame longer than its row says is seen.
  std::string bytes(size + 1, '\0');
  const size_t n = ZSTD_decompressDCtx(d, bytes.data(), bytes.size(), frame.data(), frame.size());
  if (ZSTD_isError(n)) {
    return Status::InvalidInput(std::string("the stored frame does not unpack (zstd: ") +
                                ZSTD_getErrorName(n) + ")");
  }
  if (n != size) {
    return Status::InvalidInput("the stored frame unpacks to " + std::to_string(n) +
                                " bytes, its row says " + std::to_string(size));
  }
  bytes.resize(n);
  return bytes;
}

Result<std::string> HashBytes(std::string_view hex) {
  std::optional<std::string> bytes = BytesOfHex(hex);
  if (hex.size() != 32 || !bytes) {
    return Status::InvalidInput("'" + std::string(hex.substr(0, 40)) +
                                "': a genome hash is 32 lowercase hex digits");
  }
  return *bytes;
}

namespace {

std::vector<int64_t> Union(const std::vector<int64_t>& a, const std::vector<int64_t>& b) {
  std::vector<int64_t> out;
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

}  // namespace

Result<Statement*> GenomeRows::Prepared(Query which, const char* sql) {
  std::optional<Statement>& slot = statements_[which];
  if (!slot) {
    Result<Statement> s = db_.Prepare(sql);
    if (!s.ok()) return s.status();
    slot.emplace(std::move(s).value());
  }
  return &*slot;
}

Result<std::optional<int64_t>> GenomeRows::OneInteger(Statement& s) {
  Result<bool> row = s.Step();
  std::optional<int64_t> value;
  if (row.ok() && *row) value = s.Int(0);
  s.Reset();
  if (!row.ok()) return row.status();
  return value;
}

void GenomeRows::Remember(int64_t id, Unpacked u) {
  if (cache_.size() >= kCacheLimit) cache_.clear();
  cache_[id] = std::move(u);
}

Result<const GenomeRows::Unpacked*> GenomeRows::Load(int64_t id, int depth) {
  if (auto found = cache_.find(id); found != cache_.end()) return &found->second;
  const std::string name = "genome " + std::to_string(id);
  if (depth > kMaxUnpackReads) {
    return Status::InvalidInput(name + ": its references go deeper than " +
                                std::to_string(kMaxUnpackReads) + " genomes");
  }
  Result<Statement*> s = Prepared(
      kSelect,
      "SELECT hash, size, reference1, reference2, reads, data FROM genome_rows WHERE id = ?");
  if (!s.ok()) return s.status();
  (*s)->Bind(1, id);
  Result<bool> row = (*s)->Step();
  if (!row.ok()) return row.status();
  if (!*row) return Status::NotFound("no " + name + " in the store");
  const std::string hash = (*s)->Blob(0);
  const int64_t size = (*s)->Int(1);
  const int64_t refs[2] = {(*s)->IsNull(2) ? 0 : (*s)->Int(2), (*s)->IsNull(3) ? 0 : (*s)->Int(3)};
  const int64_t reads = (*s)->Int(4);
  const std::string frame = (*s)->Blob(5);
  (*s)->Reset();  // before the references are loaded through the same statement
  std::string prefix;
  std::vector<int64_t> closure = {id};
  for (int r : {1, 0}) {  // the frame's prefix: reference2's bytes, then reference1's
    if (refs[r] == 0) continue;
    if (refs[r] >= id || refs[r] < 0) {
      return Status::InvalidInput(name + ": its reference " + std::to_string(refs[r]) +
                                  " is not an earlier genome");
    }
    Result<const Unpacked*> ref = Load(refs[r], depth + 1);
    if (!ref.ok()) return ref.status().WithContext(name);
    prefix += (*ref)->bytes;
    closure = Union(closure, (*ref)->closure);
  }
  if (size < 0 || size > (1 << 26)) {
    return Status::InvalidInput(name + ": an impossible size " + std::to_string(size));
  }
  Result<std::string> bytes = UnpackGenomeBytes(frame, static_cast<size_t>(size), prefix);
  if (!bytes.ok()) return bytes.status().WithContext(name);
  if (hash.size() != 16 || Xxh128Hex(*bytes) != HexBytes(hash)) {
    return Status::InvalidInput(name + ": its bytes hash to " + Xxh128Hex(*bytes) +
                                ", its row says " + HexBytes(hash));
  }
  if (static_cast<size_t>(reads) != closure.size()) {
    return Status::InvalidInput(name + ": its row says unpacking it reads " +
                                std::to_string(reads) + " genome(s), it reads " +
                                std::to_string(closure.size()));
  }
  Remember(id, {std::move(bytes).value(), std::move(closure)});
  return &cache_.at(id);
}

Result<std::string> GenomeRows::Bytes(int64_t id) {
  Result<const Unpacked*> u = Load(id, 1);
  if (!u.ok()) return u.status();
  return (*u)->bytes;
}

Result<std::optional<int64_t>> GenomeRows::Find(std::string_view hash_hex) {
  Result<std::string> hash = HashBytes(hash_hex);
  if (!hash.ok()) return hash.status();
  Result<Statement*> s = Prepared(kFind, "SELECT id FROM genome_rows WHERE hash = ?");
  if (!s.ok()) return s.status();
  (*s)->BindBlob(1, hash->data(), hash->size());
  return OneInteger(**s);
}

Result<std::optional<int64_t>> GenomeRows::OfOrganism(int64_t organism) {
  Result<Statement*> s = Prepared(kOfOrganism, "SELECT genome_id FROM organism_rows WHERE id = ?");
  if (!s.ok()) return s.status();
  (*s)->Bind(1, organism);
  return OneInteger(**s);
}

Status GenomeRows::Insert(int64_t id, const std::string& hash, size_t size, int64_t reference1,
                          int64_t reference2, size_t reads, const std::string& frame) {
  Result<Statement*> s =
      Prepared(kInsert,
               "INSERT INTO genome_rows (id, hash, size, reference1, reference2, reads, data) "
               "VALUES (?, ?, ?, ?, ?, ?, ?)");
  if (!s.ok()) return s.status();
  Statement& insert = **s;
  insert.Bind(1, id).BindBlob(2, hash.data(), hash.size()).Bind(3, static_cast<int64_t>(size));
  insert.BindOptional(4, reference1 ? std::optional<int64_t>(reference1) : std::nullopt);
  insert.BindOptional(5, reference2 ? std::optional<int64_t>(reference2) : std::nullopt);
  insert.Bind(6, static_cast<int64_t>(reads)).BindBlob(7, frame.data(), frame.size());
  return insert.Run();
}

Result<int64_t> GenomeRows::Add(std::string_view bytes, int64_t id, int64_t parent1,
                                int64_t parent2) {
  const std::string hex = Xxh128Hex(bytes);
  Result<std::optional<int64_t>> found = Find(hex);
  if (!found.ok()) return found.status();
  if (*found) return **found;
  if (parent2 == parent1) parent2 = 0;
  if ((parent1 != 0 && parent1 >= id) || (parent2 != 0 && parent2 >= id)) {
    return Status::Internal("genome " + std::to_string(id) +
                            " would be packed against a later one");
  }
  // The richest prefix whose unpacking stays within kMaxUnpackReads: both parents, else the
  // first, else the second, else none. Copies, as loading one may empty the cache.
  std::optional<Unpacked> p[2];
  const int64_t ids[2] = {parent1, parent2};
  for (int i = 0; i < 2; ++i) {
    if (ids[i] == 0) continue;
    Result<const Unpacked*> u = Load(ids[i], 1);
    if (!u.ok()) return u.status();
    p[i] = **u;
  }
  // A closure stays sorted with the new id at its end: references are always earlier genomes.
  int64_t ref1 = 0, ref2 = 0;
  std::vector<int64_t> closure;
  std::string prefix;
  if (p[0] && p[1]) {
    std::vector<int64_t> both = Union(p[0]->closure, p[1]->closure);
    if (both.size() + 1 <= kMaxUnpackReads) {
      ref1 = parent1, ref2 = parent2, closure = std::move(both);
      prefix = p[1]->bytes + p[0]->bytes;
    }
  }
  for (int i = 0; i < 2 && ref1 == 0; ++i) {
    if (p[i] && p[i]->closure.size() + 1 <= kMaxUnpackReads) {
      ref1 = ids[i], closure = p[i]->closure;
      prefix = p[i]->bytes;
    }
  }
  closure.push_back(id);
  const std::string frame = PackGenomeBytes(bytes, prefix);
  if (frame.empty()) return Status::Internal("zstd could not pack a genome");
  Result<std::string> hash = HashBytes(hex);
  if (!hash.ok()) return hash.status();
  if (Status s = Insert(id, *hash, bytes.size(), ref1, ref2, closure.size(), frame); !s.ok())
    return s;
  Remember(id, {std::string(bytes), std::move(closure)});
  return id;
}

Result<std::vector<int64_t>> AddBirthGenomes(GenomeRows& rows,
                                             const std::vector<BornGenome>& births) {
  std::vector<int64_t> ids;
  int64_t first_random = 0;
  for (const BornGenome& b : births) {
    const bool random = b.parent1 == 0 && b.parent2 == 0;
    // A parent's genome first stored by a later organism (another run in flight grew it
    // first) cannot be a reference: references point back. It is only a packing hint.
    const auto earlier = [&](int64_t genome) { return genome < b.organism ? genome : 0; };
    Result<int64_t> id = rows.Add(b.bytes, b.organism, random ? first_random : earlier(b.parent1),
                                  earlier(b.parent2));
    if (!id.ok()) return id.status();
    if (random && first_random == 0) first_random = *id;
    ids.push_back(*id);
  }
  return ids;
}

Result<int64_t> BirthGenomeBatcher::GenomeOf(int64_t organism) {
  if (organism == 0) return int64_t{0};
  if (auto found = genome_of_.find(organism); found != genome_of_.end()) return found->second;
  if (!parents_in_store_) return int64_t{0};
  Result<std::optional<int64_t>> stored = rows_.OfOrganism(organism);
  if (!stored.ok()) return stored.status();
  return stored->value_or(0);
}

Status BirthGenomeBatcher::Add(int64_t run, int64_t generation, int64_t organism, int64_t parent1,
                               int64_t parent2, std::string bytes) {
  if (std::make_pair(run, generation) != batch_of_) {
    if (Status s = Finish(); !s.ok()) return s;
    batch_of_ = {run, generation};
  }
  // Parents are born in earlier generations, so their genomes are stored already.
  Result<int64_t> p1 = GenomeOf(parent1);
  if (!p1.ok()) return p1.status();
  Result<int64_t> p2 = GenomeOf(parent2);
  if (!p2.ok()) return p2.status();
  batch_.push_back({organism, std::move(bytes), *p1, *p2});
  return Status::Ok();
}

Status BirthGenomeBatcher::Finish() {
  Result<std::vector<int64_t>> ids = AddBirthGenomes(rows_, batch_);
  if (!ids.ok()) return ids.status();
  for (size_t i = 0; i < batch_.size(); ++i) genome_of_[batch_[i].organism] = (*ids)[i];
  batch_.clear();
  return Status::Ok();
}

Result<std::string> OrganismGenomeBytes(Database& db, GenomeRows& rows, int64_t organism,
                                        bool compact) {
  if (compact) {
    Result<std::optional<int64_t>> id = rows.OfOrganism(organism);
    if (!id.ok()) return id.status();
    if (!*id) return Status::NotFound("no organism " + std::to_string(organism));
    Result<std::string> bytes = rows.Bytes(**id);
    if (!bytes.ok()) return bytes.status().WithContext("organism " + std::to_string(organism));
    return bytes;
  }
  Result<Statement> s = db.Prepare(
      "SELECT g.bytes, o.genome_hash FROM organisms o LEFT JOIN genomes g ON g.hash = "
      "o.genome_hash WHERE o.id = ?");
  if (!s.ok()) return s.status();
  s->Bind(1, organism);
  Result<bool> row = s->Step();
  if (!row.ok()) return row.status();
  if (!*row) return Status::NotFound("no organism " + std::to_string(organism));
  if (s->IsNull(0)) {
    return Status::InvalidInput("organism " + std::to_string(organism) + ": its genome " +
                                s->Text(1) + " is not stored");
  }
  const std::string bytes = s->Blob(0);
  if (Xxh128Hex(bytes) != s->Text(1)) {
    return Status::InvalidInput("organism " + std::to_string(organism) +
                                ": the genome bytes do not match their hash " + s->Text(1));
  }
  return bytes;
}

}  // namespace forage::store
