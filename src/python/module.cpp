// The C++ half of the Python module `forage` (python/forage/ is the other): the engine, store
// and run layers bound with pybind11, nothing computed twice. Every failure is raised as
// forage.Error carrying forage's own message; a simulation or an evolution runs with the GIL
// released, so that other Python threads go on meanwhile.
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <csignal>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/evolve/experiment_config.h"
#include "engine/evolve/organism_id.h"
#include "engine/forage/foraging_map.h"
#include "engine/forage/knockout.h"
#include "engine/forage/steering_assay.h"
#include "engine/genome/description.h"
#include "engine/genome/genome_codec.h"
#include "engine/genome/variation.h"
#include "engine/sim/evaluation.h"
#include "engine/sim/evaluation_json.h"
#include "engine/sim/evaluator.h"
#include "engine/util/hex.h"
#include "engine/util/stop_request.h"
#include "python/ode_imports.h"
#include "run/evolution_driver.h"
#include "run/measurements.h"
#include "run/plugin_loader.h"
#include "run/stored_evaluation.h"
#include "store/lineage_store.h"
#include "store/store_queries.h"
#include "store/world_store.h"

namespace py = pybind11;

namespace forage::python {

namespace {

class Error : public std::exception {
 public:
  explicit Error(std::string message) : message_(std::move(message)) {}
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string message_;
};

// An interrupted call: raised in Python as KeyboardInterrupt.
class Interrupted : public std::exception {
 public:
  explicit Interrupted(std::string message) : message_(std::move(message)) {}
  const char* what() const noexcept override { return message_.c_str(); }

