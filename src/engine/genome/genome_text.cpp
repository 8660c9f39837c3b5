// The genome text form: one element a line, "KEYWORD ID key value ..." with keys in a fixed
// order when written and in any order when read. docs/genome-format.md has the grammar.
#include <algorithm>
#include <map>
#include <optional>

#include "engine/genome/genome_check.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/limits.h"
#include "engine/util/number_format.h"
#include "engine/util/text_checks.h"

namespace forage {

std::string FormatReference(const Input& in) {
  return std::string(Name(in.kind)) + " " + std::string(Name(in.scope)) + " " +
         std::to_string(in.branch) + " " + std::to_string(in.index);
}

std::string FormatInputLine(const Input& in, std::string_view keyword, size_t index) {
  return std::string(keyword) + " " + std::to_string(index) + " kind " +
         std::string(Name(in.kind)) + " scope " + std::string(Name(in.scope)) + " branch " +
         std::to_string(in.branch) + " index " + std::to_string(in.index) + " weight " +
         FormatDouble(in.weight);
}

std::string FormatNeuronLine(const Neuron& n, size_t index) {
  const NeuronTypeInfo& info = Info(n.type);
  std::string line = "neuron " + std::to_string(index) + " type " + std::string(info.name);
  for (size_t p = 0; p < n.params.size() && p < info.params.size(); ++p) {
    line += " " + std::string(info.params[p]) + " " + FormatDouble(n.params[p]);
  }
  return line;
}

std::string FormatConnectionLine(const Connection& c, size_t index) {
  return "connection " + std::to_string(index) + " to " + std::to_string(c.to) + " face " +
         std::string(Name(c.face)) + " u " + FormatDouble(c.u) + " v " + FormatDouble(c.v) +
         " orientation " + FormatDouble(c.orientation) + " scale " + FormatDouble(c.scale) +
         " reflect " + (c.reflect ? "yes" : "no") + " terminal " + (c.terminal_only ? "yes" : "no");
}

std::string FormatNodeLine(const BlockNode& node, size_t index) {
  return "node " + std::to_string(index) + " size " + FormatDouble(node.size[0]) + " " +
         FormatDouble(node.size[1]) + " " + FormatDouble(node.size[2]) + " joint " +
         std::string(Name(node.joint)) + " dof0 " + FormatDouble(node.dof_min[0]) + " " +
         FormatDouble(node.dof_max[0]) + " dof1 " + FormatDouble(node.dof_min[1]) + " " +
         FormatDouble(node.dof_max[1]) + " recursion " + std::to_string(node.recursion_limit);
}

namespace {

void AppendNeuron(std::string& out, const Neuron& n, size_t index, const char* indent) {
  out += indent + FormatNeuronLine(n, index) + "\n";
  for (size_t i = 0; i < n.inputs.size(); ++i) {
    out += std::string(indent) + "  " + FormatInputLine(n.inputs[i], "input", i) + "\n";
  }
}

}  // namespace

std::string EncodeText(const Genome& genome) {
  std::string out =
      std::string(kGenomeTextMagic) + " " + std::to_string(FormatVersionOf(genome)) + "\n";
  if (FormatVersionOf(genome) >= 2) out += "controller " + genome.controller + "\n";
  for (size_t n = 0; n < genome.nodes.size(); ++n) {
    const BlockNode& node = genome.nodes[n];
    out += FormatNodeLine(node, n) + "\n";
    for (size_t c = 0; c < node.connections.size(); ++c) {
      out += "  " + FormatConnectionLine(node.connections[c], c) + "\n";
    }
    for (size_t k = 0; k < node.neurons.size(); ++k) AppendNeuron(out, node.neurons[k], k, "  ");
    for (size_t e = 0; e < node.effectors.size(); ++e) {
      out += "  " + FormatInputLine(node.effectors[e], "effector", e) + "\n";
    }
  }
  out += "global\n";
  for (size_t g = 0; g < genome.global_neurons.size(); ++g) {
    AppendNeuron(out, genome.global_neurons[g], g, "  ");
  }
  out += "hash " + ContentHash(genome) + "\n";
  return out;
}

namespace {

struct Word {
  std::string_view text;
  int column;
};

// One line's words with their columns; '#' starts a comment.
std::vector<Word> SplitLine(std::string_view line) {
  std::vector<Word> words;
  size_t i = 0;
  while (i < line.size()) {
    if (line[i] == '#') break;
    if (line[i] == ' ' || line[i] == '\t' || line[i] == '\r') {
      ++i;
      continue;
    }
    size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' &&
           line[i] != '#')
      ++i;
    words.push_back({line.substr(start, i - start), static_cast<int>(start + 1)});
  }
  return words;
}

class TextParser {
 public:
  TextParser(std::string_view text, std::string_view source) : text_(text), source_(source) {}

