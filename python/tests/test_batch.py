"""The batch runner on a local Dask cluster of 2 worker processes: 8 trials (reaching motions;
or calibrations of synthesised mocap and identifications of simulated robot logs), one with a
bad input, one worker killed while it runs a trial: 7 done (the killed one again, on a worker
that lives), 1 failed with the pipeline's message, the table complete; `motid batch` on the
bundled example, its rerun, its exit codes."""
import csv
import json
import math
import logging
import os
import signal
import subprocess
import threading
import time
from pathlib import Path

import pytest

pytestmark = pytest.mark.filterwarnings("ignore:make_current is deprecated:DeprecationWarning")
distributed = pytest.importorskip("distributed", reason="needs Dask distributed "
                                  "(python3-distributed)")

import motid  # noqa: E402
from motid import _batch_trial as trial_lib  # noqa: E402
from motid.batch import run_batch  # noqa: E402

SOURCE = Path(os.environ.get("MOTID_SOURCE_DIR", Path(__file__).resolve().parents[2]))
TEMPLATE = SOURCE / "data" / "examples" / "batch_reach.yaml"
EXAMPLE = SOURCE / "data" / "examples" / "batch_synthetic.yaml"
EXE = os.environ.get("MOTID_EXE")
GOALS = [(0.5, 0.6), (-0.5, 0.6), (0.8, -0.3), (0.2, 0.9), (-0.7, -0.7), (1.0, 0.0), (0.3, 0.3)]


def manifest(tmp_path, grid_step):
    """7 reaching trials and one whose model lacks a joint the template names."""
    trials = [{"name": f"reach_{i}", "substitutions": {"q1": q1, "q2": q2}}
              for i, (q1, q2) in enumerate(GOALS)]
    trials.insert(3, {"name": "bad_model", "substitutions": {"model": "serial1", "q1": 0, "q2": 0}})
    path = tmp_path / "manifest.yaml"
    path.write_text(json.dumps({
        "out": "out", "retries": 2,
        "defaults": {"subcommand": "optimize", "template": str(TEMPLATE),
                     "substitutions": {"model": "serial3", "grid_step": grid_step,
                                       "tau_limit": 5.0}},
        "trials": trials}))
    return path


@pytest.fixture(scope="module")
def cluster():
    c = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                 dashboard_address=None, silence_logs=logging.ERROR)
    yield c
    c.close()


def worker_pids(address):
    with distributed.Client(address) as client:
        return set(client.run(os.getpid).values())


def running_trial(out):
    """(trial folder name, pid) of a trial being written now, or None."""
    for name in os.listdir(out) if os.path.isdir(out) else ():
        if name.startswith(trial_lib.PARTIAL_PREFIX):
            try:
                pid = json.loads((out / name / trial_lib.RUNNING_FILE).read_text())["pid"]
            except (OSError, ValueError):
                continue
            return name[len(trial_lib.PARTIAL_PREFIX):].rsplit(".", 1)[0], pid
    return None


def run_and_kill_a_worker(path, address, spare="bad_model"):
    """Runs the batch of `path` on the cluster at `address` and kills (SIGKILL) the worker
    process of the first trial but `spare` seen running; returns (exit status, batch,
    (killed trial, killed pid))."""
    out = path.parent / "out"
    pids = worker_pids(address)
    assert len(pids) == 2
    outcome = {}
    runner = threading.Thread(target=lambda: outcome.update(
        result=run_batch(str(path), scheduler=address, stream=None)))
    runner.start()
    killed = None
    deadline = time.monotonic() + 300
    while killed is None and runner.is_alive() and time.monotonic() < deadline:
        running = running_trial(out)
        if running and running[1] in pids and running[0] != spare:
            os.kill(running[1], signal.SIGKILL)
            killed = running
        time.sleep(0.01)
    runner.join(300)
    assert killed is not None, "no trial was seen running"
    return (*outcome["result"], killed)


