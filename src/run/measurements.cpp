#include "run/measurements.h"

#include "engine/genome/growth.h"
#include "engine/util/number_format.h"
#include "run/kept_work.h"
#include "run/plugin_loader.h"
#include "store/foraging_store.h"

namespace forage::run {
namespace {

// One measurement computed with the work an earlier, interrupted run kept: interrupted, what
// finished is kept (for a storable measurement of a stored organism); once `save` stored it,
// the kept work is forgotten.
template <typename T>
Result<T> WithKeptWork(const Subject& subject, bool storable, std::string measurement,
                       const MeasurementHooks& hooks, MeasurementReport& report,
                       const std::function<Result<T>(FinishedJobs*)>& compute,
                       const std::function<Status(const T&)>& save) {
  const bool keeps = storable && subject.store != nullptr && subject.organism.has_value();
  KeptWork work(keeps ? subject.store : nullptr, keeps ? subject.organism->organism : OrganismId(),
                std::move(measurement));
  if (!subject.store) {
    report.not_kept_because =
        "the measurement of a genome file is not stored (name a stored organism to keep work)";
  } else if (!storable) {
    report.not_kept_because = "this measurement is not stored";
  }
  if (Status s = work.Load(); !s.ok()) return s;
  report.resumed = work.loaded();
  if (report.resumed > 0 && hooks.resuming) hooks.resuming(report.resumed);
  Result<T> result = compute(work.jobs());
  const FinishedJobs& finished = work.finished();
  report.discarded = finished.discarded;
  if (!result.ok()) {
    if (result.status().code() != Status::Code::kInterrupted) return result.status();
    report.finished = finished.jobs.size();
    report.total = finished.total;
    if (work.keeps()) {
      if (Status s = work.KeepIfInterrupted(result.status()); !s.ok()) {
        report.keep_failed = s.message();
        return result.status();
      }
      report.kept = true;
    }
    return result.status();
  }
  if (storable && subject.store != nullptr) {
    if (Status s = save(*result); !s.ok()) return s;
    if (Status s = work.Forget(); !s.ok()) return s;
  }
  return result;
}

// Canonical texts of what a kept simulation belongs to.
std::string MapMeasurement(const MapSettings& s) {
  std::string text = "map resolution " + std::to_string(s.resolution) + " timer " +
                     FormatDouble(s.timer) + " settle " + FormatDouble(s.settle_time) + " radius " +
                     FormatDouble(s.absorption_radius);
  if (s.conditional)
    text += " first " + FormatDouble((*s.conditional)[0]) + "," + FormatDouble((*s.conditional)[1]);
  return text;
}

std::string ProfileMeasurement(const ProfileSettings& s) {
  return "profile foods " + std::to_string(s.foods) + " trials " + std::to_string(s.trials) +
         " timer " + FormatDouble(s.timer) + " settle " + FormatDouble(s.settle_time) + " radius " +
         FormatDouble(s.absorption_radius) + " seed " + std::to_string(s.seed);
}

GrowthOptions GrowthOf(const Subject& subject) {
  return GrowthOptions::FromDescription(subject.description);
}

}  // namespace

Result<Subject> StoredSubject(store::LineageStore& store, OrganismId id) {
  if (Result<int64_t> experiment = store.ExperimentOf(id); experiment.ok()) {
    if (Status s = RequirePlugins(store, *experiment); !s.ok()) return s;
  }
  Result<store::OrganismContext> organism = store.Organism(id);
  if (!organism.ok()) return organism.status();
  Subject subject;
  subject.genome = organism->genome;
  subject.physics = organism->physics;
  subject.description = organism->description;
  subject.label = "organism " + id.text();
  subject.organism = std::move(organism).value();
  subject.store = &store;
  return subject;
}

Result<EvaluationSpec> OwnProtocol(const Subject& subject) {
  if (!subject.organism) return EvaluationSpec{};
  Result<ExperimentConfig> config =
      subject.store->StoredExperimentConfig(subject.organism->experiment_id);
  if (!config.ok()) return config.status();
  return config->evaluation;
}

Result<ForagingMap> MeasureMap(const Subject& subject, const MapSettings& settings, bool storable,
                               const Evaluator& evaluator, const MeasurementHooks& hooks,
                               MeasurementReport& report) {
  storable = storable && subject.store != nullptr && subject.organism.has_value();
  if (storable) {
    Result<std::optional<ForagingMap>> found =
        store::FindMap(*subject.store, *subject.organism, settings);
    if (!found.ok()) return found.status();
    if (*found) {
      report.found = true;
      return std::move(**found);
    }
  }
  return WithKeptWork<ForagingMap>(
      subject, storable, MapMeasurement(settings), hooks, report,
      [&](FinishedJobs* kept) {
        return ComputeMap(subject.genome, settings, subject.physics, GrowthOf(subject), evaluator,
                          hooks.progress, kept);
      },
      [&](const ForagingMap& map) -> Status {
        Result<std::optional<int64_t>> id = store::SaveMap(*subject.store, *subject.organism, map);
        if (!id.ok()) return id.status();
        report.stored = id->has_value();
        report.older_kept = !id->has_value();
        return Status::Ok();
      });
}

Result<ForagingProfile> MeasureProfile(const Subject& subject, const ProfileSettings& settings,
                                       bool storable, const Evaluator& evaluator,
                                       const MeasurementHooks& hooks, MeasurementReport& report) {
  storable = storable && subject.store != nullptr && subject.organism.has_value();
  if (storable) {
    Result<std::optional<ForagingProfile>> found =
        store::FindProfile(*subject.store, *subject.organism, settings);
    if (!found.ok()) return found.status();
    if (*found) {
      report.found = true;
      return std::move(**found);
    }
  }
  return WithKeptWork<ForagingProfile>(
      subject, storable, ProfileMeasurement(settings), hooks, report,
      [&](FinishedJobs* kept) {
        return ComputeProfile(subject.genome, settings, subject.physics, GrowthOf(subject),
                              evaluator, hooks.progress, kept);
      },
      [&](const ForagingProfile& profile) -> Status {
        Result<std::optional<int64_t>> id =
            store::SaveProfile(*subject.store, *subject.organism, profile);
        if (!id.ok()) return id.status();
        report.stored = id->has_value();
        report.older_kept = !id->has_value();
        return Status::Ok();
      });
}

Result<KnockoutReport> MeasureKnockouts(const Subject& subject, const EvaluationSpec& spec,
                                        FoodAblation ablation, bool storable,
                                        const Evaluator& evaluator, const MeasurementHooks& hooks,
                                        MeasurementReport& report) {
  storable = storable && subject.store != nullptr && subject.organism.has_value();
  if (storable) {
    Result<std::optional<KnockoutReport>> found =
        store::FindKnockouts(*subject.store, *subject.organism, spec.food_seed);
    if (!found.ok()) return found.status();
    if (*found) {
      report.found = true;
      return std::move(**found);
    }
  }
  return WithKeptWork<KnockoutReport>(
      subject, storable,
      "knockout food seed " + std::to_string(spec.food_seed) + " ablation " +
          std::string(Name(ablation)),
      hooks, report,
      [&](FinishedJobs* kept) -> Result<KnockoutReport> {
        Result<KnockoutReport> r =
            ComputeKnockouts(subject.genome, spec, subject.physics, GrowthOf(subject), evaluator,
                             ablation, hooks.progress, kept);
        if (r.ok() && !r->valid)
          return Status::InvalidInput(subject.label + " is not simulated (" + r->invalid_reason +
                                      "); nothing to knock out");
        return r;
      },
      [&](const KnockoutReport& r) -> Status {
        Result<int64_t> id =
            store::SaveKnockouts(*subject.store, *subject.organism, spec.food_seed, r);
        if (!id.ok()) return id.status();
        report.stored = true;
        return Status::Ok();
      });
}

Result<MeasuredAssay> MeasureAssay(const Subject& subject, const EvaluationSpec& spec,
                                   const AssaySettings& settings, const Evaluator& evaluator,
                                   const MeasurementHooks& hooks, MeasurementReport& report) {
  const std::string protocol = settings.ProtocolText(spec);
  const bool storable = subject.store != nullptr && subject.organism.has_value();
  if (storable) {
    Result<std::optional<store::StoredAssay>> found =
        store::FindAssay(*subject.store, *subject.organism, protocol);
    if (!found.ok()) return found.status();
    if (*found) {
      report.found = true;
      return MeasuredAssay{std::move((*found)->report), std::move((*found)->json)};
    }
  }
  std::string json;
  Result<AssayReport> measured = WithKeptWork<AssayReport>(
      subject, storable, "assay " + protocol, hooks, report,
      [&](FinishedJobs* kept) -> Result<AssayReport> {
        Result<AssayReport> r =
            RunSteeringAssay(subject.genome, spec, settings, subject.physics, GrowthOf(subject),
                             evaluator, hooks.progress, kept);
        if (r.ok() && !r->valid)
          return Status::InvalidInput(subject.label + " is not simulated (" + r->invalid_reason +
                                      "); nothing to assay");
        return r;
      },
      [&](const AssayReport& r) -> Status {
        json = AssayJson(r, settings);  // what is stored is what is shown
        Result<int64_t> id = store::SaveAssay(*subject.store, *subject.organism, protocol, r, json);
        if (!id.ok()) return id.status();
        report.stored = true;
        return Status::Ok();
      });
  if (!measured.ok()) return measured.status();
  if (json.empty()) json = AssayJson(*measured, settings);
  return MeasuredAssay{std::move(measured).value(), std::move(json)};
}

}  // namespace forage::run
