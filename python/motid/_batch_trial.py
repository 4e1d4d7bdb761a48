"""One trial of a batch, as a Dask worker runs it: the pipeline called through the Python package,
its outputs written into a temporary folder next to the trial's and renamed into place when
complete, with a done marker that lets a rerun skip it.

A trial's folder holds summary.json (the pipeline's summary), arrays.npz (its arrays), log.txt (its
progress messages), config.yaml (a rendered template) and .motid-done.json (the marker, written
last, before the rename). A folder without the marker, or whose marker has another fingerprint, is
not complete."""
import json
import logging
import os
import shutil
import socket
import time
import uuid

import numpy as np

DONE_MARKER = ".motid-done.json"
PARTIAL_PREFIX = ".partial-"
RUNNING_FILE = "running.json"  # in a partial folder: which process runs the trial

# Exit classes of a failed trial, with the exit code the motid command gives the same failure.
BAD_INPUT = "bad_input"                # ValueError: the command exits 2
COMPUTATION_FAILED = "computation_failed"  # RuntimeError: the command exits 1
UNAVAILABLE = "unavailable"            # the worker's motid has no such pipeline: exit 2
WORKER_LOST = "worker_lost"            # the worker died on every retry (client side): exit 1
INTERNAL = "internal"                  # any other exception after Dask's retries: exit 1
EXIT_CODES = {BAD_INPUT: 2, COMPUTATION_FAILED: 1, UNAVAILABLE: 2, WORKER_LOST: 1, INTERNAL: 1}


class PipelineUnavailable(ValueError):
    """The motid module in this process has no pipeline of that name."""


def available_pipelines(module=None):
    """The subcommands this process's motid module can run (its motid.<name> functions)."""
    from ._batch_manifest import SUBCOMMANDS
    if module is None:
        import motid as module
    return [name for name in SUBCOMMANDS if callable(getattr(module, name, None))]


def pipeline(name, module=None):
    """motid.<name>, or PipelineUnavailable naming the module and what it has."""
    from ._batch_manifest import available_message
    if module is None:
        import motid as module
    function = getattr(module, name, None)
    if not callable(function):
        where = getattr(module, "__file__", None) or getattr(module, "__name__", "motid")
        raise PipelineUnavailable(f"{where}: " +
                                  available_message(name, available_pipelines(module)))
    return function


def partial_folders(out):
    """Leftover temporary folders of the trial whose folder is `out` (e.g. of a killed worker)."""
    parent, base = os.path.split(out)
    prefix = f"{PARTIAL_PREFIX}{base}."
    try:
        return [os.path.join(parent, n) for n in os.listdir(parent) if n.startswith(prefix)]
    except FileNotFoundError:
        return []


def read_done(out, fingerprint):
    """The marker of a complete output of the same work in `out`, or None."""
    try:
        with open(os.path.join(out, DONE_MARKER), encoding="utf-8") as f:
            marker = json.load(f)
        if marker.get("fingerprint") != fingerprint:
            return None
        with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
            marker["summary"] = json.load(f)
        return marker
    except (OSError, ValueError):
        return None


def _json_default(value):
    if hasattr(value, "tolist"):
        return value.tolist()
    return str(value)


def _write_json(path, value):
    with open(path, "w", encoding="utf-8") as f:
        json.dump(value, f, indent=1, default=_json_default)
        f.write("\n")


def _replace_folder(partial, out):
    """Renames the complete `partial` folder to `out`; an older `out` is moved aside first (a
    rename, so `out` is never a mix of two runs) and removed after."""
    old = None
    if os.path.lexists(out):
        parent, base = os.path.split(out)
        old = f"{parent}/{PARTIAL_PREFIX}{base}.old-{uuid.uuid4().hex}"
        os.rename(out, old)
    os.rename(partial, out)
    if old:
        shutil.rmtree(old, ignore_errors=True)


