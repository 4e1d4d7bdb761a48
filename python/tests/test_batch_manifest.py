"""The batch manifest and one trial in this process (no cluster): validation messages naming the
manifest line, trial and key; templates; the dispatch to motid.<subcommand>; atomic outputs, the
done marker, reruns and --force."""
import json
import os
import types
from pathlib import Path

import numpy as np
import pytest

import motid
from motid import _batch_trial as trial_lib
from motid._batch_manifest import ManifestError, load_manifest

SOURCE = Path(os.environ.get("MOTID_SOURCE_DIR", Path(__file__).resolve().parents[2]))
TEMPLATE = SOURCE / "data" / "examples" / "batch_reach.yaml"
REACH = {"model": "serial3", "grid_step": 0.01, "tau_limit": 5.0}


def write_manifest(tmp_path, text):
    path = tmp_path / "manifest.yaml"
    path.write_text(text)
    return path


def manifest_of(tmp_path, trials, defaults=None):
    defaults = defaults or {"subcommand": "optimize", "template": str(TEMPLATE),
                            "substitutions": REACH}
    return write_manifest(tmp_path, json.dumps({"out": "out", "defaults": defaults,
                                                "trials": trials}))


def test_template_is_rendered_with_defaults_and_trial_values(tmp_path):
    m = load_manifest(manifest_of(tmp_path, [
        {"name": "a", "substitutions": {"q1": 0.5, "q2": 0.25}},
        {"name": "b", "out": "sub/b", "substitutions": {"q1": -1, "q2": 2, "model": "serial5"}}]))
    assert m.out == str(tmp_path / "out") and m.retries == 2
    a, b = m.trials
    assert a.subcommand == "optimize" and a.source == str(TEMPLATE)
    assert a.config["model"] == "serial3" and b.config["model"] == "serial5"
    targets = {t["name"]: t.get("target") for t in a.config["terms"]}
    assert targets["goal1"] == 0.5 and targets["goal2"] == 0.25
    assert b.out == str(tmp_path / "out" / "sub" / "b")
    assert a.fingerprint != b.fingerprint and "${q1}" not in a.config_text
    # The same manifest gives the same fingerprints; --out replaces the manifest's folder.
    again = load_manifest(tmp_path / "manifest.yaml", out=str(tmp_path / "elsewhere"))
    assert [t.fingerprint for t in again.trials] == [a.fingerprint, b.fingerprint]
    assert again.trials[0].out == str(tmp_path / "elsewhere" / "a")


def test_config_file_trial_and_project_root(tmp_path):
    config = tmp_path / "configs" / "c.yaml"
    config.parent.mkdir()
    config.write_text("model: serial3\n")
    template = tmp_path / "configs" / "t.yaml"
    template.write_text("project_root: ../data\nmodel: ${model}\n")
    m = load_manifest(write_manifest(tmp_path, """out: o
trials:
  - {name: file, subcommand: optimize, config: configs/c.yaml}
  - {name: tpl, subcommand: calibrate, template: configs/t.yaml, substitutions: {model: m.urdf}}
"""))
    assert m.trials[0].config == str(config)
    # A template's project_root is taken relative to the template, as the command takes it
    # relative to the config file.
    assert m.trials[1].config == {"project_root": str(tmp_path / "data"), "model": "m.urdf"}
    # Editing the config file changes the work, so a rerun does not take the old output.
    before = m.trials[0].fingerprint
    config.write_text("model: serial5\n")
    assert load_manifest(tmp_path / "manifest.yaml").trials[0].fingerprint != before


@pytest.mark.parametrize("text, message", [
    ("trials: []\nout: o\n", ":1: trials: expected a non-empty list of trials"),
    ("out: o\ntrails: []\n", ":2: unknown key 'trails' (expected one of: out, retries, defaults, "
                             "trials)"),
    ("trials:\n  - {subcommand: optimize}\n", "out: expected the output folder"),
    ("out: o\ntrials:\n  - {subcommand: optimize, config: c.yaml}\n",
     ":3: trials[0]: 'name' is required"),
    ("out: o\ntrials:\n  - {name: a, subcommand: optimise, config: c.yaml}\n",
     ":3: trial 1 'a': subcommand: expected one of calibrate, identify, excite, optimize, "
     "dynamics, got 'optimise'"),
    ("out: o\ntrials:\n  - name: a\n    subcommand: optimize\n    confg: c.yaml\n",
     ":5: trial 1 'a': unknown key 'confg'"),
    ("out: o\ntrials:\n  - {name: a, subcommand: optimize}\n",
     ":3: trial 1 'a': needs 'config' (a config file) or 'template'"),
    ("out: o\ntrials:\n  - {name: a, subcommand: optimize, config: missing.yaml}\n",
     "missing.yaml: no such file"),
    ("out: o\ndefaults: {subcommand: optimize, config: c.yaml}\ntrials:\n  - {name: a}\n"
     "  - {name: a}\n", ":5: trial 2 'a': name: 'a' is also trial 1"),
    ("out: o\ntrials:\n  - {name: a, subcommand: optimize, config: c.yaml, out: ../x}\n",
     "trial 1 'a': out: expected a folder name inside the batch's output folder"),
    ("out: o\nretries: -1\ntrials: [{name: a, subcommand: optimize, config: c.yaml}]\n",
     ":2: retries: expected an integer in [0, 100], got -1"),
    ("out: o\nout: p\ntrials: []\n", ":2: duplicate key 'out' (first on line 1)"),
    ("out: o\ntrials: [{name: a, subcommand: optimize, config: c.yaml, substitutions: {x: 1}}]\n",
     "substitutions apply to a 'template', not to a 'config' file"),
    ("out: o\ntrials:\n  - [a, b\n", "malformed YAML"),
])
def test_bad_manifests_name_line_trial_and_key(tmp_path, text, message):
    (tmp_path / "c.yaml").write_text("model: serial3\n")
    with pytest.raises(ManifestError) as e:
        load_manifest(write_manifest(tmp_path, text))
    assert str(e.value).startswith(str(tmp_path / "manifest.yaml"))
    assert message in str(e.value)


