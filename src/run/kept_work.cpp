#include "run/kept_work.h"

#include <utility>

#include "store/unfinished_jobs.h"

namespace forage::run {

KeptWork::KeptWork(store::LineageStore* store, OrganismId organism, std::string measurement)
    : store_(store), organism_(organism), measurement_(std::move(measurement)) {}

Status KeptWork::Load() {
  if (!store_) return Status::Ok();
  Result<FinishedJobs> kept = store::LoadUnfinishedJobs(*store_, organism_, measurement_);
  if (!kept.ok()) return kept.status();
  jobs_ = std::move(kept).value();
  loaded_ = jobs_.jobs.size();
  return Status::Ok();
}

Status KeptWork::KeepIfInterrupted(const Status& outcome) {
  if (!store_ || outcome.code() != Status::Code::kInterrupted || jobs_.jobs.empty())
    return Status::Ok();
  return store::KeepUnfinishedJobs(*store_, organism_, measurement_, jobs_);
}

Status KeptWork::Forget() {
  if (!store_ || loaded_ == 0) return Status::Ok();
  return store::ForgetUnfinishedJobs(*store_, organism_, measurement_);
}

}  // namespace forage::run