def test_eight_trials_one_bad_one_worker_killed(cluster, tmp_path):
    path = manifest(tmp_path, grid_step=0.0005)  # trials of about a second
    out = tmp_path / "out"
    code, batch, killed = run_and_kill_a_worker(path, cluster.scheduler_address)

    assert code == 1  # one trial failed
    records = {r["trial"]: r for r in batch["trials"]}
    assert list(records) == [t["name"] for t in json.loads(path.read_text())["trials"]]
    assert batch["trials_done"] == 7 and batch["trials_failed"] == 1
    bad = records.pop("bad_model")
    assert bad["status"] == "failed" and bad["error_class"] == "bad_input" and bad["exit_code"] == 2
    assert "no moving joint 'joint2' in model serial1" in bad["message"]
    assert not (out / "bad_model").exists()
    for name, r in records.items():
        assert r["status"] == "done", r
        assert Path(r["out"], trial_lib.DONE_MARKER).is_file()
        # A complete optimize summary (its numbers equal a direct call: test_results_equal_a_direct_call).
        summary = json.loads(Path(r["out"], "summary.json").read_text())
        assert summary["iterations"] > 0 and math.isfinite(summary["cost"]), (name, summary)
    # The killed worker's trial was run again, by a worker process that did not die.
    assert not records[killed[0]]["worker"].endswith(f":{killed[1]}")
    assert not list(out.glob(f"{trial_lib.PARTIAL_PREFIX}*"))
    # The table: a row per trial with the summary's scalar keys.
    with open(out / "batch.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert [r["trial"] for r in rows] == [t["name"] for t in json.loads(path.read_text())["trials"]]
    for row in rows:
        assert row["status"] == ("failed" if row["trial"] == "bad_model" else "done")
        assert float(row["wall_time_s"]) > 0
        if row["status"] == "done":
            summary = json.loads(Path(row["out"], "summary.json").read_text())
            assert float(row["cost"]) == pytest.approx(summary["cost"], rel=1e-8)
            assert int(row["iterations"]) == summary["iterations"]
    assert (out / "batch.png").stat().st_size > 1000
    assert json.loads((out / "batch.json").read_text())["trials_failed"] == 1


def test_a_worker_dying_on_every_try_is_recorded(tmp_path):
    # No second try: the killed worker's trial is lost, recorded as such, and the rest go on.
    import dask
    with dask.config.set({"distributed.scheduler.allowed-failures": 0}):
        c = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                     dashboard_address=None, silence_logs=logging.ERROR)
    try:
        code, batch, killed = run_and_kill_a_worker(manifest(tmp_path, grid_step=0.0005),
                                                    c.scheduler_address)
    finally:
        c.close()
    assert code == 1
    records = {r["trial"]: r for r in batch["trials"]}
    lost = records[killed[0]]
    assert lost["status"] == "failed" and lost["error_class"] == "worker_lost"
    assert lost["exit_code"] == 1 and "the worker died" in lost["message"]
    assert not (tmp_path / "out" / killed[0]).exists()
    # Trials already queued on the dead worker are lost with it; the others ran to their end.
    expected = {"bad_model": ("failed", "bad_input")}
    for name, r in records.items():
        if r["error_class"] != "worker_lost":
            assert (r["status"], r["error_class"]) == expected.get(name, ("done", "")), r
            assert (tmp_path / "out" / name).is_dir() == (r["status"] == "done")
    assert batch["trials_done"] >= 1 and len(records) == 8


def test_results_equal_a_direct_call(cluster, tmp_path):
    path = manifest(tmp_path, grid_step=0.01)
    # The scheduler named by its file, as `dask scheduler --scheduler-file` writes it.
    scheduler_file = tmp_path / "scheduler.json"
    scheduler_file.write_text(json.dumps({"address": cluster.scheduler_address}))
    code, batch = run_batch(str(path), scheduler=str(scheduler_file), stream=None)
    assert code == 1
    trial = next(t for t in batch["trials"] if t["trial"] == "reach_2")
    config = next(t.config for t in motid._batch_manifest.load_manifest(str(path)).trials
                  if t.name == "reach_2")
    direct = motid.optimize(config).summary
    assert trial["summary"]["iterations"] == direct["iterations"]
    assert trial["summary"]["cost"] == pytest.approx(direct["cost"], rel=1e-12)


