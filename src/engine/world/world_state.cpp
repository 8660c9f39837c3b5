#include "engine/world/world_state.h"

#include <bit>

#include "engine/util/bytes.h"
#include "engine/util/number_format.h"

namespace forage {
namespace {

constexpr uint32_t kMagic = 0x31535746;    // "FWS1"
constexpr uint32_t kMagicV2 = 0x32535746;  // "FWS2": patches and lineages
// Far more than any world holds; a count beyond it is damage, not a world.
constexpr uint64_t kMaxCount = 1u << 24;

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::bit_cast<uint64_t>(a[i]) != std::bit_cast<uint64_t>(b[i])) return false;
  }
  return true;
}

bool SameBits(double a, double b) {
  return std::bit_cast<uint64_t>(a) == std::bit_cast<uint64_t>(b);
}

void Doubles(ByteWriter& w, const std::vector<double>& v) {
  w.U32(static_cast<uint32_t>(v.size()));
  for (double d : v) w.F64(d);
}

bool ReadDoubles(ByteReader& r, std::vector<double>& v) {
  const uint32_t n = r.U32();
  if (r.failed() || n > kMaxCount) return false;
  v.resize(n);
  for (double& d : v) d = r.F64();
  return !r.failed();
}

const char* kBodyValue[] = {"position x",        "position y",         "position z",
                            "quaternion w",      "quaternion x",       "quaternion y",
                            "quaternion z",      "linear velocity x",  "linear velocity y",
                            "linear velocity z", "angular velocity x", "angular velocity y",
                            "angular velocity z"};

std::string Pair(double a, double b) {
  return FormatDouble(a) + " vs " + FormatDouble(b);
}

}  // namespace

bool WorldOrganism::operator==(const WorldOrganism& o) const {
  return id == o.id && parent == o.parent && SameBits(birth.x, o.birth.x) &&
         SameBits(birth.y, o.birth.y) && SameBits(birth.heading, o.birth.heading) &&
         born_step == o.born_step && age_steps == o.age_steps && SameBits(energy, o.energy) &&
         lineage == o.lineage && shuffle == o.shuffle && SameBits(bodies, o.bodies) &&
         SameBits(brain, o.brain);
}

bool WorldState::operator==(const WorldState& o) const {
  return step == o.step && shuffle_state == o.shuffle_state && items_drawn == o.items_drawn &&
         births_drawn == o.births_drawn && next_organism == o.next_organism &&
         patches_drawn == o.patches_drawn && since_census == o.since_census &&
         organisms == o.organisms && items == o.items;
}

std::string EncodeWorldState(const WorldState& s) {
  bool v2 = s.patches_drawn > 0;
  for (const WorldOrganism& o : s.organisms) v2 |= o.lineage != 0 || o.shuffle != 0;
  ByteWriter w;
  w.U32(v2 ? kMagicV2 : kMagic);
  w.U64(s.step);
  w.U32(s.shuffle_state);
  w.U64(s.items_drawn);
  w.U64(s.births_drawn);
  w.U64(s.next_organism);
  w.U64(s.since_census.births);
  w.U64(s.since_census.deaths);
  w.U64(s.since_census.absorptions);
  if (v2) w.U64(s.patches_drawn);
  w.U32(static_cast<uint32_t>(s.organisms.size()));
  for (const WorldOrganism& o : s.organisms) {
    w.U64(o.id);
    w.U64(o.parent);
    w.F64(o.birth.x);
    w.F64(o.birth.y);
    w.F64(o.birth.heading);
    w.U64(o.born_step);
    w.U64(o.age_steps);
    w.F64(o.energy);
    if (v2) {
      w.U8(o.lineage);
      w.U32(o.shuffle);
    }
    Doubles(w, o.bodies);
    Doubles(w, o.brain);
  }
  w.U32(static_cast<uint32_t>(s.items.size()));
  for (const WorldItem& item : s.items) {
    w.U64(item.id);
    w.F64(item.x);
    w.F64(item.y);
    w.U64(item.appeared_step);
    if (v2) w.U64(item.patch);
  }
  return w.Take();
}

