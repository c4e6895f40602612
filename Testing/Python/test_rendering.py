"""Scripted session of the renderer and the IlluminationLab logic: every model renders and
reports its frame as `tumorvis render --json`; a Renderer keeps its effect graph."""
import json
import os
import subprocess

import numpy as np
import pytest

import tumorvis

MODELS = ["none", "phong", "half-angle", "directional-occlusion", "multidirectional-occlusion", "shadow-volume",
          "spherical-harmonics", "ambient-occlusion", "auto"]
# Small and quick: a few slices and samples per model, the render checks what it reports.
QUICK = {"half-angle": {"slices": 64}, "directional-occlusion": {"slices": 64},
         "multidirectional-occlusion": {"slices": 64}, "spherical-harmonics": {"samples": 8},
         "ambient-occlusion": {"clusters": 16}}


@pytest.fixture(scope="module")
def t1(sample_study):
    return tumorvis.Study.open(sample_study).series(0, "T1")


@pytest.fixture(scope="module")
def small_t1(t1):
    """The T1 at half resolution (every second voxel, twice the spacing): the models' volume
    builds take a fraction of the time, the head is the same."""
    half = np.ascontiguousarray(t1.array[::2, ::2, ::2])
    return tumorvis.Volume.from_array(half, spacing=t1.spacing * 2, origin=t1.origin, direction=t1.direction)


@pytest.mark.parametrize("model", MODELS)
def test_every_model_renders_and_reports_its_frame(small_t1, model):
    r = tumorvis.render(small_t1, model=model, size=(48, 40), view=(30, 15), light=(-40, 30), knobs=QUICK.get(model),
                        threads=2)
    assert r.image.shape == (40, 48, 4) and r.image.dtype == np.uint8
    frame = r.frame
    assert set(frame) == {"total_ms", "passes", "samples", "built", "model", "notes", "working_bytes"}
    assert frame["model"] == (model if model != "auto" else frame["model"]) and frame["model"] != "auto"
    assert frame["total_ms"] > 0
    covered = r.image[..., 3] > 128
    # The head fills the middle of the frame and leaves the corners empty.
    assert covered[20, 24] and not covered[0, 0]
    assert r.image[covered][:, :3].max() > 40


def test_the_frame_report_has_the_keys_of_the_cli(t1, cli, sample_study, tmp_path):
    out = subprocess.run([cli, "render", "--volume", os.path.join(sample_study, "tp1", "T1"), "--size", "32x32",
                          "--tf", "t1-skin", "-o", str(tmp_path / "r.png"), "--json"],
                         check=True, capture_output=True, text=True).stdout
    cli_frame = json.loads(out)["frames"][0]
    py_frame = tumorvis.render(t1, size=(32, 32)).frame
    assert set(cli_frame) == set(py_frame)
    assert cli_frame["built"] == py_frame["built"] and cli_frame["samples"] == py_frame["samples"]


def test_a_renderer_orbit_builds_its_structures_once(t1):
    renderer = tumorvis.Renderer(t1, model="phong", size=(40, 40))
    first = renderer.render(view=(0, 10))
    assert "normal-volume" in first.frame["built"]
    builds = renderer.counters
    for az in (30, 60, 90):
        frame = renderer.render(view=(az, 10)).frame
        assert frame["built"] == []
    assert renderer.counters == builds
    t1.modified()  # the voxels changed: the volume's structures are rebuilt
    renderer.render(view=(0, 10))
    assert renderer.counters["normals"] == builds["normals"] + 1


def test_an_orbit_moves_the_picture(t1):
    renderer = tumorvis.Renderer(t1, size=(40, 40))
    a = renderer.render(view=(0, 0)).image.astype(int)
    b = renderer.render(view=(90, 0)).image.astype(int)
    assert np.abs(a - b).mean() > 5


def test_save_writes_the_png_of_the_image(t1, tmp_path):
    r = tumorvis.render(t1, size=(24, 20))
    path = str(tmp_path / "r.png")
    r.save(path)
    with open(path, "rb") as f:
        assert f.read(8) == b"\x89PNG\r\n\x1a\n"


def test_bad_settings_raise_input_errors(t1):
    with pytest.raises(tumorvis.InputError, match="unknown model"):
        tumorvis.render(t1, model="raytraced")
    with pytest.raises(tumorvis.InputError, match="size"):
        tumorvis.render(t1, size=(0, 10))
    with pytest.raises(tumorvis.InputError):
        tumorvis.render(t1, model="half-angle", knobs={"slices": -5})
    with pytest.raises(TypeError):
        tumorvis.render(tumorvis.Volume.from_array(np.zeros((4, 4, 4), np.uint8)))