@pytest.mark.skipif(not EXE, reason="MOTID_EXE not set (built without the motid command)")
def test_motid_batch_runs_the_bundled_example(tmp_path):
    out = tmp_path / "example"
    run = subprocess.run([EXE, "batch", str(EXAMPLE), "--workers", "2", "--out", str(out)],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 0, run.stderr
    assert "8 done, 0 failed" in run.stderr and "left 0]" in run.stderr
    with open(out / "batch.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 8 and all(r["status"] == "done" and r["reused"] == "false" for r in rows)
    assert (out / "batch.png").is_file()
    # A rerun takes the complete outputs without a cluster; --force runs them again.
    again = subprocess.run([EXE, "batch", str(EXAMPLE), "--out", str(out)],
                           capture_output=True, text=True, timeout=600)
    assert again.returncode == 0, again.stderr
    assert again.stderr.count("complete from an earlier run") == 8
    assert "trials to run" not in again.stderr
    # Exit 2 for a bad manifest, with the message naming it; for bad arguments too.
    bad = tmp_path / "bad.yaml"
    bad.write_text("out: o\ntrials:\n  - {name: a, subcommand: optimise, config: x.yaml}\n")
    run = subprocess.run([EXE, "batch", str(bad)], capture_output=True, text=True, timeout=600)
    assert run.returncode == 2
    assert f"{bad}:3: trial 1 'a': subcommand: expected one of" in run.stderr
    run = subprocess.run([EXE, "batch", str(bad), "--workers", "0"], capture_output=True,
                         text=True, timeout=600)
    assert run.returncode == 2 and "--workers" in run.stderr
    # An output folder that cannot be made is bad input too, before anything runs.
    (tmp_path / "file").write_text("")
    run = subprocess.run([EXE, "batch", str(EXAMPLE), "--out", str(tmp_path / "file" / "x")],
                         capture_output=True, text=True, timeout=600)
    assert run.returncode == 2
    assert f"{tmp_path / 'file' / 'x'}: cannot create the batch's folder" in run.stderr


def simulated_identify_run(folder, seed, samples=1200, noise=0.01):
    """A logged run of data/models/arm6.urdf with viscous (0.5) and Coulomb (0.3) friction,
    simulated by inverse dynamics with torque noise: folder/run.csv (time, q:, qd:, tau:) and
    folder/identify.yaml."""
    import numpy as np
    urdf = SOURCE / "data" / "models" / "arm6.urdf"
    model = motid.load(urdf)
    data = model.create_data()
    names = [f"joint{j}" for j in range(1, model.nv + 1)]
    rng = np.random.default_rng(seed)
    t = 0.01 * np.arange(samples)
    q, qd, qdd = (np.zeros((samples, model.nv)) for _ in range(3))
    for j in range(model.nv):
        for harmonic in (1, 2, 3):
            w = 0.7 * harmonic + 0.2 * j + 0.1 * rng.uniform()
            a, phase = 0.8 / harmonic, rng.uniform(0, 2 * np.pi)
            q[:, j] += a * np.sin(w * t + phase)
            qd[:, j] += a * w * np.cos(w * t + phase)
            qdd[:, j] -= a * w * w * np.sin(w * t + phase)
    tau = np.array([motid.inverse_dynamics(model, data, q[k], qd[k], qdd[k])
                    for k in range(samples)])
    tau += 0.5 * qd + 0.3 * np.tanh(qd / 0.01) + rng.normal(0.0, noise, tau.shape)
    header = ",".join(["time"] + [f"{p}:{n}" for p in ("q", "qd", "tau") for n in names])
    folder.mkdir(parents=True, exist_ok=True)
    np.savetxt(folder / "run.csv", np.column_stack([t, q, qd, tau]), delimiter=",",
               header=header, comments="", fmt="%.17g")
    (folder / "identify.yaml").write_text(
        f"model: {urdf}\ndata: {{layout: csv, file: run.csv}}\n"
        "parameters: {friction: [viscous, coulomb], coulomb_velocity: 0.01}\n"
        "method: ols\nvalidation_fraction: 0.2\n")
    return folder / "identify.yaml"


@pytest.mark.skipif(not {"calibrate", "identify"} <= set(trial_lib.available_pipelines()),
                    reason="this build of the package has no motid.calibrate / motid.identify")
def test_calibrate_and_identify_trials(cluster, tmp_path):
    """4 calibrations of the synthesised session of the bundled skeleton and 4 identifications of
    simulated robot logs, one of which has a NaN, with a worker killed during the run: 7 done,
    1 failed naming the file and row."""
    configs = [simulated_identify_run(tmp_path / f"arm_{seed}", seed) for seed in range(4)]
    run = (tmp_path / "arm_3" / "run.csv")
    lines = run.read_text().splitlines()
    fields = lines[8].split(",")
    lines[8] = ",".join(fields[:3] + ["nan"] + fields[4:])  # row 8: q of joint3
    run.write_text("\n".join(lines) + "\n")
    trials = [{"name": f"arm_{i}", "subcommand": "identify", "config": str(c)}
              for i, c in enumerate(configs)]
    trials += [{"name": f"walk_{n}", "subcommand": "calibrate",
                "template": str(SOURCE / "data" / "examples" / "batch_calibrate_template.yaml"),
                "substitutions": {"static_frames": 5, "motion_frames": n, "scale_sigma": 0.2,
                                  "offset_bound": 0.03}} for n in (5, 10, 15, 20)]
    path = tmp_path / "mixed.yaml"
    path.write_text(json.dumps({"out": "out", "trials": trials}))
    code, batch, killed = run_and_kill_a_worker(path, cluster.scheduler_address, spare="arm_3")
    assert code == 1
    records = {r["trial"]: r for r in batch["trials"]}
    assert not records[killed[0]]["worker"].endswith(f":{killed[1]}")
    bad = records.pop("arm_3")
    assert bad["status"] == "failed" and bad["error_class"] == "bad_input"
    assert "run.csv: data row 8" in bad["message"]
    assert "column 'q:joint3' is missing, NaN or infinite" in bad["message"]
    for name, r in records.items():
        assert r["status"] == "done", r
    for i in range(3):  # the simulated friction is found; the fit is at the noise level
        s = records[f"arm_{i}"]["summary"]
        assert s["relative_error"] < 0.01 and 1 < s["condition_number"] < 1e4
    for n in (5, 10, 15, 20):  # marker RMS at the 1 mm noise of the synthesised markers
        assert 0.0005 < records[f"walk_{n}"]["summary"]["mean_frame_rms_m"] < 0.003
    assert (tmp_path / "out" / "batch.png").is_file()
