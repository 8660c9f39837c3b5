#include "engine/evolve/selection.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "engine/rng/distributions.h"

namespace forage {
namespace {

// Roulette weights: fitness itself; non-positive and NaN weigh 0; if infinite fitness exists,
// only those compete (uniformly); if nothing weighs anything, all compete uniformly.
std::vector<double> RouletteWeights(const std::vector<Candidate>& all,
                                    const std::vector<size_t>& pool) {
  std::vector<double> w;
  bool any_infinite = false;
  for (size_t i : pool) any_infinite |= std::isinf(all[i].fitness) && all[i].fitness > 0;
  double total = 0;
  for (size_t i : pool) {
    const double f = all[i].fitness;
    double weight = 0;
    if (any_infinite) {
      weight = std::isinf(f) && f > 0 ? 1.0 : 0.0;
    } else {
      weight = f > 0 ? f : 0.0;
    }
    w.push_back(weight);
    total += weight;
  }
  if (!(total > 0) || !std::isfinite(total)) std::fill(w.begin(), w.end(), 1.0);
  return w;
}

}  // namespace

std::vector<Pick> SelectSurvivors(const std::vector<Candidate>& candidates,
                                  const std::vector<SelectionStep>& steps, uint32_t tournament_size,
                                  RandomStream& stream) {
  std::vector<Pick> picks;
  std::vector<bool> taken(candidates.size(), false);  // by an earlier method
  for (const SelectionStep& step : steps) {
    std::vector<size_t> pool;
    for (size_t i = 0; i < candidates.size(); ++i) {
      if (!taken[i]) pool.push_back(i);
    }
    if (pool.empty() || step.slots == 0) continue;
    std::vector<size_t> chosen;
    switch (step.method) {
      case SelectionMethod::kElite: {
        std::vector<size_t> order = pool;
        std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
          return candidates[a].fitness > candidates[b].fitness;
        });
        for (size_t k = 0; k < step.slots && k < order.size(); ++k) chosen.push_back(order[k]);
        break;
      }
      case SelectionMethod::kRoulette: {
        const std::vector<double> weights = RouletteWeights(candidates, pool);
        for (uint32_t k = 0; k < step.slots; ++k)
          chosen.push_back(pool[WeightedIndex(stream, weights)]);
        break;
      }
      case SelectionMethod::kTournament: {
        const auto last = static_cast<int64_t>(pool.size()) - 1;
        for (uint32_t k = 0; k < step.slots; ++k) {
          size_t best = pool[static_cast<size_t>(UniformInt(stream, 0, last))];
          for (uint32_t round = 1; round < tournament_size; ++round) {
            const size_t other = pool[static_cast<size_t>(UniformInt(stream, 0, last))];
            if (candidates[other].fitness > candidates[best].fitness ||
                (candidates[other].fitness == candidates[best].fitness && other < best)) {
              best = other;
            }
          }
          chosen.push_back(best);
        }
        break;
      }
    }
    for (size_t i : chosen) {
      picks.push_back({candidates[i].organism, step.method});
      taken[i] = true;
    }
  }
  return picks;
}

}  // namespace forage