def test_a_probe_file_lights_sh_materials_and_a_bad_one_raises_naming_it(small_t1, tmp_path):
    # Radiance .hdr of 16 x 8 flat pixels: radiance 0.25 (RGBE 128,128,128 at 127), then 1 (at 129).
    images = []
    for exponent in (127, 129):
        path = tmp_path / ("uniform%d.hdr" % exponent)
        path.write_bytes(b"#?RADIANCE\n\n-Y 8 +X 16\n" + bytes([128, 128, 128, exponent]) * 128)
        r = tumorvis.render(small_t1, model="sh-materials", size=(24, 20), probe=str(path), knobs={"samples": 8})
        images.append(r.image[..., :3].astype(float))
    assert images[1].sum() > 1.5 * images[0].sum()  # four times the radiance, through sRGB
    bad = tmp_path / "square.hdr"
    bad.write_bytes(b"#?RADIANCE\n\n-Y 8 +X 8\n" + bytes([128, 128, 128, 128]) * 64)
    with pytest.raises(tumorvis.InputError, match="square.hdr.*twice as wide"):
        tumorvis.render(small_t1, model="sh-materials", size=(24, 20), probe=str(bad))


def test_ctrl_c_stops_a_render_and_the_next_one_works(t1):
    """SIGINT while the C++ render runs (no progress callback) raises KeyboardInterrupt out of
    render(), early. The render is long on any machine (768², multidirectional occlusion with
    4096 slices, one thread: 1.3 s here; the old case, 512² directional occlusion, took 0.25 s
    and had finished on CI before its one signal after 0.3 s), and SIGINT is sent every 20 ms
    from 50 ms on until the interrupt came. The handler raises once and ignores the stragglers,
    so no second KeyboardInterrupt escapes the test. A render that ignored the signal would
    still raise, right after it returned, so the interrupted call must also take less than half
    of the same render uninterrupted (0.21 s against 1.3 s here; run next, it shows that the
    next render works). A small image with many thin slices keeps the work before the first
    cancel check short: at 1536² with the default slices a SIGINT at 0.05 s stops a 1.56 s frame
    at 0.54 s (its pixel setup now polls per row; before, 0.67-0.77 s of 1.2 s: the rest is
    allocating the frame's buffers)."""
    import signal
    import threading
    import time
    raised = threading.Event()

    def one_shot(signum, frame):
        if not raised.is_set():
            raised.set()
            raise KeyboardInterrupt

    def send():
        if not raised.wait(0.05):
            while not raised.is_set():
                os.kill(os.getpid(), signal.SIGINT)
                raised.wait(0.02)

    renderer = tumorvis.Renderer(t1, model="multidirectional-occlusion", size=(768, 768), threads=1,
                                 knobs={"slices": 4096})
    previous = signal.signal(signal.SIGINT, one_shot)
    sender = threading.Thread(target=send)
    try:
        start = time.monotonic()
        sender.start()
        with pytest.raises(KeyboardInterrupt):
            renderer.render()
        interrupted = time.monotonic() - start
        sender.join()
    finally:
        raised.set()
        sender.join()
        signal.signal(signal.SIGINT, previous)
    start = time.monotonic()
    assert renderer.render().image.shape == (768, 768, 4)
    assert interrupted < 0.5 * (time.monotonic() - start)
    renderer.configure(size=(32, 32))
    assert renderer.render().image.shape == (32, 32, 4)


def test_illumination_lab_keeps_one_graph_per_model(t1):
    lab = tumorvis.IlluminationLab(t1)
    lab.set_knobs("half-angle", {"slices": 48})
    assert lab.knobs("half-angle")["slices"] == 48
    a = lab.render("phong", (32, 32))
    lab.render("half-angle", (32, 32))
    phong_builds = lab.counters("phong")
    lab.azimuth = 90
    b = lab.render("phong", (32, 32))
    assert lab.counters("phong") == phong_builds  # switching models and orbiting rebuilt nothing
    assert b.frame["built"] == [] and np.abs(a.image.astype(int) - b.image.astype(int)).mean() > 2


def test_illumination_lab_measure_finds_finer_settings_more_accurate(small_t1):
    rows = tumorvis.IlluminationLab(small_t1).measure("phong")
    for knob, larger_is_finer in (("step_mm", False), ("early_termination", True)):
        sweep = sorted((r for r in rows if r["knob"] == knob), key=lambda r: r["value"], reverse=not larger_is_finer)
        # From the coarsest to the finest setting, the error against the converged reference falls.
        errors = [r["rmse"] for r in sweep]
        assert len(errors) >= 3 and errors == sorted(errors, reverse=True), (knob, errors)
        assert all(r["model"] == "phong" and r["time_ms"] > 0 for r in sweep)
