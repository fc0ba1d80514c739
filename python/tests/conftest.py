"""Shared fixtures: the CLI built with the module (to compare results with)
and the repository's test data, both passed by CTest in the environment."""

import json
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("FIELDGUIDE_CLI")
    if not path or not os.path.exists(path):
        pytest.skip("FIELDGUIDE_CLI is not set: run the suite through ctest")
    return path


@pytest.fixture(scope="session")
def data_dir():
    path = os.environ.get("FIELDGUIDE_TEST_DATA")
    if not path:
        pytest.skip("FIELDGUIDE_TEST_DATA is not set: run the suite through ctest")
    return path


@pytest.fixture
def run_cli(cli, tmp_path):
    """Runs a fieldguide command and returns its --json output as a dict."""

    def run(*args):
        out = tmp_path / "cli.json"
        subprocess.run([cli, *args, "--json", str(out)], check=True, capture_output=True)
        return json.loads(out.read_text())

    return run
