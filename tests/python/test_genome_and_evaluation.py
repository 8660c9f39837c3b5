"""Genomes and evaluation: the same texts as `forage genome`, the same JSON as `forage eval
--json` byte for byte on 1 and 2 threads, and the GIL released while a batch simulates."""

import json
import os
import threading
import time

import pytest

import forage
from conftest import run_cli


def test_random_mutate_cross_are_the_commands(forage_cli, tmp_path):
    g = forage.Genome.random(5)
    printed = run_cli(forage_cli, "genome", "random", "--seed", 5)
    assert g == forage.Genome.from_text(printed)
    (tmp_path / "g.genome").write_text(g.to_text())
    mutant = g.mutate(7)
    printed = run_cli(forage_cli, "genome", "mutate", tmp_path / "g.genome", "--seed", 7)
    assert mutant == forage.Genome.from_text(printed)
    other = forage.Genome.random(6)
    (tmp_path / "h.genome").write_text(other.to_text())
    for graft in (False, True):
        child = g.cross(other, 9, graft=graft)
        args = ["genome", "cross", tmp_path / "g.genome", tmp_path / "h.genome", "--seed", 9]
        printed = run_cli(forage_cli, *(args + (["--graft"] if graft else [])))
        assert child == forage.Genome.from_text(printed)
    assert len(g.hash) == 32 and g.hash != mutant.hash


@pytest.mark.parametrize("name, options", [
    ("reference-walker.genome", {}),
    ("stage1-steerer.genome", {"directions": 8, "food_distance": 5.0, "timer": 30.0}),
    ("demo-forager.genome", {"directions": 2, "foods": 2, "food_distance": 4.0, "seed": 3}),
])
def test_evaluate_is_eval_json_byte_for_byte(forage_cli, data, name, options):
    genome = forage.Genome.from_text((data / name).read_text())
    flags = []
    for key, value in options.items():
        flag = {"food_distance": "--food-distance"}.get(key, "--" + key)
        flags += [flag, value]
    printed = run_cli(forage_cli, "eval", data / name, "--json", *flags).rstrip("\n")
    for threads in (1, 2):
        texts = forage._forage.evaluate_all(
            [genome], forage._spec_toml({k: v for k, v in options.items() if k != "seed"}),
            options.get("seed", 0), threads, None)
        assert texts == [printed]
    assert forage.evaluate(genome, **options) == json.loads(printed)


def test_a_batch_is_the_same_on_any_thread_count(data):
    walker = forage.Genome.from_text((data / "reference-walker.genome").read_text())
    genomes = [walker] + [walker.mutate(seed) for seed in range(1, 8)]
    one = forage.evaluate_many(genomes, threads=1, directions=2, timer=4.0)
    two = forage.evaluate_many(genomes, threads=2, directions=2, timer=4.0)
    assert one == two
    assert [r["genome"] for r in one] == [g.hash for g in genomes]


def test_the_gil_is_released_during_a_batch(data):
    walker = forage.Genome.from_text((data / "reference-walker.genome").read_text())
    genomes = [walker.mutate(seed) for seed in range(1, 9)]
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.005)

    counter = threading.Thread(target=count)
    counter.start()
    start = time.monotonic()
    forage.evaluate_many(genomes, threads=1, directions=4, timer=10.0)
    end = time.monotonic()
    done.set()
    counter.join()
    during = [t for t in ticks if start < t < end]
    # Held, the GIL would leave the counter one tick at most while the batch simulates.
    assert end - start > 0.05 and len(during) >= 5, (end - start, len(during))


def test_bad_inputs_raise_forage_error(data, tmp_path):
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    walker = forage.Genome.from_text((data / "reference-walker.genome").read_text())
    cases = [
        lambda: forage.Genome.from_text("garbage"),
        lambda: forage.Genome.from_text(""),
        lambda: forage.Genome.from_text("\x00\xff" * 100),
        lambda: forage.evaluate(walker, timer=-1.0),
        lambda: forage.evaluate(walker, timer=float("nan")),
        lambda: forage.evaluate(walker, directions=10**9),
        lambda: forage.evaluate(walker, no_such_key=1),
        lambda: forage.evaluate(walker, fitness="nonsense"),
        lambda: forage.evaluate(walker, seed=-1),
        lambda: forage.evaluate("not a genome"),
        lambda: forage.evaluate(walker, description="/no/such.desc"),
        lambda: forage.evaluate(walker, description="/dev/null"),
        lambda: forage.open("/no/such/store.db"),
        lambda: forage.open(data / "reference-walker.genome"),
        lambda: forage.open("/dev/null"),
        lambda: forage.open(fifo),
        lambda: forage.evaluate(walker, description=fifo),
        lambda: forage.evaluate(walker, description="/dev/zero"),
        lambda: forage.evaluate(walker, description=str(data)),
        lambda: forage.Genome.from_text("x" * (8 << 20)),
        lambda: forage.evolve(str(fifo), db=tmp_path / "e.db"),
    ]
    for case in cases:
        with pytest.raises(forage.Error) as raised:
            case()
        assert str(raised.value)
    assert not (tmp_path / "e.db").exists()


def test_random_bytes_as_genome_text_never_crash():
    import random
    draw = random.Random(20261222)
    for _ in range(300):
        size = draw.choice([0, 1, 7, 64, 1000])
        text = "".join(chr(draw.randrange(0, 0x250)) for _ in range(size))
        try:
            g = forage.Genome.from_text(text)
        except forage.Error:
            continue
        assert forage.Genome.from_text(g.to_text()) == g
