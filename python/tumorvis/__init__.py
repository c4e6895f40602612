"""Tumorvis from Python: Logic's volumes, studies, tumor index, registration, rendering and the
TumorComparison module, wrapped (not re-implemented) by the extension tumorvis._tumorvis.

    import tumorvis
    study = tumorvis.Study.open("out/sample-study", transforms="truth")
    index = study.tumor_index()
    print(index.statistics()["timepoints"][0]["regions"]["T1+T2+PET"])
    tumorvis.render(study.series(0, "T1"), tf="t1-skin", model="phong", view=(30, 15)).save("t1.png")

Volume.array is a numpy view [k, j, i] of the voxels (no copy); world coordinates are LPS mm.
Long calls release the GIL, take progress=callable(fraction, stage), and stop on Ctrl-C
(KeyboardInterrupt). Errors: tumorvis.InputError (bad input, the CLI's one-line message and
exit 2), tumorvis.InternalError (exit 1), both tumorvis.Error; tumorvis.Cancelled.
"""
from ._tumorvis import (Cancelled, Comparison, Error, IlluminationLab, InputError, InternalError, Renderer,
                        RenderResult, Study, Transform, TumorIndex, Volume, load, load_mask, register, save,
                        skeleton, surface_change)

for _cls in (Error, InputError, InternalError, Cancelled):
    _cls.__module__ = "tumorvis"

__all__ = ["Cancelled", "Comparison", "Error", "IlluminationLab", "InputError", "InternalError", "Renderer",
           "RenderResult", "Study", "Transform", "TumorIndex", "Volume", "load", "load_mask", "register", "render",
           "save", "skeleton", "surface_change"]


def render(volume, tf="t1-skin", model="phong", size=(512, 512), view=(0.0, 0.0), light=None, knobs=None,
           ssao=False, depth_darkening=False, contours=False, zoom=1.0, threads=0, task=None, probe=None, progress=None):
    """One frame of `volume` (as `tumorvis render`): returns a RenderResult with .image
    (H x W x 4 uint8), .frame (the frame dict of `render --json`) and .save(png).
    knobs: {name: value} of the model (the `render --set` table). probe: sh-materials' light
    probe, a 2:1 lat-long .png or Radiance .hdr path (as `render --probe`). For several frames of one
    volume use a Renderer: it keeps its effect graph, so an orbit builds once."""
    settings = dict(tf=tf, model=model, size=size, view=view, light=light, knobs=knobs, ssao=ssao,
                    depth_darkening=depth_darkening, contours=contours, zoom=zoom, threads=threads)
    if task is not None:
        settings["task"] = task
    if probe is not None:
        settings["probe"] = probe
    return Renderer(volume, **settings).render(progress=progress)
