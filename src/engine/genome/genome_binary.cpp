#include <cstring>

#include <xxhash.h>

#include "engine/genome/genome_check.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/limits.h"

namespace forage {
namespace {

class Writer {
 public:
  void U8(uint8_t v) { bytes_.push_back(v); }
  void U32(uint32_t v) {
    for (int i = 0; i < 4; ++i) bytes_.push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  void F64(double v) {
    uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<uint8_t>(bits >> (8 * i)));
  }
  void Input(const forage::Input& in) {
    U8(static_cast<uint8_t>(in.kind));
    U8(static_cast<uint8_t>(in.scope));
    U32(in.branch);
    U32(in.index);
    F64(in.weight);
  }
  void Neuron(const forage::Neuron& n) {
    U8(static_cast<uint8_t>(n.type));
    U8(static_cast<uint8_t>(n.params.size()));
    for (double p : n.params) F64(p);
    U32(static_cast<uint32_t>(n.inputs.size()));
    for (const forage::Input& in : n.inputs) Input(in);
  }
  std::vector<uint8_t> Take() { return std::move(bytes_); }

 private:
  std::vector<uint8_t> bytes_;
};

class Reader {
 public:
  Reader(std::string_view bytes, std::string_view source) : bytes_(bytes), source_(source) {}

  Status error() const { return error_; }
  bool failed() const { return !error_.ok(); }
  size_t offset() const { return pos_; }
  bool AtEnd() const { return pos_ == bytes_.size(); }

