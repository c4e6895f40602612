"""Cohorts on Dask: three generated patients and a broken folder, on a LocalCluster of two
workers and on a dask-scheduler with two dask-worker processes started here (127.0.0.1, free
ports, stopped by process id); the table equals `tumorvis stats --json` of each study."""
import csv
import json
import os
import signal
import socket
import subprocess
import sys
import time

import pytest

from conftest import cli_stats

PATIENTS = ["patient-1", "patient-2", "patient-3"]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run_cohort(studies, output, *options, timeout=300):
    return subprocess.run([sys.executable, "-m", "tumorvis.cohort", *studies, "-o", output, "--transforms", "truth",
                           *options], capture_output=True, text=True, timeout=timeout)


@pytest.fixture(scope="module")
def studies(data_dir):
    return [os.path.join(data_dir, p) for p in PATIENTS] + [os.path.join(data_dir, "broken-study")]


@pytest.fixture(scope="module")
def expected(cli, studies, tmp_path_factory):
    """Per study: the CLI's statistics of the index built with the truth transforms."""
    tmp = tmp_path_factory.mktemp("cli")
    stats = {s: cli_stats(cli, s, tmp, os.path.basename(s) + ".nii.gz") for s in studies[:3]}
    for s in studies[:3]:  # each generated patient's index holds what its own truth.json says
        with open(os.path.join(s, "truth.json")) as f:
            truth = json.load(f)
        for t, st in zip(truth["timepoints"], stats[s]["timepoints"]):
            assert {k: v["voxels"] for k, v in t["regions"].items()} == {k: v["voxels"] for k, v in st["regions"].items()}
    return stats


def read_table(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def check_table(rows, studies, expected):
    broken = [r for r in rows if r["study"] == studies[3]]
    assert len(broken) == 1 and "study.json" in broken[0]["error"]
    for study in studies[:3]:
        stats = expected[study]
        mine = [r for r in rows if r["study"] == study]
        assert all(r["error"] == "" for r in mine)
        assert len(mine) == 2 * (7 + 3 + 1)
        for tp, name in enumerate(("tp1", "tp2")):
            t = stats["timepoints"][tp]
            by_region = {r["region"]: r for r in mine if r["timepoint"] == name}
            for region, size in t["regions"].items():
                assert int(by_region[region]["voxels"]) == size["voxels"]
                assert float(by_region[region]["ml"]) == size["ml"]
            for mask, size in t["masks"].items():
                assert int(by_region["mask:" + mask]["voxels"]) == size["voxels"]
                assert int(by_region["mask:" + mask]["ellipsoids"]) >= 1
            assert int(by_region["union"]["voxels"]) == t["union"]["voxels"]
            changed = by_region["mask:T2"]["change_growth_voxels"]
            assert (changed != "") == (tp == 1)
    # Different seeds are different patients.
    assert len({expected[s]["timepoints"][0]["union"]["voxels"] for s in studies[:3]}) == 3


def test_cohort_on_a_local_cluster_of_two_workers(studies, expected, tmp_path):
    out = str(tmp_path / "local.csv")
    result = run_cohort(studies, out, "--workers", "2")
    assert result.returncode == 0, result.stderr
    check_table(read_table(out), studies, expected)
    assert "failed: " + studies[3] in result.stdout


def test_cohort_on_an_external_scheduler_and_two_workers_one_of_which_dies(studies, expected, tmp_path):
    port = free_port()
    address = "tcp://127.0.0.1:%d" % port
    env = dict(os.environ)
    processes = []
    try:
        processes.append(subprocess.Popen(["dask-scheduler", "--host", "127.0.0.1", "--port", str(port),
                                           "--dashboard-address", ":0", "--no-show"], env=env,
                                          stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        for _ in range(2):
            # No nanny: the process id is the worker's own, so the test can kill it mid-task.
            processes.append(subprocess.Popen(["dask-worker", address, "--host", "127.0.0.1", "--nthreads", "1",
                                               "--no-nanny", "--no-dashboard", "--death-timeout", "60"], env=env,
                                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        wait_for_workers(address, 2)
        out = str(tmp_path / "external.csv")
        cohort = subprocess.Popen([sys.executable, "-m", "tumorvis.cohort", *studies, "-o", out, "--transforms",
                                   "truth", "--scheduler", address], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  text=True)
        # A worker dies while the studies run (each takes seconds): its task is retried on the other.
        time.sleep(4.0)
        os.kill(processes[1].pid, signal.SIGKILL)
        processes[1].wait()
        stdout, stderr = cohort.communicate(timeout=300)
        assert cohort.returncode == 0, stderr
        check_table(read_table(out), studies, expected)
    finally:
        for p in reversed(processes):  # by process id, whatever happened above
            if p.poll() is None:
                os.kill(p.pid, signal.SIGTERM)
        for p in processes:
            try:
                p.wait(timeout=20)
            except subprocess.TimeoutExpired:
                os.kill(p.pid, signal.SIGKILL)
                p.wait()


def wait_for_workers(address, count, timeout=60):
    from distributed import Client
    with Client(address, timeout="20s") as client:
        client.wait_for_workers(count, timeout=timeout)


def test_a_bogus_scheduler_fails_within_seconds_naming_it(studies, tmp_path):
    address = "tcp://127.0.0.1:%d" % free_port()  # nobody listens there
    out = str(tmp_path / "none.csv")
    start = time.monotonic()
    result = run_cohort(studies, out, "--scheduler", address, "--connect-timeout", "3", timeout=60)
    assert time.monotonic() - start < 20
    assert result.returncode == 2
    assert address in result.stderr and len(result.stderr.strip().splitlines()) == 1
    assert not os.path.exists(out)


def test_bad_arguments_are_refused_before_any_work(studies, tmp_path):
    result = run_cohort(studies, str(tmp_path), "--workers", "2")
    assert result.returncode == 2 and "is a folder" in result.stderr
    result = run_cohort(studies, str(tmp_path / "x.csv"), "--workers", "0")
    assert result.returncode == 2 and "--workers" in result.stderr
