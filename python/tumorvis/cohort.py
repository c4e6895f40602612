"""Cohorts on Dask: the tumor index, statistics, ellipsoids and surface change of many studies,
one Dask task per study, gathered into one CSV table.

    python3 -m tumorvis.cohort STUDY_DIR... -o RESULTS.csv [--scheduler tcp://HOST:PORT]
                               [--transforms SUBDIR] [--workers N] [--connect-timeout S]

Without --scheduler the studies run on a distributed.LocalCluster on this machine (--workers
processes of one thread each; default: one per core); with it, on an existing cluster
(`dask-scheduler` and `dask-worker tcp://HOST:PORT` processes that can import tumorvis, e.g.
PYTHONPATH=build/python). --transforms SUBDIR uses each study's SUBDIR/*_from_reference.tfm
(the sample's truth/) instead of registering.

One row per study x time point x region: the seven exclusive overlap regions (T1, T2, PET,
T1+T2, T1+PET, T2+PET, T1+T2+PET, as `tumorvis stats --json` "regions"), each mask's total
(mask:T1, mask:T2, mask:PET, the stats "masks") and the union; columns COLUMNS below. A mask
row carries the ellipsoid summary of that mask's components and, at the second time point, its
surface change from the first; an overlap row of several masks its ellipsoids. A study that
fails gives one row with its `error` and does not stop the others. A worker that dies mid-task
has its task retried on another worker (Dask's default), so the table is still complete.
Exit status: 0 (also when some studies failed: see their rows), 2 on bad arguments or an
unreachable scheduler, 1 on an internal error.
"""
import argparse
import csv
import logging
import os
import sys
import time

COLUMNS = ["study", "timepoint", "region", "voxels", "ml",
           "ellipsoids", "ellipsoid_volume_mm3", "ellipsoid_largest_radius_mm",
           "change_growth_voxels", "change_shrink_voxels", "change_median_mm", "change_max_mm",
           "seconds", "error"]
ROLES = ("T1", "T2", "PET")
OVERLAPS = ("T1", "T2", "PET", "T1+T2", "T1+PET", "T2+PET", "T1+T2+PET")


def analyse_study(path, transforms_subdir=None):
    """The rows of one study (runs on a Dask worker). Never raises: a failure is an error row."""
    import tumorvis
    start = time.monotonic()
    try:
        transforms = os.path.join(path, transforms_subdir) if transforms_subdir else None
        study = tumorvis.Study.open(path, transforms=transforms)
        index = study.tumor_index()
        statistics = index.statistics()
        ellipsoids = {}
        for e in index.ellipsoids():
            ellipsoids.setdefault(e["region"], []).append(e)
        changes = {role: index.surface_change(role) for role in ROLES}
    except tumorvis.Error as error:
        return [{"study": path, "error": str(error), "seconds": time.monotonic() - start}]
    except Exception as error:  # a bug: still one row, the others go on
        return [{"study": path, "error": "internal error: %s" % error, "seconds": time.monotonic() - start}]
    seconds = time.monotonic() - start
    rows = []
    for tp, (name, stats) in enumerate(zip(study.timepoints, statistics["timepoints"])):
        suffix = "" if tp == 0 else "-2"

        def row(region, size, ellipsoid_region=None, change=None):
            r = {"study": path, "timepoint": name, "region": region, "voxels": size["voxels"], "ml": size["ml"],
                 "seconds": seconds}
            found = ellipsoids.get(ellipsoid_region, []) if ellipsoid_region else None
            if found is not None:
                r["ellipsoids"] = len(found)
                r["ellipsoid_volume_mm3"] = sum(e["volume_mm3"] for e in found)
                r["ellipsoid_largest_radius_mm"] = max((float(e["radii"][0]) for e in found), default=0.0)
            if change is not None:
                r["change_growth_voxels"] = change["growth_voxels"]
                r["change_shrink_voxels"] = change["shrink_voxels"]
                r["change_median_mm"] = change["median_mm"]
                r["change_max_mm"] = change["max_mm"]
            return r

        for region in OVERLAPS:
            # Exclusive single-mask regions have no ellipsoids of their own (as `tumorvis ellipsoids`).
            rows.append(row(region, stats["regions"][region], region + suffix if "+" in region else None))
        for role in ROLES:
            rows.append(row("mask:" + role, stats["masks"][role], role + suffix, changes[role] if tp == 1 else None))
        rows.append(row("union", stats["union"]))
    return rows


