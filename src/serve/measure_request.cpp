#include "serve/measure_request.h"

#include <cmath>
#include <mutex>

#include "engine/sim/evaluator.h"
#include "engine/util/number_format.h"
#include "run/measurements.h"
#include "serve/html.h"
#include "store/lineage_store.h"

namespace forage::serve {

namespace {

std::mutex measuring;

std::string Fixed(double v, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

// Where the measurement came from, as its page says it.
std::string Provenance(const run::MeasurementReport& r) {
  if (r.found) return "found in the store; nothing was simulated";
  if (r.stored) {
    return "computed and stored" + (r.resumed > 0 ? ", going on from " + std::to_string(r.resumed) +
                                                        " simulation(s) an interrupted run kept"
                                                  : std::string());
  }
  if (r.older_kept)
    return "computed, not stored: the store holds one of these settings made by an older forage";
  return "computed, not stored";
}

std::string MapSummary(const ForagingMap& map) {
  size_t reached = 0, missed = 0;
  double mean = 0;
  for (const MapCell& c : map.cells) {
    reached += c.absorbed ? 1 : 0;
    missed += c.missed_first ? 1 : 0;
    mean += c.speed;
  }
  const double n = static_cast<double>(map.cells.size());
  return std::to_string(map.cells.size()) + " cells, " + std::to_string(reached) + " reached (" +
         Fixed(100.0 * static_cast<double>(reached) / n, 1) + " %), " + std::to_string(missed) +
         " with the first food missed, mean approach speed " + Fixed(mean / n, 3) + " m/s";
}

}  // namespace

Reply MeasureFromPage(const std::string& db, const std::string& organism_text,
                      const std::string& kind, unsigned threads) {
  Result<OrganismId> id = PageOrganism(organism_text);
  if (!id.ok()) return FailedPage(id.status());
  if (kind != "map" && kind != "assay") {
    return ErrorPage(400, "measure '" + (kind.size() > 40 ? kind.substr(0, 40) + "..." : kind) +
                              "': the page measures a map or an assay");
  }
  std::unique_lock<std::mutex> one(measuring, std::try_to_lock);
  if (!one.owns_lock())
    return ErrorPage(503, "a measurement is running; try again when it has finished");
  Result<std::unique_ptr<store::LineageStore>> store =
      store::LineageStore::Open(db, store::LineageStore::Mode::kAppend);
  if (!store.ok()) return FailedPage(store.status());
  Result<run::Subject> subject = run::StoredSubject(**store, *id);
  if (!subject.ok()) return FailedPage(subject.status());
  const LocalEvaluator evaluator(threads);
  run::MeasurementReport report;
  std::string body;
  if (kind == "map") {
    Result<ForagingMap> map = run::MeasureMap(*subject, MapSettings{}, true, evaluator, {}, report);
    if (!map.ok()) return FailedPage(map.status());
    body = "<p>Foraging map of organism " + id->text() + " (" +
           std::to_string(MapSettings{}.resolution) + " x " +
           std::to_string(MapSettings{}.resolution) + ", timer " +
           FormatDouble(MapSettings{}.timer) + " s): " + Escape(Provenance(report)) + ".</p>\n<p>" +
           Escape(MapSummary(*map)) + "</p>\n";
  } else {
    Result<EvaluationSpec> spec = run::OwnProtocol(*subject);
    if (!spec.ok()) return FailedPage(spec.status());
    Result<run::MeasuredAssay> assay =
        run::MeasureAssay(*subject, *spec, AssaySettings{}, evaluator, {}, report);
    if (!assay.ok()) return FailedPage(assay.status());
    body = "<p>Steering assay of organism " + id->text() + ": " + Escape(Provenance(report)) +
           ".</p>\n<p>" + Escape(assay->report.reading) + "</p>\n";
  }
  body +=
      "<p><a href=\"/organism/" + id->text() + "\">back to organism " + id->text() + "</a></p>\n";
  return Reply{200, "text/html; charset=utf-8",
               PageHtml("Organism " + id->text() + ": " + kind, body)};
}

}  // namespace forage::serve
