"""Evolution from Python writes the store the command writes, and a stop between generations
leaves a store that resume() finishes."""

import os
import signal
import threading

import pytest

import forage
from conftest import run_cli

CONFIG = """[experiment]
name = "from python"
seed = 11
repeats = 2
generations = 3
[population]
size = 10
[evaluation]
directions = 2
timer = 4.0
"""


def content_hash(forage_cli, db):
    for line in run_cli(forage_cli, "verify", "--db", db).splitlines():
        if line.startswith("content hash of the evolution"):
            return line.rsplit(" ", 1)[1]
    raise AssertionError("verify printed no content hash")


# What the two stores must hold alike, row for row (the execution log, which records the
# process and its timing, is the one part that differs).
DUMPS = [
    "SELECT * FROM experiments ORDER BY id",
    "SELECT * FROM runs ORDER BY id",
    "SELECT * FROM organisms ORDER BY id",
    "SELECT * FROM mutations ORDER BY 1, 2, 3",
    "SELECT * FROM evaluations ORDER BY run_id, generation, organism_id",
    "SELECT * FROM selections ORDER BY 1, 2, 3",
    "SELECT * FROM rejected_draws ORDER BY 1, 2, 3",
]


def dump(db):
    store = forage.open(db)
    return [store.sql(q).astype(object).where(lambda f: f.notna(), None).values.tolist()
            for q in DUMPS]


def test_evolve_writes_the_store_the_command_writes(forage_cli, tmp_path):
    (tmp_path / "stage.toml").write_text(CONFIG)
    run_cli(forage_cli, "evolve", "--config", tmp_path / "stage.toml", "--db", tmp_path / "cli.db")
    seen = []
    experiment = forage.evolve(str(tmp_path / "stage.toml"), db=tmp_path / "py.db", threads=2,
                               progress=seen.append)
    assert experiment == 1
    # Repeats evolve side by side: every (repeat, generation) once, each repeat in order.
    assert sorted((p["repeat"], p["generation"]) for p in seen) == \
        [(r, g) for r in range(2) for g in range(3)]
    for r in range(2):
        assert [p["generation"] for p in seen if p["repeat"] == r] == [0, 1, 2]
    assert content_hash(forage_cli, tmp_path / "py.db") == \
        content_hash(forage_cli, tmp_path / "cli.db")
    assert dump(tmp_path / "py.db") == dump(tmp_path / "cli.db")
    text = forage.evolve(CONFIG, db=tmp_path / "text.db", threads=1)
    assert text == 1
    assert content_hash(forage_cli, tmp_path / "text.db") == \
        content_hash(forage_cli, tmp_path / "cli.db")


def test_a_stop_between_generations_and_resume(forage_cli, tmp_path):
    (tmp_path / "stage.toml").write_text(CONFIG)
    run_cli(forage_cli, "evolve", "--config", tmp_path / "stage.toml", "--db", tmp_path / "cli.db")

    def stop_after_first(progress):
        if progress["generation"] == 0:
            os.kill(os.getpid(), signal.SIGINT)  # as Ctrl-C in a notebook

    with pytest.raises(KeyboardInterrupt, match="resume"):
        forage.evolve(str(tmp_path / "stage.toml"), db=tmp_path / "py.db",
                      progress=stop_after_first)
    assert forage.resume(tmp_path / "py.db") >= 1
    assert content_hash(forage_cli, tmp_path / "py.db") == \
        content_hash(forage_cli, tmp_path / "cli.db")


def test_a_failing_progress_callback_stops_and_raises(tmp_path):
    def fail(progress):
        raise ValueError("the notebook's callback failed")

    with pytest.raises(ValueError, match="callback failed"):
        forage.evolve(CONFIG, db=tmp_path / "f.db", progress=fail)


def test_bad_configs_raise_and_make_no_store(tmp_path):
    for config in ["[experiment]\nname = 3\n", "[population]\nsize = -1\n", "not toml ["]:
        with pytest.raises(forage.Error):
            forage.evolve(config, db=tmp_path / "bad.db")
    assert not (tmp_path / "bad.db").exists()
    with pytest.raises(forage.Error):
        forage.evolve(str(tmp_path / "missing.toml"), db=tmp_path / "bad.db")
    with pytest.raises(forage.Error):
        forage.resume(tmp_path / "absent.db")
