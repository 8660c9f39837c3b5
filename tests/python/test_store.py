"""The store readers: each DataFrame holds what `forage sql` and the commands print from the same
store, and the guards of `forage sql` hold."""

import json

import pandas
import pytest

import forage
from conftest import run_cli


def cli_sql(forage_cli, db, query):
    rows = json.loads(run_cli(forage_cli, "sql", "--db", db, "--json", query))
    return pandas.DataFrame.from_records(rows)


@pytest.mark.parametrize("query", [
    "SELECT * FROM runs ORDER BY id",
    "SELECT * FROM organisms ORDER BY id",
    "SELECT run_id, generation, organism_id, fitness, foods_absorbed FROM evaluations "
    "ORDER BY run_id, generation, organism_id",
])
def test_sql_matches_the_command(forage_cli, small_store, query):
    ours = forage.open(small_store).sql(query)
    theirs = cli_sql(forage_cli, small_store, query)
    assert list(ours.columns) == list(theirs.columns)
    assert ours.astype(object).where(ours.notna(), None).values.tolist() == \
        theirs.astype(object).where(theirs.notna(), None).values.tolist()


def test_readers_answer_what_the_views_hold(forage_cli, small_store):
    store = forage.open(small_store)
    assert list(store.runs()["id"]) == [1, 2]
    organisms = store.organisms(run=1)
    assert set(organisms["run_id"]) == {1}
    assert len(organisms) == len(cli_sql(forage_cli, small_store,
                                         "SELECT id FROM organisms WHERE run_id = 1"))
    history = store.history(run=1)
    assert list(history["generation"]) == [0, 1, 2]
    best = cli_sql(forage_cli, small_store,
                   "SELECT generation, MAX(fitness) AS best FROM evaluations WHERE run_id = 1 "
                   "GROUP BY generation ORDER BY generation")
    assert list(history["best"]) == list(best["best"])
    stage = store.history(stage="built-in demo")
    assert set(stage["run"]) == {1, 2} and len(stage) == 6


def test_lineage_and_genome_match_the_commands(forage_cli, small_store, tmp_path):
    store = forage.open(small_store)
    organism = int(store.sql("SELECT MAX(id) AS id FROM organisms")["id"][0])
    lineage = store.lineage(organism)
    assert int(lineage["id"].iloc[-1]) == organism
    printed = json.loads(run_cli(forage_cli, "lineage", organism, "--db", small_store, "--json"))
    assert [row["id"] for row in printed] == list(lineage["id"])
    genome = store.genome(organism)
    shown = run_cli(forage_cli, "show", organism, "--db", small_store, "--genome")
    assert genome == forage.Genome.from_text(shown)
    assert genome.to_text() == forage.Genome.from_text(shown).to_text()
    evaluations = store.evaluations(organism=organism)
    assert len(evaluations) >= 1


def test_a_store_being_written_shows_new_commits(forage_cli, small_store, tmp_path):
    db = tmp_path / "growing.db"
    run_cli(forage_cli, "evolve", "--db", db, "--population", 8, "--generations", 2, "--seed", 4)
    store = forage.open(db)
    assert len(store.runs()) == 1
    run_cli(forage_cli, "evolve", "--db", db, "--population", 8, "--generations", 2, "--seed", 5)
    assert len(store.runs()) == 2
    assert len(store.history(run=2)) == 2


def test_sql_guards_are_the_commands(small_store):
    store = forage.open(small_store)
    for query in ["DELETE FROM runs", "ATTACH DATABASE 'x.db' AS x", "PRAGMA user_version = 9",
                  "SELECT 1; DELETE FROM runs"]:
        with pytest.raises(forage.Error):
            store.sql(query)
    with pytest.raises(forage.Error, match="time limit"):
        store.sql("WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM c) "
                  "SELECT COUNT(*) FROM c", seconds=0.5)
    capped = store.sql("WITH RECURSIVE c(x) AS (SELECT 1 UNION ALL SELECT x + 1 FROM c "
                       "LIMIT 5000) SELECT x FROM c", max_rows=100)
    assert len(capped) == 100


def test_world_census_and_phylogeny_match_the_commands(forage_cli, small_store, tmp_path):
    db = tmp_path / "w.db"
    db.write_bytes(small_store.read_bytes())
    run_cli(forage_cli, "world", "--db", db, "--seconds", 30)
    store = forage.open(db)
    world = int(store.sql("SELECT run_id FROM worlds")["run_id"][0])
    census = store.world_census(world)
    printed = json.loads(run_cli(forage_cli, "history", "--world", "--db", db, "--json"))
    assert list(census["seconds"]) == [row["seconds"] for row in printed]
    assert list(census["population"]) == [row["population"] for row in printed]
    edges = store.phylogeny(1)
    assert set(edges.columns) >= {"id", "parent1", "parent2"}
    assert len(edges) == len(store.organisms(run=1))


def test_a_rival_worlds_census_has_each_lines_living_as_the_command_prints(forage_cli, small_store,
                                                                          tmp_path):
    db = tmp_path / "r.db"
    db.write_bytes(small_store.read_bytes())
    config = tmp_path / "rival.toml"
    config.write_text('[world]\nseconds = 30.0\n[population]\nfounders = 4\n'
                      '[rival]\nfounders = 4\ncontrol = "food-blind"\n')
    run_cli(forage_cli, "world", "--config", config, "--db", db)
    store = forage.open(db)
    world = int(store.sql("SELECT MAX(run_id) AS w FROM worlds")["w"][0])
    census = store.world_census(world)
    printed = json.loads(run_cli(forage_cli, "history", "--world", "--db", db, "--json"))
    for column in ("population_line", "rival_line"):
        assert list(census[column]) == [row[column] for row in printed]
    assert list(census["population_line"] + census["rival_line"]) == list(census["population"])


def test_a_stored_evaluation_replays_as_eval_organism(forage_cli, small_store):
    store = forage.open(small_store)
    organism = int(store.sql("SELECT organism_id FROM evaluations WHERE valid = 1 "
                             "ORDER BY fitness DESC LIMIT 1")["organism_id"][0])
    replayed = store.evaluate(organism)
    printed = json.loads(run_cli(forage_cli, "eval", "--organism", organism, "--db", small_store,
                                 "--json"))
    assert {k: v for k, v in replayed.items()
            if k not in ("stored_trajectory_hash", "matches_store", "generation", "run")} == printed
    assert replayed["matches_store"]
    first = int(store.sql(f"SELECT MIN(generation) AS g FROM evaluations "
                          f"WHERE organism_id = {organism}")["g"][0])
    assert store.evaluate(organism, generation=first)["generation"] == first
    with pytest.raises(forage.Error, match="999"):
        store.evaluate(organism, generation=999)
    with pytest.raises(forage.Error):
        store.evaluate(10**9)
