#include "engine/world/world_epoch_codec.h"

#include <map>

#include "engine/genome/genome_codec.h"
#include "engine/genome/neuron_type.h"
#include "engine/util/bytes.h"

namespace forage {
namespace {

constexpr uint32_t kJobMagic = 0x314A5746;      // "FWJ1"
constexpr uint32_t kOutcomeMagic = 0x314F5746;  // "FWO1"
constexpr uint8_t kLastEventKind = static_cast<uint8_t>(EventKind::kRepair);

void WriteGenome(ByteWriter& w, const Genome& genome) {
  const std::vector<uint8_t> bytes = EncodeBinary(genome);
  w.Text(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

Result<std::shared_ptr<const Genome>> ReadGenome(ByteReader& r, const std::string& what) {
  const std::string bytes = r.Text();
  if (r.failed()) return Status::InvalidInput(what + ": cut short");
  Result<Genome> g = DecodeBinary(bytes, what);
  if (!g.ok()) return g.status();
  return std::make_shared<const Genome>(std::move(g).value());
}

void WritePlace(ByteWriter& w, const Placement& p) {
  w.F64(p.x);
  w.F64(p.y);
  w.F64(p.heading);
}

Placement ReadPlace(ByteReader& r) {
  Placement p;
  p.x = r.F64();
  p.y = r.F64();
  p.heading = r.F64();
  return p;
}

void WriteCounters(ByteWriter& w, const CensusCounters& c) {
  w.U64(c.births);
  w.U64(c.deaths);
  w.U64(c.absorptions);
}

CensusCounters ReadCounters(ByteReader& r) {
  CensusCounters c;
  c.births = r.U64();
  c.deaths = r.U64();
  c.absorptions = r.U64();
  return c;
}

void WriteItem(ByteWriter& w, const WorldItem& i) {
  w.U64(i.id);
  w.F64(i.x);
  w.F64(i.y);
  w.U64(i.appeared_step);
  w.U64(i.patch);
}

WorldItem ReadItem(ByteReader& r) {
  WorldItem i;
  i.id = r.U64();
  i.x = r.F64();
  i.y = r.F64();
  i.appeared_step = r.U64();
  i.patch = r.U64();
  return i;
}

Status Malformed(const char* what, const ByteReader& r) {
  return Status::InvalidInput(std::string(what) + ": malformed at byte " +
                              std::to_string(r.offset()));
}

}  // namespace

Result<WorldSetup> WorldSetupFromTexts(const std::string& config_text,
                                       const std::string& description_text,
                                       const std::string& where) {
  Result<WorldConfig> config = ParseWorldConfig(config_text, where + ": stored config");
  if (!config.ok()) return config.status();
  WorldSetup setup;
  setup.config = std::move(config).value();
  UnknownControllersAllowed reading;  // a plugin's controller: found when the world is built
  Result<Description> description =
      ParseDescription(description_text, where + ": stored description");
  if (!description.ok()) return description.status();
  setup.description = std::move(description).value();
  setup.growth = GrowthOptions::FromDescription(setup.description);
  return setup;
}

std::string EncodeWorldEpochJob(const WorldEpochJob& job) {
  ByteWriter w;
  w.U32(kJobMagic);
  w.Text(job.config_text);
  w.Text(job.description_text);
  w.Text(EncodeWorldState(job.start));
  // Clones share a genome: each distinct one travels once, and organisms name it by index.
  std::map<const Genome*, uint32_t> index;
  std::vector<const Genome*> genomes;
  std::vector<uint32_t> of_organism;
  for (const WorldOrganism& o : job.start.organisms) {
    auto [at, added] = index.emplace(o.genome.get(), static_cast<uint32_t>(genomes.size()));
    if (added) genomes.push_back(o.genome.get());
    of_organism.push_back(at->second);
  }
  w.U32(static_cast<uint32_t>(genomes.size()));
  for (const Genome* g : genomes) WriteGenome(w, *g);
  for (uint32_t i : of_organism) w.U32(i);
  return w.Take();
}

Result<WorldEpochJob> DecodeWorldEpochJob(std::string_view bytes) {
  ByteReader r(bytes);
  if (r.U32() != kJobMagic) return Status::InvalidInput("world epoch job: not one (bad magic)");
  WorldEpochJob job;
  job.config_text = r.Text();
  job.description_text = r.Text();
  const std::string state = r.Text();
  if (r.failed()) return Malformed("world epoch job", r);
  Result<WorldState> start = DecodeWorldState(state);
  if (!start.ok()) return start.status().WithContext("world epoch job");
  job.start = std::move(start).value();
  std::vector<std::shared_ptr<const Genome>> genomes(r.Count(4));
  for (size_t i = 0; i < genomes.size() && !r.failed(); ++i) {
    Result<std::shared_ptr<const Genome>> g = ReadGenome(r, "world epoch job genome");
    if (!g.ok()) return g.status();
    genomes[i] = std::move(g).value();
  }
  for (WorldOrganism& o : job.start.organisms) {
    const uint32_t i = r.U32();
    if (r.failed() || i >= genomes.size()) return Malformed("world epoch job", r);
    o.genome = genomes[i];
  }
  if (r.failed() || !r.AtEnd()) return Malformed("world epoch job", r);
  return job;
}

std::string EncodeWorldEpochOutcome(const WorldEpochOutcome& outcome) {
  const WorldEvents& e = outcome.events;
  ByteWriter w;
  w.U32(kOutcomeMagic);
  w.U32(static_cast<uint32_t>(e.births.size()));
  for (const WorldBirth& b : e.births) {
    w.U64(b.organism);
    w.U64(b.parent);
    w.U64(b.seeded_from);
    w.U8(b.lineage);
    w.U64(b.step);
    WritePlace(w, b.place);
    w.F64(b.energy);
    w.U64(b.key.root_seed);
    w.U64(static_cast<uint64_t>(b.key.purpose));
    w.U64(b.key.id0);
    w.U64(b.key.id1);
    w.U64(b.key.id2);
    w.U32(static_cast<uint32_t>(b.mutations.size()));
    for (const MutationEvent& m : b.mutations) {
      w.Text(m.site);
      w.U8(static_cast<uint8_t>(m.kind));
      w.Text(m.old_value);
      w.Text(m.new_value);
    }
    WriteGenome(w, *b.genome);
  }
  w.U32(static_cast<uint32_t>(e.deaths.size()));
  for (const WorldDeath& d : e.deaths) {
    w.U64(d.organism);
    w.U64(d.step);
    w.Text(d.cause);
    w.F64(d.energy);
    w.U64(d.age_steps);
  }
  w.U32(static_cast<uint32_t>(e.appearances.size()));
  for (const WorldItem& i : e.appearances) WriteItem(w, i);
  w.U32(static_cast<uint32_t>(e.absorptions.size()));
  for (const WorldAbsorption& a : e.absorptions) {
    w.U64(a.item);
    w.U64(a.organism);
    w.U64(a.step);
    w.F64(a.energy_after);
  }
  w.U32(static_cast<uint32_t>(e.censuses.size()));
  for (const WorldCensus& c : e.censuses) {
    w.U64(c.step);
    w.U64(c.population);
    w.F64(c.energy);
    WriteCounters(w, c.counts);
    w.U64(c.items);
  }
  w.Text(EncodeWorldState(outcome.reached));
  return w.Take();
}

Result<WorldEpochOutcome> DecodeWorldEpochOutcome(std::string_view bytes) {
  ByteReader r(bytes);
  if (r.U32() != kOutcomeMagic)
    return Status::InvalidInput("world epoch outcome: not one (bad magic)");
  WorldEpochOutcome out;
  WorldEvents& e = out.events;
  // The smallest encoding of each kind bounds its count by what is left.
  e.births.resize(r.Count(8 * 14 + 1));
  for (WorldBirth& b : e.births) {
    if (r.failed()) break;
    b.organism = r.U64();
    b.parent = r.U64();
    b.seeded_from = r.U64();
    b.lineage = r.U8();
    b.step = r.U64();
    b.place = ReadPlace(r);
    b.energy = r.F64();
    b.key.root_seed = r.U64();
    b.key.purpose = static_cast<Purpose>(r.U64());
    b.key.id0 = r.U64();
    b.key.id1 = r.U64();
    b.key.id2 = r.U64();
    b.mutations.resize(r.Count(13));
    for (MutationEvent& m : b.mutations) {
      m.site = r.Text();
      const uint8_t kind = r.U8();
      if (kind > kLastEventKind) return Malformed("world epoch outcome", r);
      m.kind = static_cast<EventKind>(kind);
      m.old_value = r.Text();
      m.new_value = r.Text();
    }
    if (r.failed()) break;
    Result<std::shared_ptr<const Genome>> g = ReadGenome(r, "world epoch outcome genome");
    if (!g.ok()) return g.status();
    b.genome = std::move(g).value();
  }
  e.deaths.resize(r.Count(8 * 4 + 4));
  for (WorldDeath& d : e.deaths) {
    d.organism = r.U64();
    d.step = r.U64();
    d.cause = r.Text();
    d.energy = r.F64();
    d.age_steps = r.U64();
  }
  e.appearances.resize(r.Count(8 * 5));
  for (WorldItem& i : e.appearances) i = ReadItem(r);
  e.absorptions.resize(r.Count(8 * 4));
  for (WorldAbsorption& a : e.absorptions) {
    a.item = r.U64();
    a.organism = r.U64();
    a.step = r.U64();
    a.energy_after = r.F64();
  }
  e.censuses.resize(r.Count(8 * 7));
  for (WorldCensus& c : e.censuses) {
    c.step = r.U64();
    c.population = r.U64();
    c.energy = r.F64();
    c.counts = ReadCounters(r);
    c.items = r.U64();
  }
  const std::string state = r.Text();
  if (r.failed() || !r.AtEnd()) return Malformed("world epoch outcome", r);
  Result<WorldState> reached = DecodeWorldState(state);
  if (!reached.ok()) return reached.status().WithContext("world epoch outcome");
  out.reached = std::move(reached).value();
  return out;
}

Result<WorldEpochOutcome> RunWorldEpochJob(const WorldEpochJob& job, unsigned threads) {
  Result<WorldSetup> setup =
      WorldSetupFromTexts(job.config_text, job.description_text, "world epoch job");
  if (!setup.ok()) return setup.status();
  setup->threads = threads;
  WorldEpochOutcome out;
  Result<WorldState> reached = RunEpoch(*setup, job.start, out.events);
  if (!reached.ok()) return reached.status();
  out.reached = std::move(reached).value();
  return out;
}

}  // namespace forage
