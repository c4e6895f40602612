"""Shared fixtures of the scripted module tests: the CLI, the generated studies, their truth."""
import json
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    return os.environ["TUMORVIS_CLI"]


@pytest.fixture(scope="session")
def data_dir():
    return os.environ["TUMORVIS_TEST_DATA"]


@pytest.fixture(scope="session")
def sample_study(data_dir):
    return os.path.join(data_dir, "sample-study")


@pytest.fixture(scope="session")
def truth(sample_study):
    with open(os.path.join(sample_study, "truth.json")) as f:
        return json.load(f)


def cli_stats(cli, study, tmp_path, name="index.nii.gz"):
    """`tumorvis index --study S --transforms S/truth` then `tumorvis stats --json`: the CLI's table."""
    index = str(tmp_path / name)
    subprocess.run([cli, "index", "--study", study, "--transforms", os.path.join(study, "truth"), "-o", index],
                   check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    out = subprocess.run([cli, "stats", index, "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)