  Result<Genome> Parse() {
    if (text_.empty())
      return Failed(1, 1, "empty file: expected '" + std::string(kGenomeTextMagic) + " 1'");
    if (size_t bad = FirstInvalidUtf8(text_); bad != std::string_view::npos) {
      int line = 1 + static_cast<int>(
                         std::count(text_.begin(), text_.begin() + static_cast<long>(bad), '\n'));
      return Failed(line, 0, "invalid UTF-8 (this does not look like a genome text file)");
    }
    if (text_.find('\0') != std::string_view::npos) {
      return Failed(1, 0, "NUL byte: binary data, not a genome text file");
    }
    size_t pos = 0;
    int line_number = 0;
    while (pos <= text_.size() && status_.ok()) {
      size_t end = text_.find('\n', pos);
      if (end == std::string_view::npos) end = text_.size();
      ++line_number;
      std::vector<Word> words = SplitLine(text_.substr(pos, end - pos));
      if (!words.empty()) ParseLine(words, line_number);
      if (end == text_.size()) break;
      pos = end + 1;
    }
    if (!status_.ok()) return status_;
    if (!seen_header_)
      return Failed(line_number, 0, "no '" + std::string(kGenomeTextMagic) + " 1' header");
    if (genome_.nodes.empty()) return Failed(line_number, 0, "truncated: the genome has no node");
    if (Status s = CloseNode(line_number); !s.ok()) return s;
    if (Status s = CheckGenome(genome_); !s.ok()) return Located(s);
    if (declared_hash_) {
      const std::string actual = ContentHash(genome_);
      if (actual != declared_hash_->first) {
        return Failed(declared_hash_->second, 0,
                      "hash mismatch: the file declares " + declared_hash_->first +
                          " but its content hashes to " + actual +
                          " (the genome was altered after it was written)");
      }
    }
    return std::move(genome_);
  }

 private:
  // Records the first failure at line:column; parsing goes on only to return.
  void Fail(int line, int column, const std::string& message) {
    std::string where = std::string(source_) + ":" + std::to_string(line);
    if (column > 0) where += ":" + std::to_string(column);
    status_ = Status::InvalidInput(where + ": " + message);
  }
  Status Failed(int line, int column, const std::string& message) {
    Fail(line, column, message);
    return status_;
  }

  // Attaches the line of the element a CheckGenome message names.
  Status Located(const Status& s) {
    const std::string& message = s.message();
    const size_t colon = message.find(':');
    const std::string path = message.substr(0, colon);
    int best_line = 0;
    size_t best_length = 0;
    for (const auto& [element, line] : element_lines_) {
      if (path.compare(0, element.size(), element) == 0 && element.size() > best_length &&
          (path.size() == element.size() || path[element.size()] == '.')) {
        best_line = line;
        best_length = element.size();
      }
    }
    std::string where =
        std::string(source_) + (best_line > 0 ? ":" + std::to_string(best_line) : "");
    return Status::InvalidInput(where + ": " + message);
  }

  // ---- values ----
  std::optional<double> Real(const Word& w, std::string_view key) {
    std::optional<double> v = ParseFiniteDouble(w.text);
    if (!v) {
      Fail(line_, w.column,
           "'" + std::string(w.text) + "' is not a finite number (" + std::string(key) +
               "; write numbers like -0.25 or 1e-3)");
    }
    return v;
  }
  std::optional<uint32_t> Count(const Word& w, std::string_view key, uint32_t max) {
    std::optional<uint64_t> v = ParseUint64(w.text);
    if (!v || *v > max) {
      Fail(line_, w.column,
           "'" + std::string(w.text) + "' is not an integer in [0, " + std::to_string(max) + "] (" +
               std::string(key) + ")");
      return std::nullopt;
    }
    return static_cast<uint32_t>(*v);
  }

