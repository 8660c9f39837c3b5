#include <algorithm>
#include <cmath>

#include "engine/genome/genome_codec.h"
#include "engine/genome/genome_draw.h"
#include "engine/genome/genome_edit.h"
#include "engine/genome/variation.h"
#include "engine/rng/distributions.h"
#include "engine/util/number_format.h"

namespace forage {
namespace {

class Mutator {
 public:
  Mutator(Genome& genome, const Description& d, RandomStream& stream)
      : g_(genome), d_(d), stream_(stream) {}

  MutationResult Run() {
    FieldPass();
    StructurePass();
    CollectUnreachable(g_, &result_.events);
    RepairReferences(g_, d_, stream_, &result_.events);
    return std::move(result_);
  }

 private:
  // Draws whether this site mutates; every site draws exactly once.
  bool Hit(double rate) {
    ++result_.sites;
    const bool hit = Bernoulli(stream_, rate);
    if (hit) ++result_.sites_hit;
    return hit;
  }
  void Record(std::string site, EventKind kind, std::string old_value, std::string new_value) {
    result_.events.push_back({std::move(site), kind, std::move(old_value), std::move(new_value)});
  }

  // ---- per-site pass ----
  void Real(double& value, const PartSpec& part, const FieldSpec& spec, const std::string& prefix,
            std::string_view leaf) {
    if (!Hit(d_.SiteRate(part, spec))) return;
    const double old = value;
    EventKind kind = EventKind::kResample;
    switch (spec.mutate) {
      case MutateKind::kFixed:
        return;
      case MutateKind::kGauss:
        kind = EventKind::kGauss;
        value = std::clamp(value + Normal(stream_, 0.0, spec.mutate_arg), spec.lo, spec.hi);
        break;
      default:
        value = DrawValue(stream_, spec);
        break;
    }
    if (value != old)
      Record(prefix + std::string(leaf), kind, FormatDouble(old), FormatDouble(value));
  }

  void Integer(uint32_t& value, const PartSpec& part, const FieldSpec& spec,
               const std::string& prefix, std::string_view leaf) {
    if (!Hit(d_.SiteRate(part, spec))) return;
    const uint32_t old = value;
    EventKind kind = EventKind::kResample;
    double next = value;
    switch (spec.mutate) {
      case MutateKind::kFixed:
        return;
      case MutateKind::kStep: {
        kind = EventKind::kStep;
        const auto step =
            static_cast<double>(UniformInt(stream_, 1, static_cast<int64_t>(spec.mutate_arg)));
        next = Bernoulli(stream_, 0.5) ? next + step : next - step;
        break;
      }
      default:
        next = DrawValue(stream_, spec);
        break;
    }
    value = static_cast<uint32_t>(std::clamp(next, spec.lo, spec.hi));
    if (value != old)
      Record(prefix + std::string(leaf), kind, std::to_string(old), std::to_string(value));
  }

  // A choice stored as an enum or a bool whose value is its option number.
  template <typename T>
  void Choice(T& value, const PartSpec& part, const FieldSpec& spec, const std::string& prefix,
              std::string_view leaf) {
    if (!Hit(d_.SiteRate(part, spec))) return;
    if (spec.mutate == MutateKind::kFixed) return;
    const auto old = static_cast<size_t>(value);
    const size_t next = DrawOption(stream_, spec, old);
    if (next == old) return;
    value = static_cast<T>(next);
    Record(prefix + std::string(leaf), EventKind::kResample, spec.options[old], spec.options[next]);
  }

  void Target(uint32_t& to, const PartSpec& part, const std::string& prefix,
              std::string_view leaf) {
    if (!Hit(d_.PartRate(part))) return;
    const auto count = static_cast<int64_t>(g_.nodes.size());
    if (count < 2) return;
    const uint32_t old = to;
    auto next = static_cast<uint32_t>(UniformInt(stream_, 0, count - 2));
    if (next >= old) ++next;  // any node but the current one
    to = next;
    Record(prefix + std::string(leaf), EventKind::kResample, std::to_string(old),
           std::to_string(next));
  }