def test_template_errors(tmp_path):
    # A placeholder without a value, a substitution the template does not use, bad YAML after
    # substitution.
    cases = [({"q1": 1}, "uses ${q2} but the substitutions have no 'q2'"),
             ({"q1": 1, "q2": 2, "q3": 3}, "substitutions: 'q3' is not used by the template"),
             ({"q1": "[1, 2", "q2": 2}, "(after substitution): malformed YAML")]
    for subs, message in cases:
        with pytest.raises(ManifestError) as e:
            load_manifest(manifest_of(tmp_path, [{"name": "t1", "substitutions": subs}]))
        assert "trial 1 't1'" in str(e.value) and message in str(e.value), str(e.value)


def test_a_subcommand_the_module_lacks(tmp_path):
    (tmp_path / "c.yaml").write_text("model: serial3\n")
    path = write_manifest(tmp_path, "out: o\ntrials:\n"
                                    "  - {name: walk, subcommand: dynamics, config: c.yaml}\n")
    with pytest.raises(ManifestError) as e:
        load_manifest(path, available=["optimize"])
    assert ":3: trial 1 'walk': subcommand 'dynamics': the installed motid module has no " \
           "motid.dynamics (it has: optimize)" in str(e.value)
    # The dispatch of a worker whose module lacks it says the same, naming the module.
    fake = types.SimpleNamespace(__file__="/site/motid/__init__.py", optimize=motid.optimize)
    assert trial_lib.pipeline("optimize", fake) is motid.optimize
    assert trial_lib.available_pipelines(fake) == ["optimize"]
    with pytest.raises(trial_lib.PipelineUnavailable) as e:
        trial_lib.pipeline("calibrate", fake)
    assert str(e.value).startswith("/site/motid/__init__.py: the installed motid module has no "
                                   "motid.calibrate (it has: optimize)")
    # The pipelines of this build are found by name.
    for name in trial_lib.available_pipelines():
        assert trial_lib.pipeline(name) is getattr(motid, name)
    assert "optimize" in trial_lib.available_pipelines()


def reach_trial(tmp_path, name="t", **subs):
    values = {"q1": 0.5, "q2": 0.6, **subs}
    return load_manifest(manifest_of(tmp_path, [{"name": name, "substitutions": values}])).trials[0]


def test_trial_outputs_marker_rerun_and_force(tmp_path):
    t = reach_trial(tmp_path)
    r = trial_lib.run_trial(t)
    assert r["status"] == "done" and not r["reused"] and r["exit_code"] == 0
    direct = motid.optimize(t.config)
    assert r["summary"]["cost"] == pytest.approx(direct.summary["cost"], rel=1e-12)
    files = sorted(os.listdir(t.out))
    assert files == [".motid-done.json", "arrays.npz", "config.yaml", "log.txt", "summary.json"]
    assert json.loads(Path(t.out, "summary.json").read_text()) == json.loads(
        json.dumps(r["summary"]))
    with np.load(Path(t.out, "arrays.npz")) as arrays:
        np.testing.assert_array_equal(arrays["q"], direct.q)
    assert "optimize:" in Path(t.out, "log.txt").read_text()  # the pipeline's progress lines
    assert not trial_lib.partial_folders(t.out)

    again = trial_lib.run_trial(t)
    assert again["reused"] and again["summary"] == r["summary"]
    forced = trial_lib.run_trial(t, force=True)
    assert forced["status"] == "done" and not forced["reused"]
    # Other substitutions are other work: the old output is not taken for it.
    changed = reach_trial(tmp_path, q1=0.3)
    assert changed.out == t.out and not trial_lib.run_trial(changed)["reused"]
    # Without the marker (a folder written by something else) the trial runs again.
    os.remove(Path(t.out, ".motid-done.json"))
    assert not trial_lib.run_trial(changed)["reused"]


def test_failed_trial_leaves_no_output(tmp_path):
    bad = reach_trial(tmp_path, model="serial1")  # has no joint2
    r = trial_lib.run_trial(bad)
    assert r["status"] == "failed" and r["error_class"] == "bad_input" and r["exit_code"] == 2
    assert "terms[1]: no moving joint 'joint2' in model serial1" in r["message"]
    assert not os.path.exists(bad.out) and not trial_lib.partial_folders(bad.out)


def test_interrupted_trial_keeps_the_previous_output(tmp_path, monkeypatch):
    t = reach_trial(tmp_path)
    done = trial_lib.run_trial(t)
    before = Path(t.out, "summary.json").read_text()

    def broken_savez(*args, **kwargs):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(trial_lib.np, "savez", broken_savez)
    # Not a motid error: it propagates (Dask retries it) and nothing half-written is left.
    with pytest.raises(OSError):
        trial_lib.run_trial(t, force=True)
    assert not trial_lib.partial_folders(t.out)
    assert Path(t.out, "summary.json").read_text() == before
    assert trial_lib.read_done(t.out, t.fingerprint)["summary"] == json.loads(
        json.dumps(done["summary"]))
