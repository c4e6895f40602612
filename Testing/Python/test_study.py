"""Scripted session of the study logic (as Slicer's ScriptedLoadableModuleTest): open the sample
study, build the tumor index, check what it computes against truth.json and the CLI."""
import json
import os
import subprocess

import numpy as np
import pytest

import tumorvis
from conftest import cli_stats


@pytest.fixture(scope="module")
def study(sample_study):
    return tumorvis.Study.open(sample_study, transforms="truth")


@pytest.fixture(scope="module")
def index(study):
    return study.tumor_index()


def test_study_lists_both_time_points_with_their_series(study, truth):
    assert study.timepoints == [t["name"] for t in truth["timepoints"]]
    assert study.patient["id"] == "TV-SAMPLE-0001"
    assert study.series_info("tp2", "PET")["modality"] == "PT"


def test_volume_array_is_a_view_indexed_k_j_i(study):
    t1 = study.series(0, "T1")
    i, j, k = t1.size
    a = t1.array
    assert a.shape == (k, j, i) and a.dtype == np.float32
    b = t1.array
    assert np.shares_memory(a, b)  # both views of the same voxels, nothing copied
    old = float(a[3, 2, 1])
    a[3, 2, 1] = old + 1000.0
    assert float(t1.array[3, 2, 1]) == old + 1000.0


def test_index_to_world_follows_origin_direction_and_spacing(study):
    t2 = study.series(0, "T2")  # the tilted series: direction is not the identity
    ijk = np.array([[0, 0, 0], [5, 7, 3], [10.5, 0, 2]])
    expected = t2.origin + (t2.direction @ (ijk * t2.spacing).T).T
    assert np.allclose(t2.index_to_world(ijk), expected, atol=1e-9)
    assert abs(t2.direction[1, 2]) > 0.05  # the 6 degree tilt of the sample's T2
    assert np.allclose(t2.world_to_index(expected), ijk, atol=1e-9)


def test_statistics_match_the_ground_truth_of_the_sample(index, truth):
    stats = index.statistics()
    for t, s in zip(truth["timepoints"], stats["timepoints"]):
        for region, size in t["regions"].items():
            assert s["regions"][region]["voxels"] == size["voxels"], region
            assert s["regions"][region]["ml"] == pytest.approx(size["ml"], rel=1e-12)
        for mask, size in t["masks"].items():
            assert s["masks"][mask]["voxels"] == size["voxels"], mask


@pytest.fixture(scope="module")
def cli_statistics(cli, sample_study, tmp_path_factory):
    return cli_stats(cli, sample_study, tmp_path_factory.mktemp("cli"))


def test_statistics_equal_the_cli_stats_json(index, cli_statistics):
    assert index.statistics() == cli_statistics


def test_saved_index_is_the_one_the_cli_builds(index, cli_statistics, tmp_path):
    path = str(tmp_path / "py.nii.gz")
    index.save(path)
    assert tumorvis.TumorIndex.load(path).statistics() == cli_statistics


def test_ellipsoids_one_per_designed_component(index, truth):
    for tp, suffix in ((0, ""), (1, "-2")):
        for mask, size in truth["timepoints"][tp]["masks"].items():
            found = index.ellipsoids(mask + suffix)
            assert len(found) == size["components"], mask + suffix
            for e in found:
                # The MVEE encloses every voxel cube: its volume is at least the voxels' volume.
                assert e["volume_mm3"] >= e["voxels"] * 1.0 - 1e-6
                assert e["radii"][0] >= e["radii"][1] >= e["radii"][2] > 0


def test_ellipsoids_equal_the_cli_ellipsoids_json(index, cli, tmp_path):
    path = str(tmp_path / "index.nii.gz")
    index.save(path)
    out = subprocess.run([cli, "ellipsoids", path, "--json"], check=True, capture_output=True, text=True).stdout
    expected = json.loads(out)["components"]
    mine = index.ellipsoids()
    assert [(e["region"], e["voxels"]) for e in mine] == [(e["region"], e["voxels"]) for e in expected]
    for m, e in zip(mine, expected):
        assert np.allclose(m["center"], e["center"], rtol=0, atol=1e-9)
        assert np.allclose(m["radii"], e["radii"], rtol=1e-9)
        assert m["volume_mm3"] == pytest.approx(e["volume_mm3"], rel=1e-9)
        assert np.allclose(m["axes"].T.reshape(-1), e["axes"], atol=1e-9)  # rows of the CLI's list: the axes


def test_components_are_largest_first_and_add_up_to_the_mask(index, truth):
    comps = index.components("PET")
    assert [c["voxels"] for c in comps] == sorted((c["voxels"] for c in comps), reverse=True)
    assert sum(c["voxels"] for c in comps) == truth["timepoints"][0]["masks"]["PET"]["voxels"]


