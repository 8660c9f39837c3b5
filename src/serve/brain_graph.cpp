#include "serve/brain_graph.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "engine/genome/neuron_type.h"

namespace forage::serve {

using figure::Anchor;
using figure::CircleMark;
using figure::Colour;
using figure::LineMark;
using figure::TextMark;

namespace {

constexpr Colour kInk{25, 25, 25};
constexpr Colour kPositive{0, 114, 178};
constexpr Colour kNegative{213, 94, 0};
constexpr double kRow = 22, kTop = 56, kLeft = 150, kColumn = 260, kRadius = 6;

struct Node {
  double x = 0, y = 0;
};

std::string SensorName(const SensorLayout& layout, uint32_t slot,
                       const std::vector<uint32_t>& food_slots) {
  const auto food = std::find(food_slots.begin(), food_slots.end(), slot);
  if (food != food_slots.end()) return "food " + std::to_string(food - food_slots.begin() + 1);
  if (slot < layout.local_count * layout.blocks)
    return "block " + std::to_string(slot / layout.local_count) + " s" +
           std::to_string(slot % layout.local_count);
  return "global s" + std::to_string(slot - layout.local_count * layout.blocks);
}

}  // namespace

figure::Figure BrainGraph(const Wiring& w, const std::vector<uint32_t>& food_slots) {
  std::vector<uint32_t> sensors;
  for (uint32_t s = 0; s < w.reads_sensor.size(); ++s)
    if (w.reads_sensor[s]) sensors.push_back(s);
  const size_t rows = std::max({sensors.size(), w.neurons.size(), w.effectors.size(), size_t{1}});
  figure::Figure f;
  f.width = kLeft + 2 * kColumn + 170;
  f.height = kTop + kRow * static_cast<double>(rows) + 30;
  auto column_y = [&](size_t i, size_t count) {
    return kTop +
           kRow * (static_cast<double>(i) +
                   (static_cast<double>(rows) - static_cast<double>(count)) / 2.0) +
           kRow / 2;
  };
  std::map<uint32_t, Node> sensor_at;
  for (size_t i = 0; i < sensors.size(); ++i)
    sensor_at[sensors[i]] = {kLeft, column_y(i, sensors.size())};
  std::vector<Node> neuron_at(w.neurons.size()), effector_at(w.effectors.size());
  for (size_t i = 0; i < w.neurons.size(); ++i)
    neuron_at[i] = {kLeft + kColumn, column_y(i, w.neurons.size())};
  for (size_t i = 0; i < w.effectors.size(); ++i)
    effector_at[i] = {kLeft + 2 * kColumn, column_y(i, w.effectors.size())};

  double strongest = 1e-9;
  auto each_input = [&](auto&& visit) {
    for (size_t n = 0; n < w.neurons.size(); ++n)
      for (const ResolvedInput& in : w.neurons[n].inputs) visit(in, neuron_at[n]);
    for (size_t e = 0; e < w.effectors.size(); ++e) visit(w.effectors[e], effector_at[e]);
  };
  each_input([&](const ResolvedInput& in, const Node&) {
    if (in.kind == ResolvedInput::Kind::kSensor || in.kind == ResolvedInput::Kind::kNeuron)
      strongest = std::max(strongest, std::fabs(in.weight));
  });
  each_input([&](const ResolvedInput& in, const Node& to) {
    const Node* from = nullptr;
    if (in.kind == ResolvedInput::Kind::kSensor && sensor_at.count(in.slot))
      from = &sensor_at[in.slot];
    if (in.kind == ResolvedInput::Kind::kNeuron && in.slot < neuron_at.size())
      from = &neuron_at[in.slot];
    if (from == nullptr) return;
    const double width = 0.4 + 2.4 * std::fabs(in.weight) / strongest;
    const Colour colour = in.weight >= 0 ? kPositive : kNegative;
    if (from->x >= to.x) {
      // A connection within the neuron column: a bend to the left, away from the labels.
      const double bulge = 30 + std::fabs(from->y - to.y) * 0.12;
      f.Add(LineMark{{{from->x, from->y}, {from->x - bulge, (from->y + to.y) / 2}, {to.x, to.y}},
                     colour,
                     width,
                     true});
    } else {
      f.Add(LineMark{{{from->x, from->y}, {to.x, to.y}}, colour, width, false});
    }
  });
  auto node = [&](const Node& at, const std::string& label, Anchor anchor, Colour fill) {
    f.Add(CircleMark{at.x, at.y, kRadius, fill, kInk, 1});
    const double dx = anchor == Anchor::kEnd ? -kRadius - 4 : kRadius + 4;
    f.Add(TextMark{at.x + dx, at.y + 4, label, 11, anchor, kInk, false, 0, ""});
  };
  for (const auto& [slot, at] : sensor_at) {
    const bool food = std::find(food_slots.begin(), food_slots.end(), slot) != food_slots.end();
    node(at, SensorName(w.sensors, slot, food_slots), Anchor::kEnd,
         food ? Colour{230, 159, 0} : Colour{240, 240, 240});
  }
  for (size_t n = 0; n < w.neurons.size(); ++n) {
    const NeuronInstance& neuron = w.neurons[n];
    const std::string where = neuron.block >= 0 ? "b" + std::to_string(neuron.block) : "global";
    node(neuron_at[n],
         std::to_string(n) + " " + std::string(Info(neuron.type).name) + " (" + where + ")",
         Anchor::kStart,
         n < w.silenced.size() && w.silenced[n] ? Colour{150, 150, 150} : Colour{255, 255, 255});
  }
  for (size_t e = 0; e < w.effectors.size(); ++e) {
    node(effector_at[e],
         "joint " + std::to_string(e < w.effector_block.size() ? w.effector_block[e] : 0) +
             " dof " + std::to_string(e < w.effector_dof.size() ? w.effector_dof[e] : 0),
         Anchor::kStart, Colour{0, 158, 115});
  }
  const double heading = 30;
  f.Add(TextMark{kLeft, heading, "sensors read (" + std::to_string(sensors.size()) + ")", 12,
                 Anchor::kEnd, kInk, true, 0, ""});
  f.Add(TextMark{kLeft + kColumn, heading, "neurons (" + std::to_string(w.neurons.size()) + ")", 12,
                 Anchor::kMiddle, kInk, true, 0, ""});
  f.Add(TextMark{kLeft + 2 * kColumn, heading,
                 "effectors (" + std::to_string(w.effectors.size()) + ")", 12, Anchor::kMiddle,
                 kInk, true, 0, ""});
  return f;
}

}  // namespace forage::serve