  void Reference(Input& in, const PartSpec& part, const ReferenceContext& context,
                 const std::string& path) {
    const FieldSpec& kind = part.field("kind");
    if (!Hit(d_.SiteRate(part, kind))) return;
    if (kind.mutate == MutateKind::kFixed) return;
    const Input old = in;
    Input next = DrawReference(stream_, d_, part, context);
    next.weight = old.weight;
    if (next == old) return;
    in = next;
    Record(path + ".source", EventKind::kResample, FormatReference(old), FormatReference(next));
  }

  void InputSites(Input& in, const PartSpec& part, const ReferenceContext& context,
                  const std::string& path) {
    Reference(in, part, context, path);
    Real(in.weight, part, part.field("weight"), path, ".weight");
  }

  void NeuronSites(Neuron& n, const PartSpec& part, const ReferenceContext& context,
                   const std::string& path) {
    if (Hit(d_.PartRate(part)) && d_.TypeSpec(n.type) != nullptr) {
      const NeuronType old = n.type;
      const NeuronType next = DrawNeuronType(stream_, d_, old);
      if (next != old) {
        n.type = next;
        n.params = DrawParams(stream_, d_, next);
        FillInputs(stream_, d_, n, context, /*fresh=*/false);
        Record(path + ".type", EventKind::kResample, std::string(Info(old).name),
               std::string(Info(next).name));
      }
    }
    if (const NeuronTypeSpec* spec = d_.TypeSpec(n.type)) {
      for (size_t p = 0; p < n.params.size(); ++p) {
        Real(n.params[p], part, spec->params[p], path + ".", spec->params[p].name);
      }
    }
    for (size_t i = 0; i < n.inputs.size(); ++i) {
      InputSites(n.inputs[i], d_.input, context, path + ".input[" + std::to_string(i) + "]");
    }
  }

  void FieldPass() {
    const PartSpec& np = d_.node;
    const PartSpec& cp = d_.connection;
    for (size_t n = 0; n < g_.nodes.size(); ++n) {
      BlockNode& node = g_.nodes[n];
      const std::string path = "node[" + std::to_string(n) + "]";
      Real(node.size[0], np, np.field("size_x"), path, ".size_x");
      Real(node.size[1], np, np.field("size_y"), path, ".size_y");
      Real(node.size[2], np, np.field("size_z"), path, ".size_z");
      Choice(node.joint, np, np.field("joint"), path, ".joint");
      Real(node.dof_min[0], np, np.field("dof0_min"), path, ".dof0_min");
      Real(node.dof_max[0], np, np.field("dof0_max"), path, ".dof0_max");
      Real(node.dof_min[1], np, np.field("dof1_min"), path, ".dof1_min");
      Real(node.dof_max[1], np, np.field("dof1_max"), path, ".dof1_max");
      Integer(node.recursion_limit, np, np.field("recursion"), path, ".recursion");
      for (size_t c = 0; c < node.connections.size(); ++c) {
        Connection& conn = node.connections[c];
        const std::string cpath = path + ".connection[" + std::to_string(c) + "]";
        Target(conn.to, cp, cpath, ".to");
        Choice(conn.face, cp, cp.field("face"), cpath, ".face");
        Real(conn.u, cp, cp.field("u"), cpath, ".u");
        Real(conn.v, cp, cp.field("v"), cpath, ".v");
        Real(conn.orientation, cp, cp.field("orientation"), cpath, ".orientation");
        Real(conn.scale, cp, cp.field("scale"), cpath, ".scale");
        Choice(conn.reflect, cp, cp.field("reflect"), cpath, ".reflect");
        Choice(conn.terminal_only, cp, cp.field("terminal"), cpath, ".terminal");
      }
      const ReferenceContext context{&node, g_.global_neurons.size()};
      for (size_t k = 0; k < node.neurons.size(); ++k) {
        NeuronSites(node.neurons[k], d_.neuron, context,
                    path + ".neuron[" + std::to_string(k) + "]");
      }
      for (size_t e = 0; e < node.effectors.size(); ++e) {
        InputSites(node.effectors[e], d_.effector, context,
                   path + ".effector[" + std::to_string(e) + "]");
      }
    }
    const ReferenceContext root{&g_.nodes[0], g_.global_neurons.size()};
    for (size_t k = 0; k < g_.global_neurons.size(); ++k) {
      NeuronSites(g_.global_neurons[k], d_.global, root, "global[" + std::to_string(k) + "]");
    }
  }