  // Parses "KEYWORD ID key value ..." into a key -> words map, checking that `keys` (with
  // their arities) each appear exactly once and nothing else does.
  std::optional<std::map<std::string, std::vector<Word>>> KeyValues(
      const std::vector<Word>& words, size_t first,
      const std::vector<std::pair<std::string, int>>& keys) {
    std::map<std::string, std::vector<Word>> values;
    size_t i = first;
    while (i < words.size()) {
      const Word& key = words[i];
      auto spec = std::find_if(keys.begin(), keys.end(),
                               [&](const auto& k) { return k.first == key.text; });
      if (spec == keys.end()) {
        std::string expected;
        for (const auto& k : keys) expected += (expected.empty() ? "" : ", ") + k.first;
        Fail(line_, key.column,
             "unknown key '" + std::string(key.text) + "' for " + std::string(words[0].text) +
                 " (expected " + expected + ")");
        return std::nullopt;
      }
      if (values.count(spec->first) != 0) {
        Fail(line_, key.column, "duplicate key '" + spec->first + "'");
        return std::nullopt;
      }
      if (i + static_cast<size_t>(spec->second) >= words.size()) {
        Fail(line_, key.column,
             "truncated: key '" + spec->first + "' needs " + std::to_string(spec->second) +
                 " value(s)");
        return std::nullopt;
      }
      values[spec->first] =
          std::vector<Word>(words.begin() + static_cast<long>(i) + 1,
                            words.begin() + static_cast<long>(i) + 1 + spec->second);
      i += 1 + static_cast<size_t>(spec->second);
    }
    for (const auto& k : keys) {
      if (values.count(k.first) == 0) {
        Fail(line_, 0,
             "truncated: " + std::string(words[0].text) + " is missing key '" + k.first + "'");
        return std::nullopt;
      }
    }
    return values;
  }

  // The ordinal after a keyword must be the element's position: catches duplicates and gaps.
  bool Ordinal(const std::vector<Word>& words, size_t expected, const std::string& what) {
    if (words.size() < 2) {
      Fail(line_, 0, "truncated: expected " + what + " " + std::to_string(expected));
      return false;
    }
    std::optional<uint64_t> id = ParseUint64(words[1].text);
    if (!id) {
      Fail(line_, words[1].column,
           "'" + std::string(words[1].text) + "' is not an id (" + what + ")");
      return false;
    }
    if (*id != expected) {
      Fail(line_, words[1].column,
           *id < expected ? "duplicate id: " + what + " " + std::to_string(*id) + " already exists"
                          : what + " " + std::to_string(*id) + " out of order: expected " + what +
                                " " + std::to_string(expected));
      return false;
    }
    return true;
  }

  std::optional<Input> ParseReference(const std::vector<Word>& words) {
    auto kv = KeyValues(words, 2,
                        {{"kind", 1}, {"scope", 1}, {"branch", 1}, {"index", 1}, {"weight", 1}});
    if (!kv) return std::nullopt;
    Input in;
    const Word& kind = (*kv)["kind"][0];
    auto k = EnumFromName<SourceKind>(kind.text);
    if (!k) {
      Fail(line_, kind.column,
           "unknown kind '" + std::string(kind.text) + "' (expected " +
               EnumAlternatives<SourceKind>() + ")");
      return std::nullopt;
    }
    in.kind = *k;
    const Word& scope = (*kv)["scope"][0];
    auto s = EnumFromName<Scope>(scope.text);
    if (!s) {
      Fail(line_, scope.column,
           "unknown scope '" + std::string(scope.text) + "' (expected " +
               EnumAlternatives<Scope>() + ")");
      return std::nullopt;
    }
    in.scope = *s;
    auto branch = Count((*kv)["branch"][0], "branch", limits::kMaxConnectionsPerNode);
    auto index = Count((*kv)["index"][0], "index", limits::kMaxNeuronsPerNode);
    auto weight = Real((*kv)["weight"][0], "weight");
    if (!branch || !index || !weight) return std::nullopt;
    in.branch = *branch;
    in.index = *index;
    in.weight = *weight;
    return in;
  }