 private:
  std::string message_;
};

template <typename T>
T Take(Result<T> r) {
  if (!r.ok()) throw Error(r.status().message());
  return std::move(r).value();
}

void Check(const Status& s) {
  if (!s.ok()) throw Error(s.message());
}

// The columns and rows of a table, for python/forage/ to make a DataFrame of.
py::tuple TableTuple(const store::Table& t) {
  py::list rows;
  for (const store::Row& row : t.rows) {
    py::list values;
    for (const store::Value& v : row) {
      if (std::holds_alternative<std::monostate>(v)) {
        values.append(py::none());
      } else if (const auto* i = std::get_if<int64_t>(&v)) {
        values.append(*i);
      } else if (const auto* d = std::get_if<double>(&v)) {
        values.append(*d);
      } else {
        values.append(py::str(std::get<std::string>(v)));
      }
    }
    rows.append(py::tuple(values));
  }
  return py::make_tuple(t.columns, rows);
}

Description DescriptionOf(const std::optional<std::string>& text) {
  if (!text) return DefaultDescription();
  return Take(ParseDescription(*text, "description"));
}

// While a long call runs with the GIL released, SIGINT and SIGTERM ask it to stop at its next
// safe point, as they do the command (between generations; no partial generation is stored).
// The handlers in place before are restored after.
class StopOnSignals {
 public:
  StopOnSignals() {
    ClearStopRequest();
    struct sigaction action {};
    action.sa_handler = [](int signal_number) { RequestStop(signal_number); };
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &old_int_);
    sigaction(SIGTERM, &action, &old_term_);
  }
  ~StopOnSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction old_int_ {
  }, old_term_{};
};

class PyGenome {
 public:
  explicit PyGenome(Genome g) : genome(std::move(g)) {}
  Genome genome;
};

PyGenome FromText(const std::string& text) {
  return PyGenome(Take(DecodeAny(text, "genome text")));
}

PyGenome RandomOf(uint64_t seed, const std::optional<std::string>& description) {
  RandomStream stream(seed, Purpose::kRandomGenome);
  return PyGenome(RandomGenome(DescriptionOf(description), stream));
}

PyGenome MutantOf(const PyGenome& parent, uint64_t seed,
                  const std::optional<std::string>& description) {
  Genome child = parent.genome;
  RandomStream stream(seed, Purpose::kMutation);
  Mutate(child, DescriptionOf(description), stream);
  return PyGenome(std::move(child));
}

PyGenome CrossOf(const PyGenome& first, const PyGenome& second, uint64_t seed, bool graft,
                 const std::optional<std::string>& description) {
  RandomStream stream(seed, graft ? Purpose::kGraft : Purpose::kCrossover);
  const Description d = DescriptionOf(description);
  return PyGenome(graft ? Graft(first.genome, second.genome, d, stream).child
                        : Crossover(first.genome, second.genome, d, stream).child);
}

// The evaluation protocol: the keys of a config's [evaluation] table, read by the config's own
// schema (so the same names, ranges and messages as docs/config.md), and the food seed.
EvaluationSpec SpecOf(const std::string& evaluation_toml, uint64_t seed) {
  const std::string text = "[experiment]\nname = \"evaluate\"\n[evaluation]\n" + evaluation_toml;
  ExperimentConfig config = Take(ParseExperimentConfig(text, "spec"));
  config.evaluation.food_seed = seed;
  return config.evaluation;
}

// Every genome evaluated under one protocol on `threads` threads (0: every core), the GIL
// released; each result as `forage eval --json` prints it.
std::vector<std::string> EvaluateAll(const std::vector<const PyGenome*>& genomes,
                                     const std::string& evaluation_toml, uint64_t seed,
                                     unsigned threads,
                                     const std::optional<std::string>& description) {
  const EvaluationSpec spec = SpecOf(evaluation_toml, seed);
  const GrowthOptions growth = GrowthOptions::FromDescription(DescriptionOf(description));
  std::vector<EvaluationJob> jobs;
  for (const PyGenome* g : genomes) jobs.push_back(EvaluationJob{&g->genome, spec, nullptr});
  Result<std::vector<EvaluationResult>> results = Status::Ok();
  {
    py::gil_scoped_release released;
    StopOnSignals stop;
    results = LocalEvaluator(threads).EvaluateAll(jobs, PhysicsConfig{}, growth);
  }
  if (!results.ok() && results.status().code() == Status::Code::kInterrupted)
    throw Interrupted("evaluation interrupted: " + results.status().message());
  std::vector<EvaluationResult> all = Take(std::move(results));
  std::vector<std::string> out;
  for (size_t i = 0; i < all.size(); ++i)
    out.push_back(EvaluationJson(all[i], ContentHash(genomes[i]->genome)));
  return out;
}

// The store open for reading, one snapshot per call.
class PyStore {
 public:
  explicit PyStore(const std::string& path)
      : path_(path),
        store_(Take(store::LineageStore::Open(path, store::LineageStore::Mode::kRead))) {}

  const std::string& path() const { return path_; }

  store::LineageStore& Fresh() {
    Result<bool> same = store_->RenewSnapshot();
    if (!same.ok() || !*same)
      store_ = Take(store::LineageStore::Open(path_, store::LineageStore::Mode::kRead));
    return *store_;
  }

  py::tuple Sql(const std::string& query, double seconds, size_t max_rows) {
    return TableTuple(
        Take(store::ReadOnlySql(path_, query, seconds, store::BlobForm::kSize, max_rows)));
  }
  py::tuple Lineage(int64_t id) {
    return TableTuple(
        Take(store::LineageOf(Fresh(), Take(OrganismId::Parse(std::to_string(id), "organism")))));
  }
  py::tuple History(int64_t run) { return TableTuple(Take(store::HistoryOf(Fresh(), run))); }
  py::tuple Evaluations(int64_t id) {
    return TableTuple(Take(
        store::EvaluationsOf(Fresh(), Take(OrganismId::Parse(std::to_string(id), "organism")))));
  }
  PyGenome GenomeOf(int64_t id) {
    return PyGenome(
        Take(Fresh().OrganismGenome(Take(OrganismId::Parse(std::to_string(id), "organism")))));
  }
  // The organism's stored evaluation (in `generation`, else its latest) simulated again under
  // its experiment's protocol and food seed, the GIL released: what `forage eval --organism`
  // prints, and the trajectory hash the store recorded.
  py::tuple Evaluate(int64_t id, std::optional<int64_t> generation) {
    const OrganismId organism = Take(OrganismId::Parse(std::to_string(id), "organism"));
    store::LineageStore& s = Fresh();
    if (Result<int64_t> experiment = s.ExperimentOf(organism); experiment.ok())
      Check(run::RequirePlugins(s, *experiment));
    run::StoredEvaluation stored = Take(run::LoadStoredEvaluation(s, organism, generation));
    Result<EvaluationResult> result = Status::Ok();
    {
      py::gil_scoped_release released;
      result = forage::Evaluate(stored.genome, stored.spec, stored.physics, stored.growth);
    }
    const EvaluationResult r = Take(std::move(result));
    return py::make_tuple(EvaluationJson(r, ContentHash(stored.genome)), stored.trajectory_hash,
                          stored.generation, stored.run);
  }

