"""Fixtures of the Python module's tests: the forage command built beside the module (the CLI
the module is compared with), the source tree's test data, and a small evolved store."""

import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def forage_cli():
    path = os.environ.get("FORAGE_CLI")
    if not path:
        pytest.fail("FORAGE_CLI must name the forage executable (ctest sets it)")
    return path


@pytest.fixture(scope="session")
def data():
    return SOURCE / "tests" / "data"


def run_cli(forage_cli, *args, cwd=None):
    done = subprocess.run([forage_cli, *map(str, args)], cwd=cwd, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return done.stdout


@pytest.fixture(scope="session")
def small_store(tmp_path_factory, forage_cli):
    """Two repeats of a 12-organism, 3-generation demo, made by the command."""
    folder = tmp_path_factory.mktemp("store")
    db = folder / "s.db"
    run_cli(forage_cli, "evolve", "--db", db, "--population", 12, "--generations", 3,
            "--repeats", 2, "--seed", 3)
    return db
