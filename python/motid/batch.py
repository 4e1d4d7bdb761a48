"""Many trials at once on Dask distributed (docs/batch.md):

    python3 -m motid.batch MANIFEST.yaml [--scheduler ADDRESS] [--workers N] [--out DIR] [--force]

runs every trial of the manifest through the Python package (motid.calibrate, identify, excite,
optimize, dynamics), in parallel: without --scheduler on a local cluster of N worker processes
(default: one per core), with it on the workers of a running `dask scheduler`. Progress goes to
stderr; DIR/batch.csv, DIR/batch.json and DIR/batch.png hold the results. A failing trial is
recorded with its message and exit class and the others go on; a trial whose worker dies is run
again on another worker; a rerun skips the trials whose outputs are complete (--force redoes them).

Exit status: 0 every trial done, 1 some trial failed (or the cluster could not be reached), 2 a
bad manifest or bad arguments.
"""
import argparse
import logging
import os
import shutil
import sys
import time

from . import _batch_trial as trial_lib
from ._batch_manifest import ManifestError, load_manifest
from ._batch_report import write_overview, write_tables

EXIT_DONE, EXIT_FAILED, EXIT_BAD_MANIFEST = 0, 1, 2


class _Progress:
    """Lines 'batch: <trial> done in 2.1 s on host:pid [done 3, failed 0, left 5]' on stderr."""

    def __init__(self, total, stream):
        self.total, self.stream = total, stream
        self.done = self.failed = 0

    def say(self, text):
        if self.stream is not None:
            print(f"batch: {text}", file=self.stream, flush=True)

    def record(self, r):
        if r["status"] == "done":
            self.done += 1
            what = (f"done (complete from an earlier run, {r['wall_time_s']:.2f} s)" if r["reused"]
                    else f"done in {r['wall_time_s']:.2f} s on {r['worker']}")
        else:
            self.failed += 1
            what = f"failed ({r['error_class']}, exit {r['exit_code']}): {r['message']}"
        left = self.total - self.done - self.failed
        self.say(f"{r['trial']} {what} [done {self.done}, failed {self.failed}, left {left}]")


def _lost_record(t, error_class, message, started):
    return {"trial": t.name, "subcommand": t.subcommand, "status": "failed",
            "wall_time_s": time.perf_counter() - started, "source": t.source, "out": t.out,
            "worker": "",
            "reused": False, "error_class": error_class,
            "exit_code": trial_lib.EXIT_CODES[error_class], "message": message, "summary": {}}


def _client(scheduler, workers, retries):
    """A Dask client of the scheduler at `scheduler` (an address or a scheduler file), or of a
    new local cluster of `workers` processes, one thread each (a trial's pipeline has its own
    threads where it has any)."""
    import dask
    from distributed import Client, LocalCluster
    if scheduler and os.path.isfile(scheduler):  # a --scheduler-file of `dask scheduler`
        return Client(scheduler_file=scheduler, timeout="20s"), None
    if scheduler:
        return Client(scheduler, timeout="20s"), None
    # A trial whose worker dies is given to another worker up to `retries` times.
    with dask.config.set({"distributed.scheduler.allowed-failures": retries}):
        cluster = LocalCluster(n_workers=workers or os.cpu_count() or 1, threads_per_worker=1,
                               processes=True, dashboard_address=None,
                               silence_logs=logging.ERROR)
    return Client(cluster), cluster