def _fail(message, status=2):
    print("tumorvis.cohort: error: %s" % message.replace("\n", "\\n"), file=sys.stderr)
    return status


def _connect(args):
    """A Client on the given scheduler, or on a new LocalCluster; (client, cluster or None)."""
    from distributed import Client, LocalCluster
    if args.scheduler:
        try:
            return Client(args.scheduler, timeout="%ss" % args.connect_timeout), None
        except (OSError, TimeoutError, ValueError) as error:
            raise ConnectionError("%s: cannot reach the Dask scheduler within %g s (%s)" %
                                  (args.scheduler, args.connect_timeout, str(error).splitlines()[0] if str(error) else
                                   type(error).__name__))
    cluster = LocalCluster(n_workers=args.workers or os.cpu_count() or 1, threads_per_worker=1, processes=True,
                           dashboard_address=None, silence_logs=logging.ERROR)
    return Client(cluster), cluster


def _write_csv(rows, path):
    """All at once: a temporary file renamed over `path`, so a failed run leaves no half table."""
    folder = os.path.dirname(os.path.abspath(path))
    temporary = os.path.join(folder, ".%s.%d.tmp" % (os.path.basename(path), os.getpid()))
    try:
        with open(temporary, "w", newline="") as out:
            writer = csv.DictWriter(out, fieldnames=COLUMNS, restval="", extrasaction="ignore")
            writer.writeheader()
            for r in rows:
                writer.writerow({k: repr(v) if isinstance(v, float) else v for k, v in r.items()})
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)


def run(studies, output, scheduler=None, transforms=None, workers=None, connect_timeout=10.0):
    """The table's rows (also written to `output` when given); raises ConnectionError when the
    scheduler cannot be reached."""
    args = argparse.Namespace(scheduler=scheduler, workers=workers, connect_timeout=connect_timeout)
    client, cluster = _connect(args)
    try:
        futures = client.map(analyse_study, list(studies), transforms_subdir=transforms, pure=False)
        rows = [r for rows in client.gather(futures) for r in rows]
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    if output:
        _write_csv(rows, output)
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m tumorvis.cohort", description=__doc__.split("\n\n")[0])
    parser.add_argument("studies", nargs="+", metavar="STUDY_DIR")
    parser.add_argument("-o", dest="output", required=True, metavar="RESULTS.csv")
    parser.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="an existing Dask scheduler (default: a LocalCluster)")
    parser.add_argument("--transforms", metavar="SUBDIR", help="each study's SUBDIR/*_from_reference.tfm instead of registering")
    parser.add_argument("--workers", type=int, metavar="N", help="LocalCluster worker processes (default: one per core)")
    parser.add_argument("--connect-timeout", type=float, default=10.0, metavar="S", help="seconds to reach --scheduler")
    args = parser.parse_args(argv)
    if args.workers is not None and not 1 <= args.workers <= 1024:
        return _fail("--workers %d: must be within 1..1024" % args.workers)
    if args.workers is not None and args.scheduler:
        return _fail("--workers is for the LocalCluster; an external cluster has the workers it has")
    if not 0 < args.connect_timeout <= 3600:
        return _fail("--connect-timeout %g: must be within 0..3600 s" % args.connect_timeout)
    # The output is checked before any work (as the CLI does).
    folder = os.path.dirname(os.path.abspath(args.output))
    if os.path.isdir(args.output) or args.output.endswith("/"):
        return _fail("%s: is a folder, not a CSV file" % args.output)
    if not os.path.isdir(folder):
        return _fail("%s: its folder does not exist" % args.output)
    if not os.access(folder, os.W_OK):
        return _fail("%s: its folder is not writable" % args.output)
    start = time.monotonic()
    try:
        rows = run(args.studies, args.output, args.scheduler, args.transforms, args.workers, args.connect_timeout)
    except ConnectionError as error:
        return _fail(str(error))
    except KeyboardInterrupt:
        print("\ntumorvis.cohort: cancelled; no output written", file=sys.stderr)
        return 130
    failed = sorted({r["study"] for r in rows if r.get("error")})
    print("%d studies, %d rows in %.1f s -> %s%s" % (len(args.studies), len(rows), time.monotonic() - start, args.output,
                                                    "; failed: %s" % ", ".join(failed) if failed else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
