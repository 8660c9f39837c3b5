"""forage from Python: the lineage store as pandas DataFrames, genomes, evaluation and evolution.

The computing is forage's own C++ (the engine, store and run layers, bound in _forage): an
evaluation here is the one `forage eval --json` prints, byte for byte, and evolve() writes the
store `forage evolve` writes. docs/python.md walks through it.

    import forage
    store = forage.open("lineage.db")
    store.history(run=1)                     # best, mean, median per generation
    best = store.genome(1130)
    result = forage.evaluate(best, directions=8, food_distance=5, timer=30)
"""

import json
import math
import os
import stat

import pandas

from . import _forage
from ._forage import Error, Genome

__all__ = ["Error", "Genome", "Store", "open", "evaluate", "evaluate_many", "evolve", "resume",
           "map", "profile", "knockout", "assay", "SQL_SECONDS", "SQL_ROWS"]

# The guards of `forage sql`: one read-only statement, stopped after this long, this many rows.
SQL_SECONDS = 10.0
SQL_ROWS = 1_000_000

_MAX_TEXT_BYTES = 64 << 20  # the largest genome, description or config file read


def _frame(table):
    columns, rows = table
    return pandas.DataFrame.from_records(rows, columns=columns)


def _read_text(path, what):
    """A text file's contents, refusing what forage's commands refuse (not a file, too big)."""
    try:
        info = os.stat(path)
    except OSError as e:
        raise Error(f"{path}: cannot read the {what}: {e.strerror}") from None
    if not stat.S_ISREG(info.st_mode):
        raise Error(f"{path}: not a regular file, expected a {what} file")
    if info.st_size > _MAX_TEXT_BYTES:
        raise Error(f"{path}: {info.st_size} bytes, more than a {what} file may hold")
    with builtins_open(path, "rb") as f:
        data = f.read(_MAX_TEXT_BYTES + 1)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as e:
        raise Error(f"{path}: not UTF-8 text (byte {e.start}), expected a {what} file") from None


builtins_open = __builtins__["open"] if isinstance(__builtins__, dict) else __builtins__.open


class Store:
    """A lineage store opened read-only. Each call reads a snapshot of its own, so a store that
    an evolution is writing shows what it committed so far."""

    def __init__(self, path):
        self._store = _forage.Store(os.fspath(path))
        self.path = self._store.path

    def sql(self, query, seconds=SQL_SECONDS, max_rows=SQL_ROWS):
        """One read-only SQL statement (docs/sql.md): as `forage sql`, no writes, ATTACH,
        PRAGMA settings or second statements; stopped after `seconds`; at most `max_rows`."""
        return _frame(self._store.sql(query, float(seconds), int(max_rows)))

    def runs(self):
        return self.sql("SELECT * FROM runs ORDER BY id")

    def experiments(self):
        return self.sql("SELECT id, name, engine_version FROM experiments ORDER BY id")

    def organisms(self, run=None):
        where = "" if run is None else f" WHERE run_id = {_whole(run, 'run')}"
        return self.sql(f"SELECT * FROM organisms{where} ORDER BY id")

    def evaluations(self, organism=None, run=None):
        if organism is not None:
            return _frame(self._store.evaluations(_whole(organism, "organism")))
        where = "" if run is None else f" WHERE run_id = {_whole(run, 'run')}"
        return self.sql(f"SELECT * FROM evaluations{where} ORDER BY run_id, generation, organism_id")

    def lineage(self, organism):
        """The line of descent of `organism`, oldest first (as `forage lineage`)."""
        return _frame(self._store.lineage(_whole(organism, "organism")))

    def history(self, run=None, stage=None):
        """Best, mean and median fitness per generation of a run, or of every repeat of a stage
        (with a `run` column)."""
        if (run is None) == (stage is None):
            raise Error("history: give run=R or stage=NAME, one of them")
        if run is not None:
            return _frame(self._store.history(_whole(run, "run")))
        runs = self.sql(
            "SELECT r.id FROM runs r JOIN experiments x ON x.id = r.experiment_id WHERE x.name = "
            + _sql_text(stage) + " ORDER BY r.id")
        if runs.empty:
            raise Error(f"history: no stage named {stage!r} in {self.path}")
        frames = []
        for r in runs["id"]:
            f = _frame(self._store.history(int(r)))
            f.insert(0, "run", int(r))
            frames.append(f)
        return pandas.concat(frames, ignore_index=True)

    def phylogeny(self, run):
        """Every organism of a run with its parents: the edges of the run's phylogeny."""
        return self.sql("SELECT id, parent1, parent2, birth_generation, operator FROM organisms "
                        f"WHERE run_id = {_whole(run, 'run')} ORDER BY id")

    def world_census(self, run):
        return _frame(self._store.world_census(_whole(run, "run")))

    def genome(self, organism):
        return self._store.genome(_whole(organism, "organism"))

    def evaluate(self, organism, generation=None):
        """The organism's stored evaluation (in `generation`, default its latest) simulated again
        under its experiment's protocol and food seed: the dict `forage eval --organism N --json`
        prints, with `stored_trajectory_hash`, `matches_store` (bit for bit the store's),
        `generation` and `run` added."""
        if generation is not None and (isinstance(generation, bool) or
                                       not isinstance(generation, int) or generation < 0):
            raise Error(f"generation {generation!r}: expected a whole number, 0 or more")
        text, stored, generation, run = self._store.evaluate(_whole(organism, "organism"),
                                                             generation)
        result = json.loads(text)
        result.update(stored_trajectory_hash=stored, generation=generation, run=run,
                      matches_store=result["trajectory_hash"] == stored)
        return result