  // ---- structural pass ----
  Neuron NewNeuron(const ReferenceContext& context) {
    Neuron n = DrawNeuronShape(stream_, d_);
    FillInputs(stream_, d_, n, context, /*fresh=*/true);
    return n;
  }

  void NodeStructure() {
    for (size_t n = g_.nodes.size(); n-- > 1;) {
      if (!Bernoulli(stream_, d_.node.remove_rate)) continue;
      Record("node[" + std::to_string(n) + "]", EventKind::kRemove, FormatNodeLine(g_.nodes[n], n),
             "");
      RemoveNode(g_, n);
    }
    if (!Bernoulli(stream_, d_.node.add_rate) || g_.nodes.size() >= d_.node.limit) return;
    std::vector<size_t> hosts;
    for (size_t m = 0; m < g_.nodes.size(); ++m) {
      if (g_.nodes[m].connections.size() < d_.connection.limit) hosts.push_back(m);
    }
    if (hosts.empty()) return;
    const size_t host =
        hosts[static_cast<size_t>(UniformInt(stream_, 0, static_cast<int64_t>(hosts.size()) - 1))];
    const auto index = static_cast<uint32_t>(g_.nodes.size());
    g_.nodes.push_back(DrawNodeFields(stream_, d_));
    const auto neurons = UniformInt(stream_, d_.neuron.count_lo, d_.neuron.count_hi);
    for (int64_t k = 0; k < neurons; ++k)
      g_.nodes.back().neurons.push_back(DrawNeuronShape(stream_, d_));
    BlockNode& fresh = g_.nodes.back();
    const ReferenceContext context{&fresh, g_.global_neurons.size()};
    for (Neuron& neuron : fresh.neurons) FillInputs(stream_, d_, neuron, context, /*fresh=*/true);
    for (Input& effector : fresh.effectors) effector = DrawInput(stream_, d_, d_.effector, context);
    Record("node[" + std::to_string(index) + "]", EventKind::kAdd, "",
           FormatNodeLine(fresh, index));
    auto& connections = g_.nodes[host].connections;
    connections.push_back(DrawConnection(stream_, d_, index));
    Record("node[" + std::to_string(host) + "].connection[" +
               std::to_string(connections.size() - 1) + "]",
           EventKind::kAdd, "", FormatConnectionLine(connections.back(), connections.size() - 1));
  }

  void ConnectionStructure(size_t n) {
    const std::string path = "node[" + std::to_string(n) + "].connection[";
    for (size_t c = g_.nodes[n].connections.size(); c-- > 0;) {
      if (!Bernoulli(stream_, d_.connection.remove_rate)) continue;
      Record(path + std::to_string(c) + "]", EventKind::kRemove,
             FormatConnectionLine(g_.nodes[n].connections[c], c), "");
      RemoveConnection(g_, n, c);
    }
    if (!Bernoulli(stream_, d_.connection.add_rate)) return;
    auto& connections = g_.nodes[n].connections;
    if (connections.size() >= d_.connection.limit) return;
    const auto to =
        static_cast<uint32_t>(UniformInt(stream_, 0, static_cast<int64_t>(g_.nodes.size()) - 1));
    connections.push_back(DrawConnection(stream_, d_, to));
    Record(path + std::to_string(connections.size() - 1) + "]", EventKind::kAdd, "",
           FormatConnectionLine(connections.back(), connections.size() - 1));
  }

