"""Scripted session of the TumorComparison module: open the sample study, drive the lens, the
selection and the time point, and check what the views show against truth.json."""
import math

import numpy as np
import pytest

import tumorvis

COLOURS = {"T1": (1, 0, 0), "T2": (0, 1, 0), "PET": (0, 0, 1), "T1+T2": (1, 1, 0), "T2+PET": (0, 1, 1),
           "T1+PET": (1, 0, 1), "T1+T2+PET": (1, 1, 1)}


@pytest.fixture(scope="module")
def comparison(sample_study):
    return tumorvis.Comparison(tumorvis.Study.open(sample_study, transforms="truth"))


def opaque_in_lens(view, shrink=0.8):
    img = view["image"].astype(int)
    x, y, r = view["lens_circle"]
    yy, xx = np.mgrid[:img.shape[0], :img.shape[1]]
    inside = (xx - x) ** 2 + (yy - y) ** 2 < (shrink * r) ** 2
    return img[inside & (img[..., 3] > 250)][:, :3]


def test_lens_starts_at_the_union_centre_and_sees_every_region(comparison):
    assert np.allclose(comparison.state["lens_center"], comparison.union_center())
    assert set(comparison.regions_in_lens()) == set(COLOURS)
    comparison.set_lens(center=comparison.union_center() + np.array([0.0, 0.0, 70.0]), radius_mm=5)
    assert comparison.regions_in_lens() == []
    comparison.set_lens(center=comparison.union_center(), radius_mm=20)
    assert comparison.state["lens_radius_mm"] == 20


@pytest.mark.parametrize("region", ["T1+T2+PET", "T1", "T2+PET"])
def test_closeup_with_one_region_selected_shows_only_its_colour_in_the_lens(comparison, region):
    comparison.set_timepoint(0)
    comparison.set_lens(center=comparison.union_center(), radius_mm=20)
    comparison.select([region])
    assert comparison.state["selected"] == [region]
    px = opaque_in_lens(comparison.render_closeup((128, 128)))
    assert len(px) > 100
    colour = np.array(COLOURS[region], bool)
    on, off = px[:, colour], px[:, ~colour]
    # The selected colour's channels are equal (shading scales them alike), the others never above.
    assert np.all(on.max(1) - on.min(1) <= 1)
    if off.size:
        assert np.all(off.max(1) <= on.min(1) + 1)
        # Besides black silhouettes and grey contours, many pixels are clearly that colour.
        assert np.sum(on.min(1) > off.max(1) + 20) > 50


def test_closeup_selection_changes_what_is_opaque(comparison):
    comparison.select(["T1+T2+PET"])
    white = opaque_in_lens(comparison.render_closeup((96, 96)))
    comparison.select(list(COLOURS))
    everything = opaque_in_lens(comparison.render_closeup((96, 96)))
    assert len(everything) > len(white)
    assert np.any(everything[:, 0] > everything[:, 1] + 20)  # now red (T1) shows too


def test_ring_angles_follow_the_region_sizes_of_the_shown_time_point(comparison, truth):
    for tp in (0, 1):
        comparison.set_timepoint(tp)
        ring = comparison.ring()
        sizes = truth["timepoints"][tp]["regions"]
        assert {k: v["voxels"] for k, v in ring["regions"].items()} == {k: v["voxels"] for k, v in sizes.items()}
        angles = {}
        for band in ring["bands"]:
            if band["region"] != "T1+T2+PET":
                angles[band["region"]] = band["end_rad"] - band["start_rad"]
        total = sum(sizes[r]["voxels"] for r in angles)
        for region, angle in angles.items():
            assert angle / (2 * math.pi) == pytest.approx(sizes[region]["voxels"] / total, rel=1e-9), region
    comparison.set_timepoint(0)


def test_context_view_shows_the_tumor_in_the_overlap_colours(comparison):
    comparison.select(list(COLOURS))
    comparison.orbit(30, 15)
    a = comparison.render_context((96, 96))
    img = a["image"].astype(int)
    assert a["frame"]["total_ms"] > 0
    saturated = (img[..., :3].max(-1) - img[..., :3].min(-1)) > 60
    assert saturated.sum() > 30  # coloured tumor inside the grey head
    comparison.orbit(120, 15)
    b = comparison.render_context((96, 96))["image"].astype(int)
    assert np.abs(img - b).mean() > 3


def test_slices_follow_the_radiological_convention_and_show_the_masks(comparison):
    comparison.set_cursor(None)
    views = comparison.render_slices(160)
    assert views["axial"]["edges"] == ("R", "L", "A", "P")
    assert views["coronal"]["edges"][:2] == ("R", "L")
    for name, v in views.items():
        img = v["image"].astype(int)
        coloured = (img.max(-1) - img.min(-1)) > 40
        assert coloured.sum() > 20, name  # the masks through the lens centre are overlaid
    comparison.set_cursor(comparison.union_center() + np.array([0.0, 0.0, 60.0]))
    above = comparison.render_slices(160)["axial"]["image"].astype(int)
    # 60 mm above the union centre: no mask, and the plane misses the 20 mm lens (no circle).
    assert ((above.max(-1) - above.min(-1)) > 40).sum() == 0
    comparison.set_cursor(None)


def test_bad_scripted_calls_raise_input_errors(comparison):
    with pytest.raises(tumorvis.InputError, match="unknown overlap region"):
        comparison.select(["T4"])
    with pytest.raises(tumorvis.InputError, match="lens radius"):
        comparison.set_lens(radius_mm=-1)
    with pytest.raises(tumorvis.InputError):
        comparison.set_timepoint(2)
    # The one lens rule of the GUI and the CLI: 1..1000 mm; a refused call changes nothing.
    assert tumorvis.Comparison.LENS_RADIUS_RANGE_MM == (1.0, 1000.0)
    radius = comparison.state["lens_radius_mm"]
    with pytest.raises(tumorvis.InputError, match=r"lens radius: must be within 1\.\.1000 mm, not 0\.5"):
        comparison.set_lens(radius_mm=0.5)
    assert comparison.state["lens_radius_mm"] == radius
    with pytest.raises(tumorvis.InputError, match="elevation"):
        comparison.orbit(0, 95)