  // The census as forage history --world prints it, each line's living with a rival.
  py::tuple Census(int64_t run) {
    store::LineageStore& s = Fresh();
    const store::WorldRecord world = Take(store::FindWorld(s, run));
    return TableTuple(Take(store::ReadWorldCensus(s, world)).ToTable());
  }

 private:
  std::string path_;
  std::unique_ptr<store::LineageStore> store_;
};

using ProgressCallback = std::function<void(py::dict)>;

// The driver's progress, told to a Python callable with the GIL held.
run::ProgressSink ProgressFor(const std::optional<ProgressCallback>& callback,
                              std::exception_ptr* failure) {
  if (!callback) return nullptr;
  return [callback, failure](const run::Progress& p) {
    if (*failure) return;
    py::gil_scoped_acquire held;
    try {
      py::dict d;
      d["run"] = p.run_id;
      d["repeat"] = p.repeat;
      d["repeats"] = p.repeats;
      d["generation"] = p.generation;
      d["generations"] = p.generations;
      d["best"] = p.best;
      d["mean"] = p.mean;
      (*callback)(d);
    } catch (...) {
      // The callback failed: stop at the next safe point and raise its error after.
      *failure = std::current_exception();
      RequestStop(SIGINT);
    }
  };
}

int64_t EvolveInto(const std::string& db, const std::string& config_text, const std::string& source,
                   const std::string& description_text, unsigned threads,
                   const std::optional<ProgressCallback>& progress) {
  ExperimentConfig config = Take(ParseExperimentConfig(config_text, source));
  if (!description_text.empty()) {
    Result<Description> parsed = ParseDescription(description_text, config.description);
    if (!parsed.ok()) throw Error(parsed.status().message());
  }
  std::unique_ptr<store::LineageStore> store =
      Take(store::LineageStore::Open(db, store::LineageStore::Mode::kCreate));
  Check(run::ResolveSeedKey(*store, config));
  std::exception_ptr failure;
  const run::ProgressSink sink = ProgressFor(progress, &failure);
  Result<int64_t> experiment = Status::Ok();
  {
    py::gil_scoped_release released;
    StopOnSignals stop;
    experiment = run::Evolve(
        *store, config,
        description_text.empty() ? std::string(default_description_text()) : description_text,
        LocalEvaluator(threads), sink);
  }
  if (failure) std::rethrow_exception(failure);
  if (!experiment.ok() && experiment.status().code() == Status::Code::kInterrupted) {
    throw Interrupted("evolution interrupted between generations; " + db +
                      " holds every finished generation: forage.resume(\"" + db + "\") goes on");
  }
  return Take(std::move(experiment));
}

int Resume(const std::string& db, unsigned threads,
           const std::optional<ProgressCallback>& progress) {
  std::unique_ptr<store::LineageStore> store =
      Take(store::LineageStore::Open(db, store::LineageStore::Mode::kAppend));
  std::exception_ptr failure;
  const run::ProgressSink sink = ProgressFor(progress, &failure);
  Result<int> touched = Status::Ok();
  {
    py::gil_scoped_release released;
    StopOnSignals stop;
    touched = run::Resume(*store, LocalEvaluator(threads), sink);
  }
  if (failure) std::rethrow_exception(failure);
  if (!touched.ok() && touched.status().code() == Status::Code::kInterrupted)
    throw Interrupted("resume interrupted between generations; run it again to go on");
  return Take(std::move(touched));
}

// What a measurement is of: a genome under the built-in physics and protocol (computed, never
// stored), or organism `organism` of store `db` under its experiment's (found in the store or
// computed and stored, as the commands do).
struct Measured {
  std::unique_ptr<store::LineageStore> store;
  run::Subject subject;
  EvaluationSpec protocol;
};

Measured SubjectOf(const PyGenome* genome, const std::string& db, int64_t organism,
                   const std::optional<std::string>& description) {
  Measured m;
  if (genome != nullptr) {
    m.subject.genome = genome->genome;
    m.subject.description = DescriptionOf(description);
    m.subject.label = "genome " + ContentHash(genome->genome).substr(0, 12);
    return m;
  }
  m.store = Take(store::LineageStore::Open(db, store::LineageStore::Mode::kAppend));
  m.subject = Take(
      run::StoredSubject(*m.store, Take(OrganismId::Parse(std::to_string(organism), "organism"))));
  m.protocol = Take(run::OwnProtocol(m.subject));
  return m;
}

std::optional<FoodAblation> AblationOf(const std::optional<std::string>& name) {
  if (!name) return std::nullopt;
  std::optional<FoodAblation> a = ParseFoodAblation(*name);
  if (!a) throw Error("ablation '" + *name + "': expected zero, frozen or decoy");
  return a;
}

// Runs a measurement with the GIL released and SIGINT asking it to stop; what an interruption
// keeps is kept in the store, as the commands keep it.
template <typename F>
auto Released(F&& measure) {
  py::gil_scoped_release released;
  StopOnSignals stop;
  return measure();
}

template <typename T>
T Measurement(Result<T> r, const char* what) {
  if (!r.ok() && r.status().code() == Status::Code::kInterrupted)
    throw Interrupted(std::string(what) +
                      " interrupted; its finished simulations are kept for "
                      "the next call (a stored organism's)");
  return Take(std::move(r));
}

// A measurement's reply: its table (or text) under `name`, and where it came from.
py::dict Reply(const char* name, py::object value, const run::MeasurementReport& report) {
  py::dict out;
  out[name] = std::move(value);
  out["found"] = report.found;
  out["stored"] = report.stored;
  return out;
}

py::dict MapOf(const PyGenome* genome, const std::string& db, int64_t organism, uint32_t resolution,
               double timer, const std::optional<std::string>& ablation,
               std::optional<std::pair<double, double>> conditional, unsigned threads,
               const std::optional<std::string>& description) {
  Measured m = SubjectOf(genome, db, organism, description);
  MapSettings settings;
  settings.resolution = resolution;
  settings.timer = timer;
  settings.ablation = AblationOf(ablation);
  if (conditional) settings.conditional = Vec2{conditional->first, conditional->second};
  if (resolution < 2 || resolution > 1001)
    throw Error("resolution " + std::to_string(resolution) + ": expected 2 to 1001");
  if (!(timer > 0) || !std::isfinite(timer)) throw Error("timer: expected seconds > 0");
  run::MeasurementReport report;
  const bool storable = m.store != nullptr && !settings.ablation;
  ForagingMap map = Measurement(Released([&] {
                                  return run::MeasureMap(m.subject, settings, storable,
                                                         LocalEvaluator(threads), {}, report);
                                }),
                                "map");
  store::Table t{{"x", "y", "speed", "absorbed", "missed_first", "seconds"}, {}};
  for (const MapCell& c : map.cells) {
    t.rows.push_back({c.position[0], c.position[1], c.speed, int64_t{c.absorbed ? 1 : 0},
                      int64_t{c.missed_first ? 1 : 0}, c.seconds});
  }
  return Reply("cells", TableTuple(t), report);
}

py::dict ProfileOf(const PyGenome* genome, const std::string& db, int64_t organism, uint32_t foods,
                   uint32_t trials, double timer, uint64_t seed,
                   const std::optional<std::string>& ablation, unsigned threads,
                   const std::optional<std::string>& description) {
  Measured m = SubjectOf(genome, db, organism, description);
  ProfileSettings settings;
  settings.foods = foods;
  settings.trials = trials;
  settings.timer = timer;
  settings.seed = seed;
  settings.ablation = AblationOf(ablation);
  if (foods < 1 || foods > 100 || trials < 1 || trials > 100000)
    throw Error("profile: expected 1 to 100 foods and 1 to 100000 trials");
  if (!(timer > 0) || !std::isfinite(timer)) throw Error("timer: expected seconds > 0");
  run::MeasurementReport report;
  const bool storable = m.store != nullptr && !settings.ablation;
  ForagingProfile p = Measurement(Released([&] {
                                    return run::MeasureProfile(m.subject, settings, storable,
                                                               LocalEvaluator(threads), {}, report);
                                  }),
                                  "profile");
  store::Table t{{"k", "success", "ratio"}, {}};
  for (size_t k = 0; k < p.success.size(); ++k)
    t.rows.push_back({static_cast<int64_t>(k + 1), p.success[k], p.ratio[k]});
  py::dict out = Reply("rates", TableTuple(t), report);
  out["absorbed"] = p.absorbed;
  return out;
}

py::dict KnockoutOf(const PyGenome* genome, const std::string& db, int64_t organism,
                    const std::optional<std::string>& ablation, uint64_t seed, unsigned threads,
                    const std::optional<std::string>& description) {
  Measured m = SubjectOf(genome, db, organism, description);
  EvaluationSpec spec = m.protocol;
  spec.food_seed = seed;
  const FoodAblation chosen = AblationOf(ablation).value_or(kDefaultFoodAblation);
  run::MeasurementReport report;
  const bool storable = m.store != nullptr && chosen == kDefaultFoodAblation;
  KnockoutReport r =
      Measurement(Released([&] {
                    return run::MeasureKnockouts(m.subject, spec, chosen, storable,
                                                 LocalEvaluator(threads), {}, report);
                  }),
                  "knockout");
  if (!r.valid) throw Error("the organism is invalid and was never simulated: " + r.invalid_reason);
  store::Table t{{"knocked_out", "block", "fitness", "foods_absorbed", "trajectory_hash"}, {}};
  for (const KnockoutEntry& e : r.knockouts) {
    t.rows.push_back(
        {e.food_sensors ? std::string("food sensors") : "neuron " + std::to_string(e.neuron),
         int64_t{e.block}, e.fitness, int64_t{e.foods_absorbed}, Hex64(e.trajectory_hash)});
  }
  py::dict out = Reply("knockouts", TableTuple(t), report);
  out["intact_fitness"] = r.fitness;
  return out;
}

py::dict AssayOf(const PyGenome* genome, const std::string& db, int64_t organism,
                 uint32_t directions, uint64_t first_seed, uint64_t last_seed,
                 const std::optional<std::string>& ablation, unsigned threads,
                 const std::optional<std::string>& description) {
  Measured m = SubjectOf(genome, db, organism, description);
  AssaySettings settings;
  settings.directions = directions;
  settings.first_seed = first_seed;
  settings.last_seed = last_seed;
  settings.ablation = AblationOf(ablation).value_or(kDefaultFoodAblation);
  Check(Validate(settings));
  run::MeasurementReport report;
  run::MeasuredAssay a =
      Measurement(Released([&] {
                    return run::MeasureAssay(m.subject, m.protocol, settings,
                                             LocalEvaluator(threads), {}, report);
                  }),
                  "assay");
  return Reply("json", py::str(a.json), report);
}

}  // namespace
}  // namespace forage::python

