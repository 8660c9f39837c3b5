// The measurements of one organism: foraging map, foraging profile, knockout analysis and
// steering assay. For a stored organism each is found in the store when it holds one of the
// same settings (nothing is simulated), and otherwise computed, with the simulations an
// earlier, interrupted run kept, and stored; interrupted, its finished simulations are kept in
// the store for the next run. A genome file's measurement is computed and not stored. What a
// command says about each step comes back in a MeasurementReport.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "engine/evolve/organism_id.h"
#include "engine/forage/foraging_map.h"
#include "engine/forage/knockout.h"
#include "engine/forage/steering_assay.h"
#include "engine/genome/description.h"
#include "engine/genome/genome.h"
#include "engine/sim/evaluator.h"
#include "engine/sim/physics_config.h"
#include "store/lineage_store.h"

namespace forage::run {

// What a measurement is of: a genome with the physics and description it is simulated under
// and a label; for a stored organism also its store, kept open to find and store what is
// measured (null for a genome file).
struct Subject {
  Genome genome;
  PhysicsConfig physics;
  Description description = DefaultDescription();
  std::string label;
  std::optional<store::OrganismContext> organism;
  store::LineageStore* store = nullptr;
};

// Organism `id` of `store` as a subject: its genome under its experiment's physics and
// description, labelled "organism N", the store kept (not owned) to find and store what is
// measured. An experiment whose plugins are not loaded is refused, naming them.
Result<Subject> StoredSubject(store::LineageStore& store, OrganismId id);

// What a subject is knocked out and assayed under: a stored organism, its experiment's own
// protocol (timer, distance, noise, sensors; an engine-4 experiment's as it ran); a genome file,
// the built-in one.
Result<EvaluationSpec> OwnProtocol(const Subject& subject);

// How a measurement went: what a command tells its user.
struct MeasurementReport {
  bool found = false;   // the store held it, and nothing was simulated
  bool stored = false;  // computed and stored
  // Not stored: the store holds a measurement of these settings made by an older forage
  // under the built-in physics (maps and profiles), which is left as it is.
  bool older_kept = false;
  size_t resumed = 0;    // simulations an earlier, interrupted run kept, used again
  size_t discarded = 0;  // kept simulations that did not match their job, simulated again
  // Interrupted (the result's status is kInterrupted): how many of the measurement's
  // simulations finished, and whether they are kept in the store (else `not_kept_because`).
  size_t finished = 0;
  size_t total = 0;
  bool kept = false;
  std::string not_kept_because;  // nothing could be kept: why (a genome file, a control)
  std::string keep_failed;       // keeping them failed: why
};

// Told once the measurement knows how many kept simulations it goes on from (before any is
// simulated), so that a command can say so at once.
using ResumeCallback = std::function<void(size_t resumed)>;

struct MeasurementHooks {
  ProgressCallback progress;
  ResumeCallback resuming;
};

// `storable`: whether this measurement may be stored (an ablated map or profile, or a
// knockout of another ablation than the default, is a control: computed, not stored).
Result<ForagingMap> MeasureMap(const Subject& subject, const MapSettings& settings, bool storable,
                               const Evaluator& evaluator, const MeasurementHooks& hooks,
                               MeasurementReport& report);
Result<ForagingProfile> MeasureProfile(const Subject& subject, const ProfileSettings& settings,
                                       bool storable, const Evaluator& evaluator,
                                       const MeasurementHooks& hooks, MeasurementReport& report);
// `spec`: the organism's own protocol, its food seed the analysis's.
Result<KnockoutReport> MeasureKnockouts(const Subject& subject, const EvaluationSpec& spec,
                                        FoodAblation ablation, bool storable,
                                        const Evaluator& evaluator, const MeasurementHooks& hooks,
                                        MeasurementReport& report);
// The assay and its JSON text (what is stored is what is shown).
struct MeasuredAssay {
  AssayReport report;
  std::string json;
};
Result<MeasuredAssay> MeasureAssay(const Subject& subject, const EvaluationSpec& spec,
                                   const AssaySettings& settings, const Evaluator& evaluator,
                                   const MeasurementHooks& hooks, MeasurementReport& report);

}  // namespace forage::run