  std::optional<Neuron> ParseNeuron(const std::vector<Word>& words) {
    if (words.size() < 4 || words[2].text != "type") {
      Fail(line_, words.size() > 2 ? words[2].column : 0,
           "expected 'type NAME' after the neuron id");
      return std::nullopt;
    }
    auto type = NeuronTypeFromName(words[3].text);
    if (!type) {
      Fail(line_, words[3].column, "unknown neuron type '" + std::string(words[3].text) + "'");
      return std::nullopt;
    }
    std::vector<std::pair<std::string, int>> keys;
    for (std::string_view p : Info(*type).params) keys.push_back({std::string(p), 1});
    auto kv = KeyValues(words, 4, keys);
    if (!kv) return std::nullopt;
    Neuron n;
    n.type = *type;
    for (std::string_view p : Info(*type).params) {
      auto v = Real((*kv)[std::string(p)][0], p);
      if (!v) return std::nullopt;
      n.params.push_back(*v);
    }
    return n;
  }

  Status CloseNode(int line) {
    if (genome_.nodes.empty() || in_global_) return Status::Ok();
    if (effectors_seen_ != 2) {
      return Failed(line, 0,
                    "truncated: node " + std::to_string(genome_.nodes.size() - 1) + " has " +
                        std::to_string(effectors_seen_) +
                        " effector line(s), expected 2 (one per degree of freedom)");
    }
    return Status::Ok();
  }

  std::vector<Neuron>& CurrentNeurons() {
    return in_global_ ? genome_.global_neurons : genome_.nodes.back().neurons;
  }
  std::string CurrentNeuronsPath() const {
    return in_global_ ? "global" : "node[" + std::to_string(genome_.nodes.size() - 1) + "].neuron";
  }

  // One line of the genome text: the header, then the lines each keyword starts.
  void ParseLine(const std::vector<Word>& words, int line) {
    line_ = line;
    const std::string_view keyword = words[0].text;
    if (!seen_header_) return ParseHeaderLine(words, line);
    if (declared_hash_) {
      Fail(line, words[0].column, "nothing may follow the hash line");
      return;
    }
    if (keyword == "controller") return ParseControllerLine(words, line);
    if (version_ >= 2 && !seen_controller_) {
      Fail(line, words[0].column,
           "format version 2 genomes name their controller first: 'controller NAME'");
      return;
    }
    if (keyword == "node") return ParseNodeLine(words, line);
    if (keyword == "global") return ParseGlobalLine(words, line);
    if (keyword == "hash") return ParseHashLine(words, line);
    if (genome_.nodes.empty()) {
      Fail(line, words[0].column, "'" + std::string(keyword) + "' before the first node");
      return;
    }
    if (keyword == "connection") return ParseConnectionLine(words, line);
    if (keyword == "neuron") return ParseNeuronLine(words, line);
    if (keyword == "input") return ParseInputLine(words, line);
    if (keyword == "effector") return ParseEffectorLine(words, line);
    Fail(line, words[0].column,
         "unknown keyword '" + std::string(keyword) +
             "' (expected node, connection, neuron, input, effector, "
             "global or hash)");
  }

  void ParseHeaderLine(const std::vector<Word>& words, int line) {
    const std::string_view keyword = words[0].text;
    if (keyword != kGenomeTextMagic) {
      Fail(line, words[0].column,
           "expected '" + std::string(kGenomeTextMagic) + " 1' on the first line, found '" +
               std::string(keyword) + "'");
      return;
    }
    if (words.size() != 2) {
      Fail(line, words[0].column, "expected '" + std::string(kGenomeTextMagic) + " VERSION'");
      return;
    }
    std::optional<uint64_t> version = ParseUint64(words[1].text);
    if (!version || *version == 0) {
      Fail(line, words[1].column, "'" + std::string(words[1].text) + "' is not a format version");
      return;
    }
    if (*version > static_cast<uint64_t>(kGenomeFormatVersion)) {
      Fail(line, words[1].column,
           "genome format version " + std::string(words[1].text) +
               " is newer than this forage reads (" + std::to_string(kGenomeFormatVersion) + ")");
      return;
    }
    seen_header_ = true;
    version_ = static_cast<int>(*version);
    return;
  }

  void ParseControllerLine(const std::vector<Word>& words, int line) {
    if (version_ < 2) {
      Fail(line, words[0].column,
           "a 'controller' line needs format version 2 (version 1 genomes are sims genomes)");
      return;
    }
    if (seen_controller_ || !genome_.nodes.empty()) {
      Fail(line, words[0].column, "one 'controller' line, right after the header");
      return;
    }
    if (words.size() != 2) {
      Fail(line, words[0].column, "expected 'controller NAME'");
      return;
    }
    if (words[1].text == kSimsController) {
      Fail(line, words[1].column,
           "a sims genome is written as format version 1, without a 'controller' line");
      return;
    }
    if (!MayNameController(words[1].text)) {
      Fail(line, words[1].column,
           "unknown controller '" + std::string(words[1].text) +
               "' (expected one of: " + ExpectedControllers() + ")");
      return;
    }
    genome_.controller = std::string(words[1].text);
    seen_controller_ = true;
    return;
  }