using namespace forage;          // NOLINT: the module's definitions below name both layers
using namespace forage::python;  // NOLINT

PYBIND11_MODULE(_forage, m) {
  m.doc() = "forage's engine, lineage store and evolution (see python/forage/__init__.py)";
  // Before anything simulates: libode's libm calls to forage's definitions (ode_imports.h).
  if (Status s = BindOdeImports(); !s.ok())
    throw std::runtime_error("forage cannot simulate deterministically here: " + s.message());
  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      error(e.what());
    } catch (const Interrupted& e) {
      PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
    }
  });

  py::class_<PyGenome>(m, "Genome")
      .def_static("from_text", &FromText, py::arg("text"))
      .def_static("random", &RandomOf, py::arg("seed"), py::arg("description") = std::nullopt)
      .def("to_text", [](const PyGenome& g) { return EncodeText(g.genome); })
      .def_property_readonly("hash", [](const PyGenome& g) { return ContentHash(g.genome); })
      .def("mutate", &MutantOf, py::arg("seed"), py::arg("description") = std::nullopt)
      .def("cross", &CrossOf, py::arg("other"), py::arg("seed"), py::arg("graft") = false,
           py::arg("description") = std::nullopt)
      .def("__eq__",
           [](const PyGenome& a, const PyGenome& b) {
             return ContentHash(a.genome) == ContentHash(b.genome);
           })
      .def("__repr__",
           [](const PyGenome& g) { return "<forage.Genome " + ContentHash(g.genome) + ">"; });

  m.def("evaluate_all", &EvaluateAll, py::arg("genomes"), py::arg("evaluation_toml"),
        py::arg("seed"), py::arg("threads"), py::arg("description") = std::nullopt);

  py::class_<PyStore>(m, "Store")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def_property_readonly("path", &PyStore::path)
      .def("sql", &PyStore::Sql, py::arg("query"), py::arg("seconds"), py::arg("max_rows"))
      .def("lineage", &PyStore::Lineage, py::arg("organism"))
      .def("history", &PyStore::History, py::arg("run"))
      .def("evaluations", &PyStore::Evaluations, py::arg("organism"))
      .def("genome", &PyStore::GenomeOf, py::arg("organism"))
      .def("world_census", &PyStore::Census, py::arg("run"))
      .def("evaluate", &PyStore::Evaluate, py::arg("organism"), py::arg("generation"));

  m.def("map", &MapOf, py::arg("genome"), py::arg("db"), py::arg("organism"), py::arg("resolution"),
        py::arg("timer"), py::arg("ablation"), py::arg("conditional"), py::arg("threads"),
        py::arg("description"));
  m.def("profile", &ProfileOf, py::arg("genome"), py::arg("db"), py::arg("organism"),
        py::arg("foods"), py::arg("trials"), py::arg("timer"), py::arg("seed"), py::arg("ablation"),
        py::arg("threads"), py::arg("description"));
  m.def("knockout", &KnockoutOf, py::arg("genome"), py::arg("db"), py::arg("organism"),
        py::arg("ablation"), py::arg("seed"), py::arg("threads"), py::arg("description"));
  m.def("assay", &AssayOf, py::arg("genome"), py::arg("db"), py::arg("organism"),
        py::arg("directions"), py::arg("first_seed"), py::arg("last_seed"), py::arg("ablation"),
        py::arg("threads"), py::arg("description"));
  m.def("evolve", &EvolveInto, py::arg("db"), py::arg("config_text"), py::arg("source"),
        py::arg("description_text"), py::arg("threads"), py::arg("progress") = std::nullopt);
  m.def("default_config_text", [] { return std::string(default_config_text()); });
  m.def("config_description", [](const std::string& text, const std::string& source) {
    return Take(ParseExperimentConfig(text, source)).description;
  });
  m.def("resume", &Resume, py::arg("db"), py::arg("threads"), py::arg("progress") = std::nullopt);
}
