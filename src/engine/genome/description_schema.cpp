#include "engine/genome/description_schema.h"

#include <numbers>

#include "engine/genome/genome.h"
#include "engine/genome/limits.h"
#include "engine/util/number_format.h"

namespace forage {

namespace {

FieldSpec Real(std::string name, double bound_lo, double bound_hi, bool positive = false) {
  FieldSpec f;
  f.name = std::move(name);
  f.kind = FieldKind::kReal;
  f.bound_lo = bound_lo;
  f.bound_hi = bound_hi;
  f.positive = positive;
  return f;
}

FieldSpec Int(std::string name, double bound_lo, double bound_hi) {
  FieldSpec f = Real(std::move(name), bound_lo, bound_hi);
  f.kind = FieldKind::kInt;
  return f;
}

FieldSpec Choice(std::string name, std::vector<std::string> options) {
  FieldSpec f;
  f.name = std::move(name);
  f.kind = FieldKind::kChoice;
  f.options = std::move(options);
  return f;
}

PartSpec Part(std::string name, std::vector<FieldSpec> fields) {
  PartSpec p;
  p.name = std::move(name);
  p.fields = std::move(fields);
  return p;
}

constexpr double kPi = std::numbers::pi;
constexpr double kMaxWeight = 1e6;

std::vector<FieldSpec> ReferenceFields() {
  return {Real("weight", -kMaxWeight, kMaxWeight), Choice("kind", EnumNames<SourceKind>()),
          Choice("scope", EnumNames<Scope>())};
}

}  // namespace

Description EmptyDescription() {
  Description d;
  d.node = Part("node", {Real("size_x", 0, 100, true), Real("size_y", 0, 100, true),
                         Real("size_z", 0, 100, true), Choice("joint", EnumNames<JointType>()),
                         Real("dof0_min", -kPi, kPi), Real("dof0_max", -kPi, kPi),
                         Real("dof1_min", -kPi, kPi), Real("dof1_max", -kPi, kPi),
                         Int("recursion", 1, limits::kMaxRecursion)});
  d.connection =
      Part("connection", {Choice("face", EnumNames<Face>()), Real("u", -1, 1), Real("v", -1, 1),
                          Real("orientation", -kPi, kPi), Real("scale", 0, 10, true),
                          Choice("reflect", {"no", "yes"}), Choice("terminal", {"no", "yes"})});
  d.neuron = Part("neuron", {});
  d.global = Part("global", {});
  d.input = Part("input", ReferenceFields());
  d.effector = Part("effector", ReferenceFields());
  return d;
}

PartSpec* FindPart(Description& d, std::string_view name) {
  for (PartSpec* p : {&d.node, &d.connection, &d.neuron, &d.global, &d.input, &d.effector}) {
    if (p->name == name) return p;
  }
  return nullptr;
}

std::array<const PartSpec*, 6> AllParts(const Description& d) {
  return {&d.node, &d.connection, &d.neuron, &d.global, &d.input, &d.effector};
}

bool HasCount(const PartSpec& part) {
  return part.name != "effector";
}

int64_t MinCount(const PartSpec& part) {
  return part.name == "node" || part.name == "input" ? 1 : 0;
}

int64_t HardLimit(const PartSpec& part) {
  if (part.name == "node") return limits::kMaxNodes;
  if (part.name == "connection") return limits::kMaxConnectionsPerNode;
  if (part.name == "neuron") return limits::kMaxNeuronsPerNode;
  if (part.name == "global") return limits::kMaxGlobalNeurons;
  if (part.name == "input") return limits::kMaxInputsPerNeuron;
  return 0;
}

Status CheckFieldRange(const FieldSpec& f) {
  if (f.kind == FieldKind::kChoice) return Status::Ok();
  if (f.positive && f.lo <= 0) {
    return Status::InvalidInput(
        "field '" + f.name + "' must be positive, but its range starts at " + FormatDouble(f.lo));
  }
  if (f.lo < f.bound_lo || f.hi > f.bound_hi) {
    return Status::InvalidInput("range " + FormatDouble(f.lo) + ".." + FormatDouble(f.hi) +
                                " of field '" + f.name + "' leaves the engine's bounds " +
                                FormatDouble(f.bound_lo) + ".." + FormatDouble(f.bound_hi));
  }
  return Status::Ok();
}

Status CheckPartConsistency(const PartSpec& part) {
  if (!HasCount(part)) return Status::Ok();
  if (part.limit == 0) {
    return Status::InvalidInput("part '" + part.name + "' needs 'limit N'");
  }
  if (part.count_hi == 0 && MinCount(part) > 0) {
    return Status::InvalidInput("part '" + part.name + "' needs 'count LO..HI'");
  }
  if (part.count_hi > part.limit) {
    return Status::InvalidInput("part '" + part.name + "': initial count up to " +
                                std::to_string(part.count_hi) + " exceeds its limit " +
                                std::to_string(part.limit));
  }
  return Status::Ok();
}

Status CheckCrossFieldRules(const Description& d) {
  for (const char* dof : {"dof0", "dof1"}) {
    const FieldSpec& lo = d.node.field(std::string(dof) + "_min");
    const FieldSpec& hi = d.node.field(std::string(dof) + "_max");
    if (lo.hi > hi.lo) {
      return Status::InvalidInput(std::to_string(lo.line) + ": " + dof + "_min can reach " +
                                  FormatDouble(lo.hi) + ", above the lowest " + dof + "_max " +
                                  FormatDouble(hi.lo) +
                                  " (a joint's minimum must never exceed its maximum)");
    }
  }
  for (const NeuronTypeSpec& spec : d.neuron_types) {
    for (const FieldSpec& param : spec.params) {
      const bool positive_only = param.name == "period" || param.name == "tau";
      const bool unit_only = param.name == "rate";
      if ((positive_only && param.lo <= 0) || (unit_only && (param.lo < 0 || param.hi > 1))) {
        return Status::InvalidInput(std::to_string(param.line) + ": parameter '" + param.name +
                                    "' of " + std::string(Info(spec.type).name) + " must lie in " +
                                    (positive_only ? "(0, inf)" : "[0, 1]"));
      }
      if (param.hi - param.lo > 1e12 || param.lo < -1e6 || param.hi > 1e6) {
        return Status::InvalidInput(std::to_string(param.line) + ": parameter '" + param.name +
                                    "' must stay within [-1e6, 1e6]");
      }
    }
  }
  return Status::Ok();
}

}  // namespace forage