  uint8_t U8(const char* what) {
    if (!Need(1, what)) return 0;
    return static_cast<uint8_t>(bytes_[pos_++]);
  }
  uint32_t U32(const char* what) {
    if (!Need(4, what)) return 0;
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= static_cast<uint32_t>(static_cast<uint8_t>(bytes_[pos_++])) << (8 * i);
    return v;
  }
  double F64(const char* what) {
    if (!Need(8, what)) return 0;
    uint64_t bits = 0;
    for (int i = 0; i < 8; ++i)
      bits |= static_cast<uint64_t>(static_cast<uint8_t>(bytes_[pos_++])) << (8 * i);
    double v = 0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  // A count that must not exceed `limit`; checked before anything is allocated for it.
  uint32_t Count(const char* what, uint32_t limit) {
    const size_t at = pos_;
    uint32_t n = U32(what);
    if (!failed() && n > limit) {
      Fail(at, std::string(what) + " " + std::to_string(n) + " exceeds the hard limit of " +
                   std::to_string(limit));
    }
    return failed() ? 0 : n;
  }
  void Fail(size_t at, const std::string& message) {
    if (failed()) return;
    error_ = Status::InvalidInput(std::string(source_) + ": byte " + std::to_string(at) + ": " +
                                  message);
  }

  void ReadInput(Input& in) {
    in.kind = static_cast<SourceKind>(U8("input kind"));
    in.scope = static_cast<Scope>(U8("input scope"));
    in.branch = U32("input branch");
    in.index = U32("input index");
    in.weight = F64("input weight");
  }
  void ReadNeuron(Neuron& n) {
    const size_t at = pos_;
    const uint8_t type = U8("neuron type");
    if (failed()) return;
    if (!IsValidNeuronType(type)) return Fail(at, "unknown neuron type " + std::to_string(type));
    n.type = static_cast<NeuronType>(type);
    const uint8_t params = U8("parameter count");
    if (!failed() && params != Info(n.type).params.size()) {
      return Fail(at + 1, std::string(Info(n.type).name) + " takes " +
                              std::to_string(Info(n.type).params.size()) + " parameters, found " +
                              std::to_string(params));
    }
    for (uint8_t p = 0; p < params && !failed(); ++p) n.params.push_back(F64("parameter"));
    const uint32_t inputs = Count("input count", limits::kMaxInputsPerNeuron);
    n.inputs.resize(inputs);
    for (Input& in : n.inputs) {
      if (failed()) return;
      ReadInput(in);
    }
  }

 private:
  bool Need(size_t n, const char* what) {
    if (failed()) return false;
    if (bytes_.size() - pos_ < n) {
      Fail(pos_, std::string("truncated: expected ") + std::to_string(n) + " byte(s) of " + what +
                     ", " + std::to_string(bytes_.size() - pos_) + " left");
      return false;
    }
    return true;
  }

  std::string_view bytes_;
  std::string_view source_;
  size_t pos_ = 0;
  Status error_;
};

}  // namespace

int FormatVersionOf(const Genome& genome) {
  return genome.controller == kSimsController ? 1 : 2;
}

std::vector<uint8_t> EncodeBinary(const Genome& genome) {
  Writer w;
  for (char c : kGenomeBinaryMagic) w.U8(static_cast<uint8_t>(c));
  const int version = FormatVersionOf(genome);
  w.U8(static_cast<uint8_t>(version));
  if (version >= 2) {
    w.U8(static_cast<uint8_t>(genome.controller.size()));
    for (char c : genome.controller) w.U8(static_cast<uint8_t>(c));
  }
  w.U32(static_cast<uint32_t>(genome.nodes.size()));
  for (const BlockNode& node : genome.nodes) {
    for (double s : node.size) w.F64(s);
    w.U8(static_cast<uint8_t>(node.joint));
    for (int d = 0; d < 2; ++d) {
      w.F64(node.dof_min[d]);
      w.F64(node.dof_max[d]);
    }
    w.U32(node.recursion_limit);
    w.U32(static_cast<uint32_t>(node.connections.size()));
    for (const Connection& c : node.connections) {
      w.U32(c.to);
      w.U8(static_cast<uint8_t>(c.face));
      w.F64(c.u);
      w.F64(c.v);
      w.F64(c.orientation);
      w.F64(c.scale);
      w.U8(c.reflect ? 1 : 0);
      w.U8(c.terminal_only ? 1 : 0);
    }
    w.U32(static_cast<uint32_t>(node.neurons.size()));
    for (const Neuron& n : node.neurons) w.Neuron(n);
    for (const Input& e : node.effectors) w.Input(e);
  }
  w.U32(static_cast<uint32_t>(genome.global_neurons.size()));
  for (const Neuron& n : genome.global_neurons) w.Neuron(n);
  return w.Take();
}

Result<Genome> DecodeBinary(std::string_view bytes, std::string_view source_name) {
  Reader r(bytes, source_name);
  if (bytes.size() < kGenomeBinaryMagic.size() + 1 ||
      bytes.substr(0, kGenomeBinaryMagic.size()) != kGenomeBinaryMagic) {
    return Status::InvalidInput(std::string(source_name) +
                                ": not a forage genome (binary genomes start with \"FGNM\")");
  }
  for (size_t i = 0; i < kGenomeBinaryMagic.size(); ++i) r.U8("magic");
  const uint8_t version = r.U8("format version");
  if (version > kGenomeFormatVersion) {
    return Status::InvalidInput(std::string(source_name) + ": genome format version " +
                                std::to_string(version) + " is newer than this forage reads (" +
                                std::to_string(kGenomeFormatVersion) + ")");
  }
  if (version == 0) return Status::InvalidInput(std::string(source_name) + ": format version 0");

  Genome g;
  if (version >= 2) {
    const size_t at = r.offset();
    const uint8_t length = r.U8("controller name length");
    if (!r.failed() && (length == 0 || length > kMaxControllerNameBytes)) {
      r.Fail(at, "controller name length " + std::to_string(length) + " is outside 1.." +
                     std::to_string(kMaxControllerNameBytes));
    }
    g.controller.clear();
    for (uint8_t i = 0; i < length && !r.failed(); ++i) {
      const size_t byte_at = r.offset();
      const auto c = static_cast<char>(r.U8("controller name"));
      if (!r.failed() &&
          !((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-')) {
        r.Fail(byte_at, "a controller name holds only a-z, 0-9, '_' and '-'");
      }
      g.controller.push_back(c);
    }
    if (!r.failed() && g.controller == kSimsController) {
      r.Fail(at, "a sims genome is written as format version 1, not 2 (its bytes must be unique)");
    }
  }
  g.nodes.resize(r.Count("node count", limits::kMaxNodes));
  for (BlockNode& node : g.nodes) {
    if (r.failed()) break;
    for (double& s : node.size) s = r.F64("block size");
    size_t at = r.offset();
    uint8_t joint = r.U8("joint type");
    if (!r.failed() && joint >= kJointTypeCount)
      r.Fail(at, "unknown joint type " + std::to_string(joint));
    node.joint = static_cast<JointType>(joint);
    for (int d = 0; d < 2; ++d) {
      node.dof_min[d] = r.F64("joint limit");
      node.dof_max[d] = r.F64("joint limit");
    }
    node.recursion_limit = r.U32("recursion limit");
    node.connections.resize(r.Count("connection count", limits::kMaxConnectionsPerNode));
    for (Connection& c : node.connections) {
      if (r.failed()) break;
      c.to = r.U32("connection target");
      at = r.offset();
      uint8_t face = r.U8("face");
      if (!r.failed() && face >= kFaceCount) r.Fail(at, "unknown face " + std::to_string(face));
      c.face = static_cast<Face>(face);
      c.u = r.F64("u");
      c.v = r.F64("v");
      c.orientation = r.F64("orientation");
      c.scale = r.F64("scale");
      for (bool* flag : {&c.reflect, &c.terminal_only}) {
        at = r.offset();
        uint8_t b = r.U8("flag");
        if (!r.failed() && b > 1)
          r.Fail(at, "a flag byte must be 0 or 1, found " + std::to_string(b));
        *flag = b == 1;
      }
    }
    node.neurons.resize(r.Count("neuron count", limits::kMaxNeuronsPerNode));
    for (Neuron& n : node.neurons) {
      if (r.failed()) break;
      r.ReadNeuron(n);
    }
    for (Input& e : node.effectors) r.ReadInput(e);
  }
  g.global_neurons.resize(r.Count("global neuron count", limits::kMaxGlobalNeurons));
  for (Neuron& n : g.global_neurons) {
    if (r.failed()) break;
    r.ReadNeuron(n);
  }
  if (r.failed()) return r.error();
  if (!r.AtEnd()) {
    return Status::InvalidInput(std::string(source_name) + ": byte " + std::to_string(r.offset()) +
                                ": " + std::to_string(bytes.size() - r.offset()) +
                                " trailing byte(s) after the genome");
  }
  if (Status s = CheckGenome(g); !s.ok()) return s.WithContext(std::string(source_name));
  return g;
}

std::string ContentHash(const Genome& genome) {
  const std::vector<uint8_t> bytes = EncodeBinary(genome);
  const XXH128_hash_t h = XXH3_128bits(bytes.data(), bytes.size());
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out(32, '0');
  for (int i = 0; i < 16; ++i) {
    out[15 - i] = kHex[(h.high64 >> (4 * i)) & 0xF];
    out[31 - i] = kHex[(h.low64 >> (4 * i)) & 0xF];
  }
  return out;
}

Result<Genome> DecodeAny(std::string_view bytes, std::string_view source_name) {
  if (bytes.substr(0, kGenomeBinaryMagic.size()) == kGenomeBinaryMagic) {
    return DecodeBinary(bytes, source_name);
  }
  return DecodeText(bytes, source_name);
}

}  // namespace forage