class _TrialLog(logging.Handler):
    """The pipeline's progress messages (logger "motid") into the trial's log.txt."""

    def __init__(self, path):
        super().__init__(logging.INFO)
        self.file = open(path, "w", encoding="utf-8")

    def emit(self, record):
        self.file.write(self.format(record) + "\n")
        self.file.flush()

    def close(self):
        self.file.close()
        super().close()


def _record(trial, status, started, **fields):
    record = {"trial": trial.name, "subcommand": trial.subcommand, "status": status,
              "wall_time_s": time.perf_counter() - started, "source": trial.source,
              "out": trial.out,
              "worker": f"{socket.gethostname()}:{os.getpid()}", "reused": False,
              "error_class": "", "exit_code": 0, "message": "", "summary": {}}
    record.update(fields)
    return record


def _failure(trial, started, error_class, message):
    return _record(trial, "failed", started, error_class=error_class,
                   exit_code=EXIT_CODES[error_class], message=message)


def reused_record(trial, marker):
    """The record of a trial complete from an earlier run (its marker from read_done)."""
    return _record(trial, "done", time.perf_counter(), reused=True, summary=marker["summary"],
                   wall_time_s=marker.get("wall_time_s", 0.0))


def run_trial(trial, force=False):
    """Runs one trial in this process and returns its record (trial, status, wall time, summary,
    error class and message). motid's errors (ValueError for bad input, RuntimeError for a failed
    computation) are recorded as the trial's failure; any other exception propagates, so that
    Dask retries the trial."""
    started = time.perf_counter()
    if not force:
        done = read_done(trial.out, trial.fingerprint)
        if done is not None:
            return reused_record(trial, done)
    try:
        function = pipeline(trial.subcommand)
    except PipelineUnavailable as e:
        return _failure(trial, started, UNAVAILABLE, str(e))

    os.makedirs(os.path.dirname(trial.out), exist_ok=True)
    partial = f"{os.path.dirname(trial.out)}/{PARTIAL_PREFIX}{os.path.basename(trial.out)}." \
              f"{uuid.uuid4().hex}"
    os.mkdir(partial)
    _write_json(os.path.join(partial, RUNNING_FILE),
                {"host": socket.gethostname(), "pid": os.getpid()})
    logger = logging.getLogger("motid")
    handler = _TrialLog(os.path.join(partial, "log.txt"))
    logger.addHandler(handler)
    previous_level = logger.level
    if logger.getEffectiveLevel() > logging.INFO:
        logger.setLevel(logging.INFO)
    try:
        if trial.config_text:
            with open(os.path.join(partial, "config.yaml"), "w", encoding="utf-8") as f:
                f.write(trial.config_text)
        call_started = time.perf_counter()
        try:
            result = function(trial.config)
        except (ValueError, RuntimeError) as e:
            error_class = BAD_INPUT if isinstance(e, ValueError) else COMPUTATION_FAILED
            shutil.rmtree(partial, ignore_errors=True)
            return _failure(trial, started, error_class, str(e))
        call_time = time.perf_counter() - call_started
        summary = dict(result.summary)
        _write_json(os.path.join(partial, "summary.json"), summary)
        arrays = {k: np.asarray(v) for k, v in getattr(result, "arrays", {}).items()}
        if arrays:
            np.savez(os.path.join(partial, "arrays.npz"), **arrays)
        os.remove(os.path.join(partial, RUNNING_FILE))
        wall = time.perf_counter() - started
        _write_json(os.path.join(partial, DONE_MARKER),
                    {"fingerprint": trial.fingerprint, "trial": trial.name,
                     "subcommand": trial.subcommand, "wall_time_s": wall,
                     "pipeline_time_s": call_time, "source": trial.source})
        _replace_folder(partial, trial.out)
        return _record(trial, "done", started, summary=summary, pipeline_time_s=call_time)
    except BaseException:
        shutil.rmtree(partial, ignore_errors=True)
        raise
    finally:
        logger.removeHandler(handler)
        logger.setLevel(previous_level)
        handler.close()