Result<WorldState> DecodeWorldState(std::string_view bytes) {
  ByteReader r(bytes);
  auto damaged = [&](const std::string& what) {
    return Status::InvalidInput("world state (" + std::to_string(bytes.size()) +
                                " bytes): " + what + " at byte " + std::to_string(r.offset()));
  };
  const uint32_t magic = r.U32();
  if ((magic != kMagic && magic != kMagicV2) || r.failed())
    return damaged("not a world state (no FWS1 or FWS2 mark)");
  const bool v2 = magic == kMagicV2;
  WorldState s;
  s.step = r.U64();
  s.shuffle_state = r.U32();
  s.items_drawn = r.U64();
  s.births_drawn = r.U64();
  s.next_organism = r.U64();
  s.since_census.births = r.U64();
  s.since_census.deaths = r.U64();
  s.since_census.absorptions = r.U64();
  if (v2) s.patches_drawn = r.U64();
  const uint32_t organisms = r.U32();
  if (r.failed() || organisms > kMaxCount) return damaged("a cut header or an organism count");
  for (uint32_t i = 0; i < organisms; ++i) {
    WorldOrganism o;
    o.id = r.U64();
    o.parent = r.U64();
    o.birth.x = r.F64();
    o.birth.y = r.F64();
    o.birth.heading = r.F64();
    o.born_step = r.U64();
    o.age_steps = r.U64();
    o.energy = r.F64();
    if (v2) {
      o.lineage = r.U8();
      o.shuffle = r.U32();
    }
    if (o.lineage > 1) return damaged("organism " + std::to_string(o.id) + " has lineage > 1");
    if (!ReadDoubles(r, o.bodies) || !ReadDoubles(r, o.brain))
      return damaged("organism " + std::to_string(i) + " is cut short");
    if (o.bodies.empty() || o.bodies.size() % Creature::kStatePerBody != 0)
      return damaged("organism " + std::to_string(o.id) + " has a partial body state");
    if (!s.organisms.empty() && o.id <= s.organisms.back().id)
      return damaged("organism " + std::to_string(o.id) + " is out of id order");
    s.organisms.push_back(std::move(o));
  }
  const uint32_t items = r.U32();
  if (r.failed() || items > kMaxCount) return damaged("a cut item count");
  for (uint32_t i = 0; i < items; ++i) {
    WorldItem item;
    item.id = r.U64();
    item.x = r.F64();
    item.y = r.F64();
    item.appeared_step = r.U64();
    if (v2) item.patch = r.U64();
    if (r.failed()) return damaged("item " + std::to_string(i) + " is cut short");
    s.items.push_back(item);
  }
  if (!r.AtEnd()) return damaged("bytes after the last item");
  return s;
}

std::string FirstDifference(const WorldState& e, const WorldState& a) {
  auto number = [](const char* what, uint64_t x, uint64_t y) -> std::string {
    return x == y ? "" : std::string(what) + " " + std::to_string(x) + " vs " + std::to_string(y);
  };
  for (const std::string& d :
       {number("step", e.step, a.step), number("shuffle state", e.shuffle_state, a.shuffle_state),
        number("items drawn", e.items_drawn, a.items_drawn),
        number("births drawn", e.births_drawn, a.births_drawn),
        number("next organism id", e.next_organism, a.next_organism),
        number("patches drawn", e.patches_drawn, a.patches_drawn),
        number("organism count", e.organisms.size(), a.organisms.size()),
        number("item count", e.items.size(), a.items.size())}) {
    if (!d.empty()) return d;
  }
  for (size_t i = 0; i < e.organisms.size(); ++i) {
    const WorldOrganism& x = e.organisms[i];
    const WorldOrganism& y = a.organisms[i];
    const std::string who = "organism " + std::to_string(x.id);
    if (x.id != y.id)
      return "organism " + std::to_string(i) + "'s id " + std::to_string(x.id) + " vs " +
             std::to_string(y.id);
    if (!SameBits(x.energy, y.energy)) return who + ": energy " + Pair(x.energy, y.energy);
    if (x.shuffle != y.shuffle)
      return who + ": " + number("island shuffle state", x.shuffle, y.shuffle);
    if (x.lineage != y.lineage) return who + ": " + number("lineage", x.lineage, y.lineage);
    if (x.age_steps != y.age_steps)
      return who + ": " + number("age in steps", x.age_steps, y.age_steps);
    if (x.bodies.size() != y.bodies.size())
      return who + ": " + number("body values", x.bodies.size(), y.bodies.size());
    for (size_t k = 0; k < x.bodies.size(); ++k) {
      if (!SameBits(x.bodies[k], y.bodies[k])) {
        return who + ": block " + std::to_string(k / Creature::kStatePerBody) + "'s " +
               kBodyValue[k % Creature::kStatePerBody] + " " + Pair(x.bodies[k], y.bodies[k]);
      }
    }
    if (x.brain.size() != y.brain.size())
      return who + ": " + number("brain values", x.brain.size(), y.brain.size());
    for (size_t k = 0; k < x.brain.size(); ++k) {
      if (!SameBits(x.brain[k], y.brain[k]))
        return who + ": brain value " + std::to_string(k) + " " + Pair(x.brain[k], y.brain[k]);
    }
    if (!(x == y)) return who + ": its birth (parent, place or step)";
  }
  for (size_t i = 0; i < e.items.size(); ++i) {
    if (!(e.items[i] == a.items[i])) return "food item " + std::to_string(e.items[i].id);
  }
  if (!(e.since_census == a.since_census)) return "the census counters";
  return "";
}

}  // namespace forage