  void ParseNodeLine(const std::vector<Word>& words, int line) {
    if (in_global_) {
      Fail(line, words[0].column, "nodes come before the 'global' line");
      return;
    }
    if (!CloseNode(line).ok()) return;
    if (genome_.nodes.size() >= limits::kMaxNodes) {
      Fail(line, words[0].column,
           "more than " + std::to_string(limits::kMaxNodes) + " nodes (the hard limit)");
      return;
    }
    if (!Ordinal(words, genome_.nodes.size(), "node")) return;
    auto kv = KeyValues(words, 2,
                        {{"size", 3}, {"joint", 1}, {"dof0", 2}, {"dof1", 2}, {"recursion", 1}});
    if (!kv) return;
    BlockNode node;
    for (int a = 0; a < 3; ++a) {
      auto v = Real((*kv)["size"][a], "size");
      if (!v) return;
      node.size[a] = *v;
    }
    const Word& joint = (*kv)["joint"][0];
    auto j = EnumFromName<JointType>(joint.text);
    if (!j) {
      Fail(line, joint.column,
           "unknown joint '" + std::string(joint.text) + "' (expected " +
               EnumAlternatives<JointType>() + ")");
      return;
    }
    node.joint = *j;
    for (int d = 0; d < 2; ++d) {
      const std::string key = "dof" + std::to_string(d);
      auto lo = Real((*kv)[key][0], key);
      if (!lo) return;
      auto hi = Real((*kv)[key][1], key);
      if (!hi) return;
      node.dof_min[d] = *lo;
      node.dof_max[d] = *hi;
    }
    auto recursion = Count((*kv)["recursion"][0], "recursion", 1u << 30);
    if (!recursion) return;
    node.recursion_limit = *recursion;
    genome_.nodes.push_back(std::move(node));
    effectors_seen_ = 0;
    element_lines_["node[" + std::to_string(genome_.nodes.size() - 1) + "]"] = line;
    return;
  }

  void ParseGlobalLine(const std::vector<Word>& words, int line) {
    if (words.size() != 1) {
      Fail(line, words[1].column, "the 'global' line takes no values");
      return;
    }
    if (in_global_) {
      Fail(line, words[0].column, "a second 'global' line");
      return;
    }
    if (genome_.nodes.empty()) {
      Fail(line, words[0].column, "the genome needs a node before its 'global' line");
      return;
    }
    if (!CloseNode(line).ok()) return;
    in_global_ = true;
    return;
  }

  void ParseHashLine(const std::vector<Word>& words, int line) {
    if (words.size() != 2) {
      Fail(line, words[0].column, "expected 'hash' and 32 hex digits");
      return;
    }
    declared_hash_ = std::make_pair(std::string(words[1].text), line);
    return;
  }

  void ParseConnectionLine(const std::vector<Word>& words, int line) {
    if (in_global_) {
      Fail(line, words[0].column, "connections belong to nodes, not to the global group");
      return;
    }
    BlockNode& node = genome_.nodes.back();
    if (!node.neurons.empty() || effectors_seen_ > 0) {
      Fail(line, words[0].column, "a node's connections come before its neurons and effectors");
      return;
    }
    if (node.connections.size() >= limits::kMaxConnectionsPerNode) {
      Fail(line, words[0].column,
           "more than " + std::to_string(limits::kMaxConnectionsPerNode) +
               " connections in one node (the hard limit)");
      return;
    }
    if (!Ordinal(words, node.connections.size(), "connection")) return;
    auto kv = KeyValues(words, 2,
                        {{"to", 1},
                         {"face", 1},
                         {"u", 1},
                         {"v", 1},
                         {"orientation", 1},
                         {"scale", 1},
                         {"reflect", 1},
                         {"terminal", 1}});
    if (!kv) return;
    Connection c;
    auto to = Count((*kv)["to"][0], "to", 1u << 30);
    if (!to) return;
    c.to = *to;
    const Word& face = (*kv)["face"][0];
    auto f = EnumFromName<Face>(face.text);
    if (!f) {
      Fail(line, face.column,
           "unknown face '" + std::string(face.text) + "' (expected " + EnumAlternatives<Face>() +
               ")");
      return;
    }
    c.face = *f;
    for (auto [key, target] :
         {std::pair{"u", &c.u}, std::pair{"v", &c.v}, std::pair{"orientation", &c.orientation},
          std::pair{"scale", &c.scale}}) {
      auto v = Real((*kv)[key][0], key);
      if (!v) return;
      *target = *v;
    }
    for (auto [key, target] :
         {std::pair{"reflect", &c.reflect}, std::pair{"terminal", &c.terminal_only}}) {
      const Word& w = (*kv)[key][0];
      if (w.text != "yes" && w.text != "no") {
        Fail(line, w.column,
             std::string(key) + " must be yes or no, found '" + std::string(w.text) + "'");
        return;
      }
      *target = w.text == "yes";
    }
    node.connections.push_back(c);
    element_lines_["node[" + std::to_string(genome_.nodes.size() - 1) + "].connection[" +
                   std::to_string(node.connections.size() - 1) + "]"] = line;
    return;
  }

