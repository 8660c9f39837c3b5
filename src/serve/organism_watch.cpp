#include "serve/organism_watch.h"

#include <atomic>

#include "engine/evolve/organism_id.h"
#include "engine/util/hex.h"
#include "run/plugin_loader.h"
#include "run/stored_evaluation.h"
#include "viewer/evaluation_recording.h"
#include "viewer/watch_page.h"

namespace forage::serve {

namespace {

std::atomic<int> simulating{0};

// Holds one of the kSimulatingAtOnce places while a page is simulated.
class SimulationPlace {
 public:
  SimulationPlace() : held_(simulating.fetch_add(1) < kSimulatingAtOnce) {
    if (!held_) simulating.fetch_sub(1);
  }
  ~SimulationPlace() {
    if (held_) simulating.fetch_sub(1);
  }
  SimulationPlace(const SimulationPlace&) = delete;
  SimulationPlace& operator=(const SimulationPlace&) = delete;
  bool held() const { return held_; }

 private:
  bool held_;
};

}  // namespace

Reply OrganismWatchPage(const StoreReader& reader, const std::string& id_text, const Query& query) {
  Result<OrganismId> id = PageOrganism(id_text);
  if (!id.ok()) return FailedPage(id.status());
  Result<int64_t> chosen = Parameter(query, "generation", -1);  // -1: its latest
  if (!chosen.ok()) return FailedPage(chosen.status());
  const std::optional<int64_t> generation =
      *chosen < 0 ? std::nullopt : std::optional<int64_t>(*chosen);
  Result<store::LineageStore*> opened = reader.Get();
  if (!opened.ok()) return ErrorPage(503, opened.status().message());
  store::LineageStore& s = **opened;
  if (Result<int64_t> experiment = s.ExperimentOf(*id); experiment.ok()) {
    if (Status st = run::RequirePlugins(s, *experiment); !st.ok()) return FailedPage(st);
  }
  Result<run::StoredEvaluation> stored = run::LoadStoredEvaluation(s, *id, generation);
  if (!stored.ok()) return FailedPage(stored.status());

  SimulationPlace place;
  if (!place.held()) {
    return ErrorPage(503, std::to_string(kSimulatingAtOnce) +
                              " viewer pages are being simulated; try again in a moment");
  }
  Result<viewer::RecordedEvaluation> recorded = viewer::RecordEvaluation(
      stored->genome, stored->spec, stored->physics, stored->growth, nullptr, std::nullopt);
  if (!recorded.ok()) return FailedPage(recorded.status());
  viewer::WatchRecording& recording = recorded->recording;
  const std::string where =
      "generation " + std::to_string(stored->generation) + " of run " + std::to_string(stored->run);
  recording.title = "organism " + id->text() + ", " + where;
  viewer::CheckAgainstStore(recording, Hex64(recorded->result.trajectory_hash),
                            stored->trajectory_hash, where);
  Reply reply{200, "text/html; charset=utf-8", viewer::WatchPage(recording)};
  reply.runs_script = true;
  return reply;
}

}  // namespace forage::serve
