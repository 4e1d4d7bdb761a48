"""Scaling of the batch runner (docs/batch.md): wall time of 8 trials on a local cluster of 1 and
of 2 worker processes, and the per-trial overhead of the batch machinery over calling the
pipelines directly in one process.

    PYTHONPATH=build/python python3 python/benchmarks/batch_scaling.py [MANIFEST] [--repeat N]

MANIFEST defaults to data/examples/batch_calibrate_synthetic.yaml when the package has
motid.calibrate, else to 8 `optimize` trials of data/examples/batch_reach.yaml on a 1 ms grid.
The cluster's start is timed apart; every batch runs with --force so that each trial is computed.
"""
import argparse
import json
import logging
import os
import sys
import tempfile
import time
from pathlib import Path

from distributed import LocalCluster

import motid
from motid._batch_manifest import load_manifest
from motid._batch_trial import available_pipelines
from motid.batch import run_batch

SOURCE = Path(__file__).resolve().parents[2]


def default_manifest(folder):
    if "calibrate" in available_pipelines():
        return SOURCE / "data" / "examples" / "batch_calibrate_synthetic.yaml"
    goals = [(0.5, 0.6), (-0.5, 0.6), (0.8, -0.3), (0.2, 0.9), (-0.7, -0.7), (1.0, 0.0),
             (0.3, 0.3), (-0.2, -0.9)]
    path = Path(folder) / "scaling.yaml"
    path.write_text(json.dumps({
        "out": "out",
        "defaults": {"subcommand": "optimize",
                     "template": str(SOURCE / "data" / "examples" / "batch_reach.yaml"),
                     "substitutions": {"model": "serial3", "grid_step": 0.001, "tau_limit": 5.0}},
        "trials": [{"name": f"reach_{i}", "substitutions": {"q1": a, "q2": b}}
                   for i, (a, b) in enumerate(goals)]}))
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("manifest", nargs="?")
    parser.add_argument("--repeat", type=int, default=1,
                        help="runs of the direct loop and of each batch; the best is reported")
    args = parser.parse_args()
    logging.getLogger("motid").setLevel(logging.WARNING)
    with tempfile.TemporaryDirectory(prefix="motid-batch-scaling-") as folder:
        manifest = Path(args.manifest) if args.manifest else default_manifest(folder)
        out = Path(folder) / "out"
        m = load_manifest(manifest, out=str(out))
        n = len(m.trials)

        # Direct calls, one after the other in this process (after one call to load the code).
        getattr(motid, m.trials[0].subcommand)(m.trials[0].config)
        direct = None
        for _ in range(args.repeat):
            started = time.perf_counter()
            for t in m.trials:
                getattr(motid, t.subcommand)(t.config)
            wall = time.perf_counter() - started
            direct = wall if direct is None else min(direct, wall)

        results = {}
        for workers in (1, 2):
            started = time.perf_counter()
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=logging.ERROR)
            startup = time.perf_counter() - started
            best = None
            try:
                for _ in range(args.repeat):
                    started = time.perf_counter()
                    code, batch = run_batch(str(manifest), scheduler=cluster.scheduler_address,
                                            out=str(out), force=True, stream=None)
                    wall = time.perf_counter() - started
                    if code != 0:
                        failed = [r for r in batch["trials"] if r["status"] != "done"]
                        sys.exit(f"batch_scaling: {len(failed)} trials failed: "
                                 f"{failed[0]['message']}")
                    if best is None or wall < best[0]:
                        best = (wall, sum(r["pipeline_time_s"] for r in batch["trials"]))
            finally:
                cluster.close()
            results[workers] = (startup, *best)

        print(f"{n} {m.trials[0].subcommand} trials ({manifest.name}), {os.cpu_count()} cores, "
              f"load average {os.getloadavg()[0]:.1f} at the end")
        print(f"direct calls, one process:   {direct:7.2f} s  ({direct / n:.3f} s per trial)")
        for workers, (startup, wall, trial_sum) in results.items():
            print(f"batch, {workers} worker process(es): {wall:7.2f} s  (cluster start "
                  f"{startup:.2f} s; pipelines {trial_sum:.2f} s in the workers)")
        t1, t2 = results[1][1], results[2][1]
        print(f"speed-up 2 vs 1 workers:     {t1 / t2:7.2f} x")
        print(f"overhead per trial, 1 worker over direct: {(t1 - direct) / n:.3f} s; outside "
              f"the pipelines (batch wall time - their time in the worker): "
              f"{(t1 - results[1][2]) / n:.3f} s")


if __name__ == "__main__":
    main()