  void ParseNeuronLine(const std::vector<Word>& words, int line) {
    if (!in_global_ && effectors_seen_ > 0) {
      Fail(line, words[0].column, "a node's neurons come before its effectors");
      return;
    }
    std::vector<Neuron>& neurons = CurrentNeurons();
    const uint32_t max = in_global_ ? limits::kMaxGlobalNeurons : limits::kMaxNeuronsPerNode;
    if (neurons.size() >= max) {
      Fail(line, words[0].column, "more than " + std::to_string(max) + " neurons (the hard limit)");
      return;
    }
    if (!Ordinal(words, neurons.size(), "neuron")) return;
    auto n = ParseNeuron(words);
    if (!n) return;
    neurons.push_back(std::move(*n));
    element_lines_[CurrentNeuronsPath() + "[" + std::to_string(neurons.size() - 1) + "]"] = line;
    return;
  }

  void ParseInputLine(const std::vector<Word>& words, int line) {
    std::vector<Neuron>& neurons = CurrentNeurons();
    if (neurons.empty() || (!in_global_ && effectors_seen_ > 0)) {
      Fail(line, words[0].column, "an input line must follow its neuron");
      return;
    }
    Neuron& n = neurons.back();
    if (n.inputs.size() >= limits::kMaxInputsPerNeuron) {
      Fail(line, words[0].column,
           "more than " + std::to_string(limits::kMaxInputsPerNeuron) +
               " inputs in one neuron (the hard limit)");
      return;
    }
    if (!Ordinal(words, n.inputs.size(), "input")) return;
    auto in = ParseReference(words);
    if (!in) return;
    n.inputs.push_back(*in);
    element_lines_[CurrentNeuronsPath() + "[" + std::to_string(neurons.size() - 1) + "].input[" +
                   std::to_string(n.inputs.size() - 1) + "]"] = line;
    return;
  }

  void ParseEffectorLine(const std::vector<Word>& words, int line) {
    if (in_global_) {
      Fail(line, words[0].column, "effectors belong to nodes, not to the global group");
      return;
    }
    if (effectors_seen_ >= 2) {
      Fail(line, words[0].column, "a node has exactly 2 effectors");
      return;
    }
    if (!Ordinal(words, effectors_seen_, "effector")) return;
    auto in = ParseReference(words);
    if (!in) return;
    genome_.nodes.back().effectors[effectors_seen_] = *in;
    element_lines_["node[" + std::to_string(genome_.nodes.size() - 1) + "].effector[" +
                   std::to_string(effectors_seen_) + "]"] = line;
    ++effectors_seen_;
    return;
  }

  std::string_view text_;
  std::string_view source_;
  Status status_;
  Genome genome_;
  bool seen_header_ = false;
  int version_ = 0;
  bool seen_controller_ = false;
  bool in_global_ = false;
  size_t effectors_seen_ = 0;
  int line_ = 0;
  std::optional<std::pair<std::string, int>> declared_hash_;
  std::map<std::string, int> element_lines_;
};

}  // namespace

Result<Genome> DecodeText(std::string_view text, std::string_view source_name) {
  TextParser parser(text, source_name);
  return parser.Parse();
}

}  // namespace forage
