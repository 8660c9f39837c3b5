#include "serve/pages.h"

#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/brain/wiring.h"
#include "engine/evolve/organism_id.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/genome_summary.h"
#include "engine/genome/growth.h"
#include "engine/sim/sensor_set.h"
#include "engine/util/number_format.h"
#include "figure/plots.h"
#include "serve/brain_graph.h"
#include "serve/census_figure.h"
#include "serve/html.h"
#include "store/browse_queries.h"
#include "store/store_queries.h"
#include "store/world_store.h"

namespace forage::serve {

namespace {

Reply Html(const std::string& title, const std::string& body) {
  return Reply{200, "text/html; charset=utf-8", PageHtml(title, body)};
}

// A page's id: a whole number in [1, 2^63 - 1], or the reason it is not one.
Result<int64_t> PageId(const std::string& what, const std::string& text) {
  const std::optional<int64_t> v = ParseInt64(text);
  if (!v || *v < 1) {
    return Status::InvalidInput("'" + (text.size() > 40 ? text.substr(0, 40) + "..." : text) +
                                "' is not " + what + " id (a positive integer)");
  }
  return *v;
}

std::string Figure(const figure::Figure& f) {
  std::string svg = figure::SvgDocument(f);
  // Inline in the page: without the XML declaration.
  if (svg.rfind("<?xml", 0) == 0) svg = svg.substr(svg.find('\n') + 1);
  return "<figure>" + svg + "</figure>\n";
}

std::string Section(const std::string& heading, const std::string& body) {
  return "<h2>" + Escape(heading) + "</h2>\n" + body;
}

std::string Pre(const std::string& text) {
  return "<pre>" + Escape(text) + "</pre>\n";
}

std::string Link(const std::string& href, const std::string& text) {
  return "<a href=\"" + Escape(href) + "\">" + Escape(text) + "</a>";
}

// The repeats' histories of an experiment's runs (at most 50 runs), for its figure.
Result<std::vector<figure::RepeatHistory>> Repeats(store::LineageStore& s,
                                                   const store::Table& runs) {
  std::vector<figure::RepeatHistory> repeats;
  for (size_t i = 0; i < runs.rows.size() && i < 50; ++i) {
    const int64_t run = std::get<int64_t>(runs.rows[i][0]);
    Result<store::Table> t = store::HistoryOf(s, run);
    if (!t.ok()) return t.status();
    figure::RepeatHistory r{
        "repeat " + ValueText(runs.rows[i][1]) + " (run " + std::to_string(run) + ")", {}};
    for (const store::Row& row : t->rows)
      r.best.push_back({std::get<int64_t>(row[0]), std::get<double>(row[1])});
    repeats.push_back(std::move(r));
  }
  return repeats;
}

// The tree around an organism: its nearest ancestors along the line of descent (first
// parents), then the organism, then its children with how many children each has, every one a
// link to its own page and tree.
std::string PhylogenyTree(const store::Table& lineage, const store::Table& children,
                          OrganismId self) {
  const size_t shown = std::min<size_t>(lineage.rows.size(), 6);  // the organism and 5 above
  const size_t first = lineage.rows.size() - shown;
  std::string out = "<ul class=\"tree\">";
  if (first > 0)
    out += "<li class=\"muted\">" + std::to_string(first) +
           " older ancestors (the line of descent below)<ul>";
  for (size_t i = first; i < lineage.rows.size(); ++i) {
    const store::Row& r = lineage.rows[i];
    const std::string id = ValueText(r[0]);
    const std::string label = "generation " + ValueText(r[3]) + ", " + ValueText(r[4]) +
                              ", best fitness " + ValueText(r[6]);
    out += "<li>" +
           (id == self.text() ? "<b>organism " + id + "</b>"
                              : Link("/organism/" + id, "organism " + id)) +
           " <span class=\"muted\">" + Escape(label) + "</span><ul>";
  }
  for (const store::Row& c : children.rows) {
    const std::string id = ValueText(c[0]);
    out += "<li>" + Link("/organism/" + id, "organism " + id) +
           " <span class=\"muted\">generation " + ValueText(c[2]) + ", " + Escape(ValueText(c[3])) +
           ", best fitness " + ValueText(c[4]) + ", " + ValueText(c[5]) + " children</span></li>";
  }
  if (children.rows.empty()) out += "<li class=\"muted\">no children</li>";
  for (size_t i = first; i < lineage.rows.size(); ++i) out += "</ul></li>";
  if (first > 0) out += "</ul></li>";
  return out + "</ul>\n";
}

// The 3D viewer of the organism's latest evaluation, simulated when the frame loads.
std::string ViewerFrame(OrganismId id, bool evaluated) {
  if (!evaluated) {
    return "<h2>Watch it</h2>\n<p class=\"muted\">never evaluated: nothing to watch</p>\n";
  }
  const std::string watch = "/organism/" + id.text() + "/watch";
  return "<h2>Watch it</h2>\n<iframe class=\"viewer\" src=\"" + watch +
         "\" title=\"3D viewer of organism " + id.text() +
         "\"></iframe>\n<p class=\"muted\">its latest evaluation simulated again from the "
         "store's genome, seed and physics; the viewer says whether the trajectory matches the "
         "store. " +
         Link(watch, "open it full size") + "</p>\n";
}

// The organism's history: its ancestors' best fitness in its own run over the run's best and
// median (the run's history).
std::string DescentHistory(store::LineageStore& s, const store::Table& lineage, OrganismId self) {
  if (lineage.rows.empty()) return "";
  const store::Row& own = lineage.rows.back();
  if (!std::holds_alternative<int64_t>(own[2])) return "";
  const int64_t run = std::get<int64_t>(own[2]);
  figure::FitnessPoints descent, best, median;
  for (const store::Row& r : lineage.rows) {
    if (r[2] != own[2] || !std::holds_alternative<double>(r[6])) continue;
    descent.push_back({std::get<int64_t>(r[3]), std::get<double>(r[6])});
  }
  Result<store::Table> history = store::HistoryOf(s, run);
  if (!history.ok()) return "";
  for (const store::Row& row : history->rows) {
    best.push_back({std::get<int64_t>(row[0]), std::get<double>(row[1])});
    median.push_back({std::get<int64_t>(row[0]), std::get<double>(row[3])});
  }
  const std::string title = "organism " + self.text() + ": its line of descent in run " +
                            std::to_string(run) + " (" + ValueText(own[1]) + ")";
  return Section("History", Figure(figure::DescentFigure(title, descent, best, median,
                                                         figure::FigureSize{900, 340, 96})));
}

// The map and assay buttons: shown when the server measures (--allow-compute), else how to.
std::string MeasureForms(OrganismId id, const std::string& token) {
  if (token.empty()) {
    return "<p class=\"muted\">this server only reads: start it with --allow-compute to "
           "measure a map or an assay from here (stored as forage map and forage assay store "
           "them)</p>\n";
  }
  std::string out;
  for (const char* kind : {"map", "assay"}) {
    out += "<form method=\"post\" action=\"/organism/" + id.text() +
           "/measure\" class=\"inline\"><input type=\"hidden\" name=\"kind\" value=\"" + kind +
           "\"><input type=\"hidden\" name=\"token\" value=\"" + Escape(token) +
           "\"><button type=\"submit\">" +
           (std::string(kind) == "map" ? "Compute its foraging map" : "Run its steering assay") +
           "</button></form> ";
  }
  return "<p>" + out +
         "<span class=\"muted\">the settings forage map and forage assay use by default; "
         "found in the store or computed and stored</span></p>\n";
}

}  // namespace

Reply FailedPage(const Status& s) {
  const int status = s.code() == Status::Code::kNotFound       ? 404
                     : s.code() == Status::Code::kInvalidInput ? 400
                                                               : 500;
  return ErrorPage(status, s.message());
}

Result<int64_t> Parameter(const Query& query, const std::string& name, int64_t fallback) {
  const auto it = query.find(name);
  if (it == query.end() || it->second.empty()) return fallback;
  const std::optional<int64_t> v = ParseInt64(it->second);
  if (!v || *v < 0) {
    return Status::InvalidInput(
        name + "=" + (it->second.size() > 40 ? it->second.substr(0, 40) + "..." : it->second) +
        ": expected a whole number, 0 or more");
  }
  return *v;
}

Result<OrganismId> PageOrganism(const std::string& text) {
  return OrganismId::Parse(text.size() > 40 ? text.substr(0, 40) + "..." : text, "organism");
}

Reply ErrorPage(int status, const std::string& message) {
  const char* title = status == 400   ? "Bad request"
                      : status == 404 ? "Not found"
                      : status == 403 ? "Forbidden"
                      : status == 405 ? "Method not allowed"
                      : status == 503 ? "Unavailable"
                                      : "Error";
  return Reply{status, "text/html; charset=utf-8",
               PageHtml(title, "<p class=\"error\">" + Escape(message) + "</p>\n")};
}

Reply StorePage(const StoreReader& reader) {
  Result<store::LineageStore*> opened = reader.Get();
  if (!opened.ok()) return ErrorPage(503, opened.status().message());
  store::LineageStore& s = **opened;
  std::string body = "<p class=\"muted\">" + Escape(reader.path()) + ", read only</p>\n";
  Result<int64_t> schema = s.SchemaVersion();
  if (schema.ok()) body += "<p>schema version " + std::to_string(*schema) + "</p>\n";
  Result<store::Table> counts = store::StoreCounts(s);
  if (!counts.ok()) return FailedPage(counts.status());
  Result<store::Table> experiments = store::ExperimentsOverview(s);
  if (!experiments.ok()) return FailedPage(experiments.status());
  body += Section("Experiments", TableHtml(*experiments, "experiment"));
  if (s.has_worlds()) {
    Result<std::vector<store::WorldRecord>> worlds = store::Worlds(s);
    if (!worlds.ok()) return FailedPage(worlds.status());
    store::Table t{{"world", "experiment_id", "seed", "last_epoch", "population", "outcome"}, {}};
    for (const store::WorldRecord& w : *worlds) {
      t.rows.push_back({w.run_id, w.experiment_id, static_cast<int64_t>(w.seed), w.last_epoch,
                        static_cast<int64_t>(w.last_population), w.outcome});
    }
    body += Section("Worlds", TableHtml(t));
  }
  body += Section("Contents", TableHtml(*counts));
  return Html("Lineage store", body);
}

Reply ExperimentPage(const StoreReader& reader, const std::string& id_text) {
  Result<int64_t> id = PageId("an experiment", id_text);
  if (!id.ok()) return FailedPage(id.status());
  Result<store::LineageStore*> opened = reader.Get();
  if (!opened.ok()) return ErrorPage(503, opened.status().message());
  store::LineageStore& s = **opened;
  Result<std::string> config = s.ExperimentConfigText(*id);
  if (!config.ok()) return FailedPage(config.status());
  Result<std::string> build = s.ExperimentBuild(*id);
  if (!build.ok()) return FailedPage(build.status());
  Result<store::Table> runs = store::RunsOfExperiment(s, *id);
  if (!runs.ok()) return FailedPage(runs.status());
  Result<ExperimentConfig> parsed = s.StoredExperimentConfig(*id);
  const std::string name = parsed.ok() ? parsed->name : "experiment " + std::to_string(*id);
  std::string body;
  Result<std::vector<store::PluginUse>> plugins = s.ExperimentPlugins(*id);
  if (plugins.ok() && !plugins->empty()) {
    store::Table t{{"plugin", "version", "file_hash", "components"}, {}};
    for (const store::PluginUse& p : *plugins)
      t.rows.push_back({p.name, p.version, p.file_hash, p.components});
    body += Section("Plugins it needs", TableHtml(t, ""));
  }
  // A world's experiment holds a world config: its census is on the world's page.
  const bool evolution = parsed.ok();
  if (evolution && !runs->rows.empty()) {
    Result<std::vector<figure::RepeatHistory>> repeats = Repeats(s, *runs);
    if (repeats.ok()) {
      const std::string title = store::StageLabel(s, *id) + ": " + std::to_string(repeats->size()) +
                                (repeats->size() == 1 ? " repeat" : " repeats");
      body += Section("Fitness history", Figure(figure::StageHistoryFigure(
                                             title, *repeats, figure::FigureSize{900, 460, 96})));
    }
  }
  body += Section("Runs", TableHtml(*runs, "run"));
  body += Section("Build", "<p><code>" + Escape(*build) + "</code></p>\n");
  body += Section("Config (canonical, as stored and hashed)", Pre(*config));
  return Html("Experiment " + std::to_string(*id) + ": " + name, body);
}

Reply RunPage(const StoreReader& reader, const std::string& id_text, const Query& query) {
  Result<int64_t> id = PageId("a run", id_text);
  if (!id.ok()) return FailedPage(id.status());
  Result<int64_t> offset = Parameter(query, "offset", 0);
  if (!offset.ok()) return FailedPage(offset.status());
  Result<store::LineageStore*> opened = reader.Get();
  if (!opened.ok()) return ErrorPage(503, opened.status().message());
  store::LineageStore& s = **opened;
  Result<store::Table> history = store::HistoryOf(s, *id);
  if (!history.ok()) return FailedPage(history.status());
  const int64_t last = history->rows.empty() ? 0 : std::get<int64_t>(history->rows.back()[0]);
  Result<int64_t> generation = Parameter(query, "generation", last);
  if (!generation.ok()) return FailedPage(generation.status());
  figure::FitnessPoints best, median, mean;
  for (const store::Row& row : history->rows) {
    best.push_back({std::get<int64_t>(row[0]), std::get<double>(row[1])});
    mean.push_back({std::get<int64_t>(row[0]), std::get<double>(row[2])});
    median.push_back({std::get<int64_t>(row[0]), std::get<double>(row[3])});
  }
  std::string title = "run " + std::to_string(*id);
  int64_t experiment = 0;
  Result<std::vector<store::RunInfo>> runs = s.Runs();
  if (!runs.ok()) return FailedPage(runs.status());
  for (const store::RunInfo& r : *runs) {
    if (r.id != *id) continue;
    experiment = r.experiment_id;
    title += ": " + store::StageLabel(s, r.experiment_id) + ", repeat " + std::to_string(r.repeat);
  }
  std::string body = "<p>" +
                     Link("/experiment/" + std::to_string(experiment),
                          "experiment " + std::to_string(experiment)) +
                     "</p>\n";
  body +=
      Figure(figure::RunHistoryFigure(title, best, median, mean, figure::FigureSize{900, 460, 96}));
  Result<store::Table> page = store::GenerationPage(s, *id, *generation, *offset, kPageRows);
  if (!page.ok()) return FailedPage(page.status());
  std::string nav;
  const std::string base =
      "/run/" + std::to_string(*id) + "?generation=" + std::to_string(*generation);
  if (*offset > 0)
    nav += Link(base + "&offset=" + std::to_string(std::max<int64_t>(0, *offset - kPageRows)),
                "previous") +
           " ";
  if (static_cast<int64_t>(page->rows.size()) == kPageRows)
    nav += Link(base + "&offset=" + std::to_string(*offset + kPageRows), "next");
  std::string generations;
  for (const store::Row& row : history->rows) {
    const std::string g = std::to_string(std::get<int64_t>(row[0]));
    generations += (std::get<int64_t>(row[0]) == *generation
                        ? "<b>" + g + "</b>"
                        : Link("/run/" + std::to_string(*id) + "?generation=" + g, g)) +
                   " ";
  }
  body += Section(
      "Generation " + std::to_string(*generation) + ", best first (rows " +
          std::to_string(*offset + 1) + " to " +
          std::to_string(*offset + static_cast<int64_t>(page->rows.size())) + ")",
      "<p>generations: " + generations + "</p>\n" + TableHtml(*page) + "<p>" + nav + "</p>\n");
  body += Section("History", TableHtml(*history, ""));
  return Html(title, body);
}

Reply OrganismPage(const StoreReader& reader, const std::string& id_text,
                   const std::string& measure_token) {
  Result<OrganismId> id = PageOrganism(id_text);
  if (!id.ok()) return FailedPage(id.status());
  Result<store::LineageStore*> opened = reader.Get();
  if (!opened.ok()) return ErrorPage(503, opened.status().message());
  store::LineageStore& s = **opened;
  Result<store::Table> birth = store::BirthOf(s, *id);
  if (!birth.ok()) return FailedPage(birth.status());
  Result<store::OrganismContext> organism = s.Organism(*id);
  if (!organism.ok()) return FailedPage(organism.status());
  Result<store::Table> lineage = store::LineageOf(s, *id);
  Result<store::Table> children = store::ChildrenOf(s, *id, kPageRows);
  Result<store::Table> mutations = store::MutationsOf(s, *id);
  Result<store::Table> evaluations = store::EvaluationsOf(s, *id);
  Result<store::Table> measured = store::MeasurementsOf(s, *id);
  for (const auto* r : {&lineage, &children, &mutations, &evaluations, &measured})
    if (!r->ok()) return FailedPage(r->status());
  std::string body;
  const GrowthOptions growth = GrowthOptions::FromDescription(organism->description);
  const Phenotype phenotype = Grow(organism->genome, growth);
  const GenomeSummary g = Summarize(organism->genome, phenotype);
  store::Table summary{
      {"genome", "blocks", "joints (dofs)", "neurons", "sensors", "effectors", "controller"}, {}};
  summary.rows.push_back(
      {g.hash.substr(0, 16), int64_t{g.blocks},
       std::to_string(g.hinges + g.universals) + " (" + std::to_string(g.dofs) + ")",
       int64_t{g.neurons()}, int64_t{g.sensors()}, int64_t{g.effectors},
       organism->genome.controller});
  // A world's organisms sense with the paper's set (a world's experiment has no stage config).
  Result<ExperimentConfig> config = s.StoredExperimentConfig(organism->experiment_id);
  const std::string sensor_set = config.ok() ? config->evaluation.sensors : "paper";
  const SensorSet* sensors = FindSensorSet(sensor_set);
  std::string brain;
  if (sensors != nullptr) {
    const SensorLayout layout = sensors->Layout(static_cast<uint32_t>(phenotype.blocks.size()));
    const std::vector<uint32_t> food = sensors->FoodSlots(layout);
    const Wiring wiring = Wiring::Build(organism->genome, phenotype, layout, Knockout{}, food);
    brain =
        "<h2>Brain</h2>\n<p class=\"muted\">blue: positive weight, orange: negative, "
        "thicker: stronger; dashed: a connection within the neuron column; food sensors in "
        "yellow</p>\n" +
        Figure(BrainGraph(wiring, food));
  } else {
    brain = "<h2>Brain</h2>\n<p class=\"muted\">its sensor set '" + Escape(sensor_set) +
            "' is a plugin's that this server has not loaded</p>\n";
  }
  body += "<div class=\"row\"><div>" + ViewerFrame(*id, !evaluations->rows.empty()) +
          "</div><div>" + brain + "</div></div>\n";
  body += DescentHistory(s, *lineage, *id);
  body += Section("Birth", TableHtml(*birth));
  body += Section("Genome", TableHtml(summary, ""));
  body += Section("Phylogeny around it", PhylogenyTree(*lineage, *children, *id));
  body += Section("Line of descent (oldest first)", TableHtml(*lineage));
  body += Section("Children" + std::string(static_cast<int64_t>(children->rows.size()) == kPageRows
                                               ? " (the first " + std::to_string(kPageRows) + ")"
                                               : ""),
                  TableHtml(*children));
  body += Section("Mutations", TableHtml(*mutations, ""));
  body += Section("Evaluations", TableHtml(*evaluations, ""));
  body += Section(
      "Stored measurements",
      (measured->rows.empty()
           ? "<p class=\"muted\">none: forage map, profile, knockout or assay store them</p>\n"
           : TableHtml(*measured, "")) +
          MeasureForms(*id, measure_token));
  body += Section("Genome text", Pre(EncodeText(organism->genome)));
  return Html("Organism " + id->text(), body);
}

Reply WorldPage(const StoreReader& reader, const std::string& id_text) {
  Result<int64_t> id = PageId("a world", id_text);
  if (!id.ok()) return FailedPage(id.status());
  Result<store::LineageStore*> opened = reader.Get();
  if (!opened.ok()) return ErrorPage(503, opened.status().message());
  store::LineageStore& s = **opened;
  if (!s.has_worlds()) return ErrorPage(404, reader.path() + " holds no world");
  Result<store::WorldRecord> world = store::FindWorld(s, *id);
  if (!world.ok()) return FailedPage(world.status());
  Result<store::WorldCensusView> census = store::ReadWorldCensus(s, *world);
  if (!census.ok()) return FailedPage(census.status());
  const std::string title = "world " + std::to_string(*id) + ": census";
  std::string body = Figure(WorldCensusFigure(*census, title, figure::FigureSize{900, 460, 96}));
  body += Section("Census", TableHtml(census->ToTable(), ""));
  body += Section("Config", Pre(world->config_text));
  return Html("World " + std::to_string(*id), body);
}

Reply SqlPage(const StoreReader& reader, const Query& query) {
  const auto q = query.find("q");
  const std::string sql = q == query.end() ? "" : q->second;
  std::string body =
      "<form method=\"get\" action=\"/sql\"><textarea name=\"q\" rows=\"6\">" +
      Escape(sql.empty() ? "SELECT * FROM fitness_history LIMIT 20" : sql) +
      "</textarea><br><button type=\"submit\">Run</button> <span class=\"muted\">one read-only "
      "statement; at most " +
      std::to_string(kSqlRows) + " rows shown, " + FormatDouble(kSqlSeconds) +
      " s (docs/sql.md)</span></form>\n";
  if (!sql.empty()) {
    Result<store::Table> t =
        store::ReadOnlySql(reader.path(), sql, kSqlSeconds, store::BlobForm::kSize, kSqlRows + 1);
    if (!t.ok()) {
      body += "<p class=\"error\">" + Escape(t.status().message()) + "</p>\n";
      return Reply{400, "text/html; charset=utf-8", PageHtml("SQL", body)};
    }
    const bool more = static_cast<int64_t>(t->rows.size()) > kSqlRows;
    if (more) t->rows.resize(kSqlRows);
    body += TableHtml(*t, "") + (more ? "<p class=\"muted\">the first " + std::to_string(kSqlRows) +
                                            " rows; there are more</p>\n"
                                      : "");
  }
  return Html("SQL", body);
}

}  // namespace forage::serve