def open(path):  # noqa: A001 - the module's entry point, as forage.open(path)
    """Opens a lineage store read-only; forage.Error names what is wrong with the path."""
    return Store(path)


def _whole(value, what):
    if isinstance(value, bool) or not isinstance(value, int):
        try:
            as_int = int(value)
        except (TypeError, ValueError):
            raise Error(f"{what} {value!r}: expected a whole number") from None
        if as_int != value:
            raise Error(f"{what} {value!r}: expected a whole number")
        value = as_int
    if value < 1 or value > 2**63 - 1:
        raise Error(f"{what} {value}: expected an id from 1 to 2^63 - 1")
    return value


def _sql_text(text):
    return "'" + str(text).replace("'", "''") + "'"


def _toml_value(key, value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if not math.isfinite(value):
            raise Error(f"evaluation key {key}: {value} is not a finite number")
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)  # a TOML basic string is a JSON string
    raise Error(f"evaluation key {key}: {value!r} is not a number, text or true/false")


def _spec_toml(keys):
    lines = []
    for key, value in keys.items():
        if not key.replace("_", "").isalnum():
            raise Error(f"evaluation key {key!r}: not a key of [evaluation] (docs/config.md)")
        lines.append(f"{key} = {_toml_value(key, value)}")
    return "\n".join(lines) + "\n"


def _description_text(description):
    if description is None:
        return None
    return _read_text(description, "description")


def evaluate_many(genomes, seed=0, threads=0, description=None, **evaluation):
    """Evaluates every genome under one protocol on `threads` threads (0: every core), with the
    GIL released. The protocol is the keys of a config's [evaluation] table (docs/config.md:
    directions, foods, food_distance, timer, noise, fitness, ...) and the food seed `seed`, as
    `forage eval --seed`. Returns one dict per genome: what `forage eval --json` prints."""
    genomes = list(genomes)
    for g in genomes:
        if not isinstance(g, Genome):
            raise Error(f"evaluate: {g!r} is not a forage.Genome")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0 or seed >= 2**64:
        raise Error(f"seed {seed!r}: expected a whole number from 0 to 2^64 - 1")
    if isinstance(threads, bool) or not isinstance(threads, int) or not 0 <= threads <= 1024:
        raise Error(f"threads {threads!r}: expected a whole number from 0 (every core) to 1024")
    texts = _forage.evaluate_all(genomes, _spec_toml(evaluation), seed, threads,
                                 _description_text(description))
    return [json.loads(t) for t in texts]


def evaluate(genome, seed=0, threads=1, description=None, **evaluation):
    """One genome's evaluation: the dict `forage eval --json` prints (fitness, validity,
    trajectory hash, one row per simulation)."""
    return evaluate_many([genome], seed=seed, threads=threads, description=description,
                         **evaluation)[0]


def _target(target, db):
    """(genome, db, organism) for the measurement bindings: a Genome, or an organism id of `db`."""
    if isinstance(target, Genome):
        if db is not None:
            raise Error("measure: give a Genome, or an organism id with db=, not both")
        return target, "", 0
    if db is None:
        raise Error(f"measure: {target!r} is not a forage.Genome; an organism id needs db=STORE")
    return None, os.fspath(db), _whole(target, "organism")


def _count(value, what, low, high):
    if isinstance(value, bool) or not isinstance(value, int) or not low <= value <= high:
        raise Error(f"{what} {value!r}: expected a whole number from {low} to {high}")
    return value


