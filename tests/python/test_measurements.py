"""Map, profile, knockout and assay from Python: the numbers the commands print for a genome
file, and for a stored organism the measurement the command then finds in the store."""

import json

import pytest

import forage
from conftest import run_cli


def test_map_of_a_genome_is_the_commands(forage_cli, data, tmp_path):
    steerer = forage.Genome.from_text((data / "stage1-steerer.genome").read_text())
    cells = forage.map(steerer, resolution=5, timer=20.0, threads=2)
    printed = json.loads(run_cli(forage_cli, "map", data / "stage1-steerer.genome",
                                 "--resolution", 5, "--timer", 20, "--json"))
    assert len(cells) == len(printed)
    for row, cell in zip(cells.itertuples(), printed):
        assert (row.x, row.y, row.speed, bool(row.absorbed), row.seconds) == \
            (cell["x"], cell["y"], cell["speed"], cell["absorbed"], cell["seconds"])
    assert not cells.attrs["stored"]


def test_stored_measurements_are_found_by_the_command(forage_cli, small_store, tmp_path):
    db = tmp_path / "m.db"
    db.write_bytes(small_store.read_bytes())
    organism = int(forage.open(db).sql(
        "SELECT organism_id FROM evaluations WHERE valid = 1 ORDER BY fitness DESC LIMIT 1")
        ["organism_id"][0])
    cells = forage.map(organism, db=db, resolution=5, timer=10.0)
    assert cells.attrs["stored"] and not cells.attrs["found"]
    said = run_cli(forage_cli, "map", organism, "--db", db, "--resolution", 5, "--timer", 10)
    assert len(cells) == int(said.split(":")[1].split()[0])  # "organism N: 20 cells, ..."
    again = forage.map(organism, db=db, resolution=5, timer=10.0)
    assert again.attrs["found"] and again.equals(cells)
    result = forage.assay(organism, db=db, directions=2, seeds=(1, 2))
    assert result["stored"]
    printed = json.loads(run_cli(forage_cli, "assay", organism, "--db", db, "--directions", 2,
                                 "--seeds", "1-2", "--json"))
    assert {k: v for k, v in result.items() if k not in ("found", "stored")} == printed
    knocked = forage.knockout(organism, db=db)
    assert knocked["knocked_out"].iloc[-1] == "food sensors"
    rates = forage.profile(organism, db=db, foods=2, trials=4, timer=10.0)
    assert list(rates["k"]) == [1, 2] and len(rates.attrs["absorbed"]) == 4


def test_measurement_inputs_are_checked(data):
    walker = forage.Genome.from_text((data / "reference-walker.genome").read_text())
    for call in [
        lambda: forage.map(walker, resolution=1),
        lambda: forage.map(walker, timer=float("nan")),
        lambda: forage.map(walker, ablation="blind"),
        lambda: forage.map(7),
        lambda: forage.map(walker, db="x.db"),
        lambda: forage.profile(walker, foods=0),
        lambda: forage.assay(walker, directions=3),
        lambda: forage.assay(walker, seeds=(5, 1)),
        lambda: forage.knockout(3, db="/no/such.db"),
    ]:
        with pytest.raises(forage.Error):
            call()
