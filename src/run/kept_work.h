// A measurement of a stored organism (a map, profile, knockout analysis or steering assay) that
// keeps its finished simulations in the store when it is interrupted, and goes on from them
// when it is run again. A measurement of a genome file has no store to keep work in.
#pragma once

#include <cstdint>
#include <string>

#include "engine/sim/finished_jobs.h"
#include "store/lineage_store.h"

namespace forage::run {

class KeptWork {
 public:
  // `store` null: nothing is kept. `measurement`: the kind and settings, canonical text.
  KeptWork(store::LineageStore* store, OrganismId organism, std::string measurement);

  // What an earlier, interrupted run of the same measurement kept.
  Status Load();
  // For the instrument: null when nothing can be kept.
  FinishedJobs* jobs() { return store_ ? &jobs_ : nullptr; }
  size_t loaded() const { return loaded_; }
  const FinishedJobs& finished() const { return jobs_; }
  bool keeps() const { return store_ != nullptr; }

  // After the instrument ran: interrupted, its finished simulations are kept (one
  // transaction); otherwise nothing more is needed once the caller stored the measurement.
  Status KeepIfInterrupted(const Status& outcome);
  Status Forget();

 private:
  store::LineageStore* store_;
  OrganismId organism_;
  std::string measurement_;
  FinishedJobs jobs_;
  size_t loaded_ = 0;
};

}  // namespace forage::run