  void NeuronStructure(size_t n) {
    const std::string path = "node[" + std::to_string(n) + "].neuron[";
    for (size_t k = g_.nodes[n].neurons.size(); k-- > 0;) {
      if (!Bernoulli(stream_, d_.neuron.remove_rate)) continue;
      Record(path + std::to_string(k) + "]", EventKind::kRemove,
             FormatNeuronLine(g_.nodes[n].neurons[k], k), "");
      RemoveNeuron(g_, n, k);
    }
    if (!Bernoulli(stream_, d_.neuron.add_rate)) return;
    if (g_.nodes[n].neurons.size() >= d_.neuron.limit) return;
    BlockNode& node = g_.nodes[n];
    node.neurons.push_back(DrawNeuronShape(stream_, d_));
    const ReferenceContext context{&node, g_.global_neurons.size()};
    FillInputs(stream_, d_, node.neurons.back(), context, /*fresh=*/true);
    Record(path + std::to_string(node.neurons.size() - 1) + "]", EventKind::kAdd, "",
           FormatNeuronLine(node.neurons.back(), node.neurons.size() - 1));
  }

  void GlobalStructure() {
    for (size_t k = g_.global_neurons.size(); k-- > 0;) {
      if (!Bernoulli(stream_, d_.global.remove_rate)) continue;
      Record("global[" + std::to_string(k) + "]", EventKind::kRemove,
             FormatNeuronLine(g_.global_neurons[k], k), "");
      RemoveGlobalNeuron(g_, k);
    }
    if (!Bernoulli(stream_, d_.global.add_rate)) return;
    if (g_.global_neurons.size() >= d_.global.limit) return;
    const ReferenceContext root{&g_.nodes[0], g_.global_neurons.size() + 1};
    g_.global_neurons.push_back(NewNeuron(root));
    Record("global[" + std::to_string(g_.global_neurons.size() - 1) + "]", EventKind::kAdd, "",
           FormatNeuronLine(g_.global_neurons.back(), g_.global_neurons.size() - 1));
  }

  void InputStructure(Neuron& neuron, const ReferenceContext& context, const std::string& path) {
    const NeuronTypeInfo& info = Info(neuron.type);
    if (info.max_inputs >= 0) return;  // fixed arity
    for (size_t i = neuron.inputs.size(); i-- > 0;) {
      if (!Bernoulli(stream_, d_.input.remove_rate)) continue;
      if (neuron.inputs.size() <= static_cast<size_t>(info.min_inputs)) continue;
      Record(path + ".input[" + std::to_string(i) + "]", EventKind::kRemove,
             FormatInputLine(neuron.inputs[i], "input", i), "");
      neuron.inputs.erase(neuron.inputs.begin() + static_cast<long>(i));
    }
    if (!Bernoulli(stream_, d_.input.add_rate)) return;
    if (neuron.inputs.size() >= d_.input.limit) return;
    neuron.inputs.push_back(DrawInput(stream_, d_, d_.input, context));
    const size_t i = neuron.inputs.size() - 1;
    Record(path + ".input[" + std::to_string(i) + "]", EventKind::kAdd, "",
           FormatInputLine(neuron.inputs[i], "input", i));
  }

  void StructurePass() {
    NodeStructure();
    for (size_t n = 0; n < g_.nodes.size(); ++n) {
      ConnectionStructure(n);
      NeuronStructure(n);
    }
    GlobalStructure();
    // Inputs last: the counts they may refer to are final by now.
    for (size_t n = 0; n < g_.nodes.size(); ++n) {
      BlockNode& node = g_.nodes[n];
      const ReferenceContext context{&node, g_.global_neurons.size()};
      for (size_t k = 0; k < node.neurons.size(); ++k) {
        InputStructure(node.neurons[k], context,
                       "node[" + std::to_string(n) + "].neuron[" + std::to_string(k) + "]");
      }
    }
    const ReferenceContext root{&g_.nodes[0], g_.global_neurons.size()};
    for (size_t k = 0; k < g_.global_neurons.size(); ++k) {
      InputStructure(g_.global_neurons[k], root, "global[" + std::to_string(k) + "]");
    }
  }

  Genome& g_;
  const Description& d_;
  RandomStream& stream_;
  MutationResult result_;
};

}  // namespace

MutationResult Mutate(Genome& genome, const Description& d, RandomStream& stream) {
  return Mutator(genome, d, stream).Run();
}

}  // namespace forage