def run_batch(manifest, scheduler=None, workers=None, out=None, force=False, stream=sys.stderr):
    """Runs the batch of `manifest` (a path) and writes its tables; returns (exit status, the
    batch as a dict). ManifestError (a ValueError) for a bad manifest."""
    from distributed import as_completed
    from distributed.scheduler import KilledWorker

    started = time.perf_counter()
    # On a local cluster the workers import the same motid as this process: a trial it cannot
    # run is a manifest error. A remote worker's motid may differ; it reports its own.
    available = None if scheduler else trial_lib.available_pipelines()
    m = load_manifest(manifest, out=out, available=available)
    try:
        os.makedirs(m.out, exist_ok=True)
    except OSError as e:
        raise ManifestError(f"{m.out}: cannot create the batch's folder ({e.strerror})") from None
    progress = _Progress(len(m.trials), stream)
    records = {}
    pending = []
    for t in m.trials:
        marker = None if force else trial_lib.read_done(t.out, t.fingerprint)
        if marker is None:
            pending.append(t)
        else:
            records[t.name] = trial_lib.reused_record(t, marker)
            progress.record(records[t.name])

    cluster = None
    if pending:
        try:
            client, cluster = _client(scheduler, workers, m.retries)
        except (OSError, TimeoutError) as e:
            if stream is not None:
                print(f"motid batch: error: cannot reach the scheduler at {scheduler}: {e}",
                      file=stream)
            return EXIT_FAILED, None
        try:
            n = len(client.scheduler_info().get("workers", {}))
            progress.say(f"{len(pending)} trials to run on {n} workers "
                         f"({'scheduler ' + scheduler if scheduler else 'local cluster'}), "
                         f"{len(m.trials) - len(pending)} complete already")
            futures = {}
            for t in pending:
                f = client.submit(trial_lib.run_trial, t, force, key=f"motid-trial-{t.name}",
                                  retries=m.retries, pure=False)
                futures[f.key] = (t, f)
            for f in as_completed([f for _, f in futures.values()]):
                t = futures[f.key][0]
                try:
                    r = f.result()
                except KilledWorker as e:
                    r = _lost_record(t, trial_lib.WORKER_LOST, f"the worker died running it on "
                                     f"each of {m.retries + 1} tries: {e}", started)
                except Exception as e:  # noqa: BLE001  (recorded; the other trials go on)
                    r = _lost_record(t, trial_lib.INTERNAL, f"{type(e).__name__}: {e}", started)
                records[t.name] = r
                progress.record(r)
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    # Folders of attempts whose worker died are not the trial's output.
    for t in m.trials:
        for folder in trial_lib.partial_folders(t.out):
            shutil.rmtree(folder, ignore_errors=True)

    ordered = [records[t.name] for t in m.trials]
    failed = sum(r["status"] != "done" for r in ordered)
    batch = {"manifest": m.path, "out": m.out, "wall_time_s": time.perf_counter() - started,
             "trials_total": len(ordered), "trials_done": len(ordered) - failed,
             "trials_failed": failed, "trials": ordered}
    write_tables(m.out, batch)
    png = write_overview(m.out, ordered)
    progress.say(f"{len(ordered) - failed} done, {failed} failed in {batch['wall_time_s']:.1f} s; "
                 f"{os.path.join(m.out, 'batch.csv')}" + (f", {png}" if png else ""))
    return (EXIT_FAILED if failed else EXIT_DONE), batch


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # exit 2 with the command's message format
        self.print_usage(sys.stderr)
        print(f"motid batch: error: {message}", file=sys.stderr)
        sys.exit(EXIT_BAD_MANIFEST)


def main(argv=None):
    parser = _Parser(prog="motid batch", description=__doc__.split("\n\n")[0],
                     formatter_class=argparse.RawDescriptionHelpFormatter,
                     epilog="Exit status: 0 every trial done, 1 some trial failed, 2 a bad "
                     "manifest. See docs/batch.md.")
    parser.add_argument("manifest", help="the batch manifest (YAML)")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="a running Dask scheduler: its address (tcp://host:8786) or the "
                        "file of `dask scheduler --scheduler-file` (default: a local cluster)")
    parser.add_argument("--workers", type=int, metavar="N",
                        help="worker processes of the local cluster (default: one per core)")
    parser.add_argument("--out", metavar="DIR", help="the output folder (default: the manifest's "
                        "'out', relative to the manifest)")
    parser.add_argument("--force", action="store_true",
                        help="run every trial again, also those complete from an earlier run")
    args = parser.parse_args(argv)
    if args.workers is not None and args.workers < 1:
        parser.error(f"--workers: expected a positive integer, got {args.workers}")
    if args.workers is not None and args.scheduler:
        parser.error("--workers sizes the local cluster; with --scheduler start the workers "
                     "with `dask worker`")
    try:
        import distributed  # noqa: F401
    except ImportError as e:
        print(f"motid batch: error: the batch runs on Dask distributed, which {sys.executable} "
              f"cannot import ({e}; Debian: python3-distributed)", file=sys.stderr)
        return EXIT_FAILED
    try:
        code, _ = run_batch(args.manifest, scheduler=args.scheduler, workers=args.workers,
                            out=args.out, force=args.force)
    except ManifestError as e:
        print(f"motid batch: error: {e}", file=sys.stderr)
        return EXIT_BAD_MANIFEST
    except OSError as e:  # the batch's folder or tables cannot be written
        print(f"motid batch: error: {e}", file=sys.stderr)
        return EXIT_FAILED
    except KeyboardInterrupt:
        print("motid batch: interrupted; the complete trials are kept and a rerun skips them",
              file=sys.stderr)
        return 130
    return code


if __name__ == "__main__":
    sys.exit(main())