def _seconds(value, what):
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) \
            or value <= 0:
        raise Error(f"{what} {value!r}: expected seconds > 0")
    return float(value)


def map(target, db=None, resolution=11, timer=60.0, conditional=None, ablation=None,  # noqa: A001
        threads=0, description=None):
    """The foraging map of `forage map`: one simulation per grid cell, a DataFrame of cells (x, y
    in metres, approach speed in m/s, absorbed, missed_first, seconds). A stored organism's
    (target an id, with db=) is found in the store or computed and stored, as the command does;
    an ablated map is the control, computed and not stored."""
    genome, path, organism = _target(target, db)
    if conditional is not None:
        conditional = (float(conditional[0]), float(conditional[1]))
    out = _forage.map(genome, path, organism, _count(resolution, "resolution", 2, 1001),
                      _seconds(timer, "timer"), ablation, conditional,
                      _count(threads, "threads", 0, 1024), _description_text(description))
    frame = _frame(out["cells"])
    frame.attrs.update(found=out["found"], stored=out["stored"])
    return frame


def profile(target, db=None, foods=10, trials=100, timer=60.0, seed=1, ablation=None, threads=0,
            description=None):
    """The foraging profile of `forage profile`: per k, the share of trials that absorbed at least
    k foods and the ratio to k - 1 (a DataFrame; attrs["absorbed"] holds each trial's count)."""
    genome, path, organism = _target(target, db)
    out = _forage.profile(genome, path, organism, _count(foods, "foods", 1, 100),
                          _count(trials, "trials", 1, 100000), _seconds(timer, "timer"),
                          _count(seed, "seed", 0, 2**64 - 1), ablation,
                          _count(threads, "threads", 0, 1024), _description_text(description))
    frame = _frame(out["rates"])
    frame.attrs.update(absorbed=out["absorbed"], found=out["found"], stored=out["stored"])
    return frame


def knockout(target, db=None, ablation=None, seed=1, threads=0, description=None):
    """The knockout analysis of `forage knockout`: fitness with each neuron silenced, and with the
    food sensors ablated (decoy unless told otherwise), as a DataFrame; attrs["intact_fitness"]."""
    genome, path, organism = _target(target, db)
    out = _forage.knockout(genome, path, organism, ablation, _count(seed, "seed", 0, 2**64 - 1),
                           _count(threads, "threads", 0, 1024), _description_text(description))
    frame = _frame(out["knockouts"])
    frame.attrs.update(intact_fitness=out["intact_fitness"], found=out["found"],
                       stored=out["stored"])
    return frame


def assay(target, db=None, directions=8, seeds=(1, 5), ablation=None, threads=0,
          description=None):
    """The steering assay of `forage assay`: approach toward food in `directions` directions over
    food seeds seeds[0]..seeds[1], intact and food-blind; the dict `forage assay --json` prints."""
    genome, path, organism = _target(target, db)
    first, last = seeds
    out = _forage.assay(genome, path, organism, _count(directions, "directions", 1, 8),
                        _count(first, "first seed", 0, 2**64 - 1),
                        _count(last, "last seed", 0, 2**64 - 1), ablation,
                        _count(threads, "threads", 0, 1024), _description_text(description))
    result = json.loads(out["json"])
    result["found"], result["stored"] = out["found"], out["stored"]
    return result


def evolve(config=None, db="lineage.db", threads=0, progress=None):
    """Runs an experiment into the store `db` (created if absent, else appended to), as
    `forage evolve --config config --db db`: `config` is a TOML file's path, or TOML text, or
    None for the built-in demo. `progress(dict)` is called after every generation. Ctrl-C stops
    it between generations (KeyboardInterrupt; resume(db) goes on). Returns the experiment id."""
    if config is None:
        text, source = _forage_default_config(), "<built-in config>"
    elif "\n" in config or "[" in config:
        text, source = config, "<config text>"
    else:
        text, source = _read_text(config, "config"), config
    # The description file a config names is read here, relative to the working directory, as
    # the command reads it; the config's own parser says which file that is.
    named = _forage.config_description(text, source)
    description_text = "" if named == "built-in" else _read_text(named, "description")
    return _forage.evolve(os.fspath(db), text, source, description_text, threads, progress)


def resume(db, threads=0, progress=None):
    """Continues every unfinished run of the store, as `forage resume --db db`. Returns how many
    runs it touched."""
    return _forage.resume(os.fspath(db), threads, progress)


def _forage_default_config():
    return _forage.default_config_text()