def test_surface_change_sees_the_designed_growth_and_shrinkage(index, truth):
    change = index.surface_change("T2")
    kinds = {c["kind"] for c in truth["changes"] if c["mask"] == "T2"}
    assert kinds == {"growth", "shrinkage"}
    assert change["growth_voxels"] > 0 and change["shrink_voxels"] > 0
    assert change["positions"].shape == (change["vectors"], 3)
    # Near each designed ball, the vectors are mostly of its kind (elsewhere only resampling
    # noise of the masks changes).
    for c in (c for c in truth["changes"] if c["mask"] == "T2"):
        near = np.linalg.norm(change["positions"] - np.array(c["center"]), axis=1) < c["radius_mm"] + 1.0
        of_kind = change["growth"][near] == (c["kind"] == "growth")
        assert near.sum() > 20 and of_kind.mean() > 0.8, c


def test_surface_change_of_two_masks_equals_the_study_route(index):
    before, after = index.mask("T1"), index.mask("T1-2")
    direct = tumorvis.surface_change(before, after)
    assert direct["growth_voxels"] == index.surface_change("T1")["growth_voxels"]
    sk = tumorvis.skeleton(before)
    assert sk.is_mask and 0 < int(sk.array.sum()) < int(before.array.sum())
    assert np.all(before.array[sk.array > 0] == 1)  # the skeleton lies inside the mask


def test_truth_transforms_load_as_the_truth_matrices(study, truth, sample_study):
    entry = truth["timepoints"][1]["transforms"]["PET"]
    t = tumorvis.Transform.load(os.path.join(sample_study, entry["from_reference_file"]))
    m = np.array(entry["from_reference"]["matrix"]).reshape(3, 3)
    assert np.allclose(t.matrix[:3, :3], m, atol=1e-9)
    assert np.allclose(t.matrix[:3, 3], entry["from_reference"]["translation"], atol=1e-9)
    p = np.array([[10.0, -20.0, 30.0]])
    assert np.allclose(t.inverse().apply(t.apply(p)), p)


def test_volume_round_trips_through_nifti(tmp_path):
    a = np.arange(4 * 5 * 6, dtype=np.float32).reshape(4, 5, 6)
    direction = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    v = tumorvis.Volume.from_array(a, spacing=(0.5, 1.0, 2.0), origin=(1, 2, 3), direction=direction)
    assert v.size == (6, 5, 4)
    path = str(tmp_path / "v.nii.gz")
    tumorvis.save(v, path)
    w = tumorvis.load(path)
    assert np.array_equal(w.array, a)
    assert np.allclose(w.spacing, [0.5, 1.0, 2.0]) and np.allclose(w.origin, [1, 2, 3], atol=1e-5)
    assert np.allclose(w.direction, direction, atol=1e-6)


def test_bad_input_raises_the_cli_message(cli, tmp_path):
    missing = str(tmp_path / "no-study")
    with pytest.raises(tumorvis.InputError) as error:
        tumorvis.Study.open(missing)
    stderr = subprocess.run([cli, "index", "--study", missing, "-o", str(tmp_path / "i.nii.gz")],
                            capture_output=True, text=True).stderr
    assert stderr.strip() == "tumorvis: error: " + str(error.value)
    assert isinstance(error.value, tumorvis.Error) and "\n" not in str(error.value)
    with pytest.raises(tumorvis.InputError, match="unknown region"):
        tumorvis.TumorIndex(tumorvis.Volume.from_array(np.zeros((2, 2, 2), np.uint8))).ellipsoids("T4")
    with pytest.raises(tumorvis.InputError, match="output must end in .nii"):
        tumorvis.save(tumorvis.Volume.from_array(np.zeros((2, 2, 2))), str(tmp_path / "x.png"))


def test_ctrl_c_cancels_a_registration_cleanly(study):
    import signal
    import threading
    import time
    fixed, moving = study.series(0, "T1"), study.series(0, "T2")
    # One full-resolution level of many iterations: far longer than the 0.5 s before Ctrl-C.
    long_run = dict(shrink_factors=[1], smoothing_sigmas_mm=[0.0], iterations_per_level=100000,
                    minimum_step_length=1e-12, relaxation_factor=0.9999)
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    start = time.monotonic()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        tumorvis.register(fixed, moving, **long_run)
    assert time.monotonic() - start < 5.0
    timer.join()


def test_progress_callback_reports_and_its_exception_cancels(study):
    fixed, moving = study.series(0, "T1"), study.series(0, "PET")
    seen = []

    def progress(fraction, stage):
        seen.append((fraction, stage))
        if len(seen) == 3:
            raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        tumorvis.register(fixed, moving, progress=progress, shrink_factors=[4], smoothing_sigmas_mm=[2.0])
    assert len(seen) == 3 and all(0 <= f <= 1 and "registering" in s for f, s in seen)
