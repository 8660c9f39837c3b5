#include "engine/evolve/evolution.h"

#include <algorithm>
#include <set>

#include "engine/genome/variation.h"
#include "engine/rng/distributions.h"
#include "engine/sim/evaluator.h"

namespace forage {

uint64_t FoodSeed(const RunIdentity& id, uint32_t generation) {
  RandomStream stream(id.seed, Purpose::kFoodPlacement, id.run, generation);
  return stream.NextU64() >> 1;  // 63 bits: stores as a non-negative SQLite integer
}

uint64_t DrawId(uint32_t slot, uint32_t attempt) {
  return uint64_t{slot} | (uint64_t{attempt} << 32);
}

namespace {

// Draws `draw(attempt)` until it passes the validity test or the config allows no more: the
// drawn birth, with the failed draws appended to `rejected`.
template <typename Draw>
Result<Birth> DrawValid(const ExperimentConfig& config, const GrowthOptions& growth,
                        uint32_t generation, uint32_t slot, std::vector<RejectedDraw>* rejected,
                        Draw draw) {
  for (uint32_t attempt = 0;; ++attempt) {
    Birth b = draw(attempt);
    if (config.invalid == InvalidPolicy::kKeep) return b;
    Result<std::string> reason =
        InvalidReason(*b.genome, config.evaluation, config.physics, growth);
    if (!reason.ok()) return reason.status();
    if (reason->empty()) return b;
    if (rejected != nullptr)
      rejected->push_back({generation, slot, attempt, b.op, b.parent1, b.parent2, *reason});
    if (attempt + 1 >= config.max_redraws) {
      return Status::InvalidInput(
          "generation " + std::to_string(generation) + ", slot " + std::to_string(slot) + ": " +
          std::to_string(config.max_redraws) + " draws, none valid (the last: " + *reason +
          "); the genome description or the survivors cannot produce valid organisms (raise "
          "reproduction.max_redraws, or change the description)");
    }
  }
}

}  // namespace

Result<std::vector<Birth>> InitialPopulation(const ExperimentConfig& config, const Description& d,
                                             const RunIdentity& id, uint64_t first_id,
                                             const Genome* seed_genome, uint64_t seed_organism,
                                             std::vector<RejectedDraw>* rejected) {
  std::vector<Birth> births;
  std::shared_ptr<const Genome> seed =
      seed_genome != nullptr ? std::make_shared<const Genome>(*seed_genome) : nullptr;
  const GrowthOptions growth = GrowthOptions::FromDescription(d);
  if (seed && config.invalid == InvalidPolicy::kRedraw) {
    // Exact clones cannot be drawn again: an invalid seed fills no slot.
    Result<std::string> reason = InvalidReason(*seed, config.evaluation, config.physics, growth);
    if (!reason.ok()) return reason.status();
    if (!reason->empty()) {
      return Status::InvalidInput("seed organism " + std::to_string(seed_organism) +
                                  " is invalid under this experiment (" + *reason +
                                  "): its clones could fill no slot");
    }
  }
  for (uint32_t slot = 0; slot < config.population; ++slot) {
    Result<Birth> drawn = DrawValid(config, growth, 0, slot, rejected, [&](uint32_t attempt) {
      Birth b;
      b.slot = slot;
      b.key = StreamKey{id.seed, Purpose::kRandomGenome, id.run, 0, DrawId(slot, attempt)};
      if (seed) {
        b.op = Operator::kSeeded;  // exact clones: the seed's genome, shared, no mutation
        b.parent1 = seed_organism;
        b.genome = seed;
      } else {
        RandomStream stream(b.key);
        b.genome = std::make_shared<const Genome>(RandomGenome(d, stream));
      }
      return b;
    });
    if (!drawn.ok()) return drawn.status();
    drawn->organism = first_id + slot;
    births.push_back(std::move(drawn).value());
  }
  return births;
}

namespace {

Birth Breed(const ExperimentConfig& config, const Description& d, const RunIdentity& id,
            uint32_t generation, uint32_t slot, uint32_t attempt,
            const std::vector<Member>& survivors) {
  Birth b;
  b.slot = slot;
  const uint64_t draw = DrawId(slot, attempt);
  b.key = StreamKey{id.seed, Purpose::kReproduction, id.run, generation, draw};
  RandomStream choice(b.key);
  const auto last = static_cast<int64_t>(survivors.size()) - 1;
  Genome child;
  if (Bernoulli(choice, config.clone_probability)) {
    const Member& parent = survivors[static_cast<size_t>(UniformInt(choice, 0, last))];
    b.op = Operator::kClone;
    b.parent1 = parent.organism;
    child = *parent.genome;
  } else {
    const auto first = static_cast<size_t>(UniformInt(choice, 0, last));
    size_t second = first;
    if (survivors.size() > 1) {  // two different survivor slots
      second = static_cast<size_t>(UniformInt(choice, 0, last - 1));
      if (second >= first) ++second;
    }
    const bool graft = Bernoulli(choice, config.graft_probability);
    b.op = graft ? Operator::kGraft : Operator::kCrossover;
    b.parent1 = survivors[first].organism;
    b.parent2 = survivors[second].organism;
    RandomStream splice(id.seed, graft ? Purpose::kGraft : Purpose::kCrossover, id.run, generation,
                        draw);
    RecombinationResult r =
        graft ? Graft(*survivors[first].genome, *survivors[second].genome, d, splice)
              : Crossover(*survivors[first].genome, *survivors[second].genome, d, splice);
    child = std::move(r.child);
    b.splice_events = std::move(r.events);
  }
  RandomStream mutation(id.seed, Purpose::kMutation, id.run, generation, draw);
  b.mutation_events = Mutate(child, d, mutation).events;
  b.genome = std::make_shared<const Genome>(std::move(child));
  return b;
}

}  // namespace

uint32_t BirthsPerGeneration(const ExperimentConfig& config) {
  uint32_t survivors = 0;
  for (const SelectionStep& step : config.SurvivorSlots()) survivors += step.slots;
  return config.population - std::min(survivors, config.population);
}

uint64_t OrganismsPerRun(const ExperimentConfig& config) {
  return config.population +
         uint64_t{BirthsPerGeneration(config)} * (std::max<uint32_t>(config.generations, 1) - 1);
}

uint64_t FirstIdBornInto(const ExperimentConfig& config, uint64_t run_first, uint32_t generation) {
  if (generation == 0) return run_first;
  return run_first + config.population + uint64_t{BirthsPerGeneration(config)} * (generation - 1);
}

GenerationJobs PrepareGeneration(const ExperimentConfig& config, const RunIdentity& id,
                                 uint32_t generation, const std::vector<Member>& population) {
  GenerationJobs g;
  g.generation = generation;
  g.food_seed = FoodSeed(id, generation);
  // Each distinct organism is evaluated once; a survivor picked twice fills two slots.
  std::set<uint64_t> seen;
  EvaluationSpec spec = config.evaluation;
  spec.food_seed = g.food_seed;
  for (const Member& m : population) {
    if (seen.insert(m.organism).second) {
      g.evaluated.push_back(m.organism);
      g.jobs.push_back({m.genome.get(), spec});
    }
  }
  return g;
}

Result<GenerationOutcome> RunGeneration(const ExperimentConfig& config, const Description& d,
                                        const RunIdentity& id, uint32_t generation,
                                        const std::vector<Member>& population, uint64_t next_id,
                                        const Evaluator& evaluator) {
  GenerationJobs jobs = PrepareGeneration(config, id, generation, population);
  const GrowthOptions growth = GrowthOptions::FromDescription(d);
  Result<std::vector<EvaluationResult>> results =
      evaluator.EvaluateAll(jobs.jobs, config.physics, growth);
  if (!results.ok()) return results.status();
  return FinishGeneration(config, d, id, population, std::move(jobs), std::move(results).value(),
                          next_id);
}

Result<GenerationOutcome> FinishGeneration(const ExperimentConfig& config, const Description& d,
                                           const RunIdentity& id,
                                           const std::vector<Member>& population,
                                           GenerationJobs jobs,
                                           std::vector<EvaluationResult> results,
                                           uint64_t next_id) {
  if (results.size() != jobs.jobs.size()) {
    return Status::Internal("generation " + std::to_string(jobs.generation) + ": " +
                            std::to_string(results.size()) + " results for " +
                            std::to_string(jobs.jobs.size()) + " jobs");
  }
  const uint32_t generation = jobs.generation;
  GenerationOutcome out;
  out.generation = generation;
  out.food_seed = jobs.food_seed;
  out.evaluated = std::move(jobs.evaluated);
  out.evaluations = std::move(results);
  if (generation + 1 >= config.generations) return out;

  std::vector<Candidate> candidates;
  for (size_t i = 0; i < out.evaluated.size(); ++i) {
    candidates.push_back(
        {out.evaluated[i], out.evaluations[i].valid ? out.evaluations[i].fitness : 0.0});
  }
  RandomStream selection(id.seed, Purpose::kSelection, id.run, generation);
  out.survivors =
      SelectSurvivors(candidates, config.SurvivorSlots(), config.tournament_size, selection);

  std::vector<Member> survivors;
  for (const Pick& p : out.survivors) {
    for (const Member& m : population) {
      if (m.organism == p.organism) {
        survivors.push_back(m);
        break;
      }
    }
  }
  out.next_population = survivors;
  const GrowthOptions growth = GrowthOptions::FromDescription(d);
  for (auto slot = static_cast<uint32_t>(survivors.size()); slot < config.population; ++slot) {
    Result<Birth> drawn =
        DrawValid(config, growth, generation + 1, slot, &out.rejected, [&](uint32_t attempt) {
          return Breed(config, d, id, generation + 1, slot, attempt, survivors);
        });
    if (!drawn.ok()) return drawn.status();
    Birth b = std::move(drawn).value();
    b.organism = next_id++;
    out.next_population.push_back({b.organism, b.genome});
    out.births.push_back(std::move(b));
  }
  return out;
}

}  // namespace forage
