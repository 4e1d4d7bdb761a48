"""The batch manifest (docs/batch.md): a YAML file listing trials, each a pipeline of the motid
command (its subcommand), its config (a file, or a template with per-trial substitutions) and its
output folder, with shared defaults at the top. `load_manifest` validates it and returns the trials
ready to run; every error names the manifest, the line, the trial and the key."""
import hashlib
import json
import os
import re
import string
from dataclasses import dataclass, field

import yaml

SUBCOMMANDS = ("calibrate", "identify", "excite", "optimize", "dynamics")
TOP_KEYS = ("out", "retries", "defaults", "trials")
TRIAL_KEYS = ("name", "subcommand", "config", "template", "substitutions", "out")
DEFAULT_KEYS = ("subcommand", "config", "template", "substitutions")
BUILTIN_SUBSTITUTIONS = ("trial", "manifest_dir")
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


class ManifestError(ValueError):
    """A manifest that cannot be run: the message names the file, line, trial and key."""


@dataclass
class Trial:
    """One trial, resolved: `config` is an absolute path (a config file) or a dict (a rendered
    template); `out` is the absolute output folder; `fingerprint` identifies the work (subcommand
    and config content) so that a rerun can tell a complete output of the same work."""
    name: str
    subcommand: str
    config: object
    out: str
    source: str  # the config file or template the trial's config comes from
    fingerprint: str = ""
    config_text: str = field(default="", repr=False)  # a rendered template, saved with the outputs


@dataclass
class Manifest:
    path: str
    out: str
    retries: int
    trials: list


class _Map(dict):
    """A mapping that remembers the line of each key (1-based) and its own."""
    line = 0
    key_lines = None


class _LineLoader(yaml.SafeLoader):
    pass


def _construct_map(loader, node):
    loader.flatten_mapping(node)
    result = _Map()
    result.line = node.start_mark.line + 1
    result.key_lines = {}
    for key_node, value_node in node.value:
        key = loader.construct_object(key_node, deep=True)
        if not isinstance(key, str):
            raise ManifestError(f"{key_node.start_mark.line + 1}: keys must be strings, "
                                f"got {key!r}")
        if key in result:
            raise ManifestError(f"{key_node.start_mark.line + 1}: duplicate key '{key}' (first on "
                                f"line {result.key_lines[key]})")
        result[key] = loader.construct_object(value_node, deep=True)
        result.key_lines[key] = key_node.start_mark.line + 1
    return result


_LineLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_map)


def _plain(value):
    """A _Map tree as plain dicts (for configs handed to the pipelines)."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


class _Where:
    """Builds messages 'manifest.yaml:LINE: trial N 'name': key: why'."""

    def __init__(self, path):
        self.path = path

    def error(self, line, what, why):
        where = f"{self.path}:{line}" if line else self.path
        return ManifestError(f"{where}: {what}: {why}" if what else f"{where}: {why}")


def _line_of(mapping, key):
    if isinstance(mapping, _Map):
        return mapping.key_lines.get(key, mapping.line)
    return 0


def _check_keys(where, mapping, allowed, what):
    for key in mapping:
        if key not in allowed:
            raise where.error(_line_of(mapping, key), what,
                              f"unknown key '{key}' (expected one of: {', '.join(allowed)})")


def _read(path, what):
    try:
        with open(path, encoding="utf-8") as f:
            return f.read()
    except OSError as e:
        raise ManifestError(f"{path}: cannot read {what}: {e.strerror}") from None


def _render(template_path, text, values, where, line, what):
    """Substitutes ${key} in the template text; values that are not strings go in as JSON, which
    YAML reads as the same value."""
    def as_text(value):
        return value if isinstance(value, str) else json.dumps(_plain(value))

    try:
        used = {m.group("named") or m.group("braced")
                for m in string.Template.pattern.finditer(text)
                if m.group("named") or m.group("braced")}
    except (ValueError, TypeError):
        used = set()
    missing = sorted(used - set(values))
    if missing:
        raise where.error(line, what, f"template {template_path} uses ${{{missing[0]}}} but the "
                          f"substitutions have no '{missing[0]}' (they have: "
                          f"{', '.join(sorted(values)) or 'none'})")
    try:
        return string.Template(text).substitute({k: as_text(v) for k, v in values.items()}), used
    except ValueError as e:
        raise where.error(line, what, f"template {template_path}: {e} (write $$ for a literal $)")


def _parse_config_text(text, source, where, line, what):
    try:
        config = yaml.load(text, Loader=_LineLoader)
    except ManifestError as e:
        raise where.error(line, what, f"{source}:{e}") from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        at = f":{mark.line + 1}" if mark is not None else ""
        raise where.error(line, what, f"{source}{at} (after substitution): malformed YAML: "
                          f"{getattr(e, 'problem', None) or e}") from None
    if config is None:
        config = {}
    if not isinstance(config, dict):
        raise where.error(line, what, f"{source} (after substitution): the top level must be a "
                          "mapping of keys to values")
    return _plain(config)


def _fingerprint(subcommand, config, config_text):
    h = hashlib.sha256()
    h.update(subcommand.encode())
    h.update(b"\0")
    h.update(config_text.encode() if config_text else json.dumps(config, sort_keys=True).encode())
    return h.hexdigest()


def _resolve_trial(where, index, entry, defaults, base, out_root, available):
    """One trial of the manifest: its keys checked, defaults merged, config resolved."""
    line = entry.line if isinstance(entry, _Map) else 0
    if not isinstance(entry, dict):
        raise where.error(0, f"trials[{index}]", "expected a mapping with name, subcommand and "
                          "config or template")
    name = entry.get("name")
    if not isinstance(name, str) or not _NAME.match(name):
        raise where.error(_line_of(entry, "name"), f"trials[{index}]",
                          "'name' is required: letters, digits, '_', '.' and '-', starting with a "
                          f"letter or digit (got {name!r})")
    what = f"trial {index + 1} '{name}'"
    _check_keys(where, entry, TRIAL_KEYS, what)

    def get(key):
        return entry[key] if key in entry else defaults.get(key)

    def line_of(key):
        return _line_of(entry, key) if key in entry else _line_of(defaults, key) or line

    subcommand = get("subcommand")
    if subcommand not in SUBCOMMANDS:
        raise where.error(line_of("subcommand"), what,
                          f"subcommand: expected one of {', '.join(SUBCOMMANDS)}, "
                          f"got {subcommand!r}")
    if available is not None and subcommand not in available:
        raise where.error(line_of("subcommand"), what, f"subcommand '{subcommand}': " +
                          available_message(subcommand, available))
    # A trial's own config or template replaces the default one of either kind.
    own = [k for k in ("config", "template") if k in entry]
    if len(own) == 2:
        raise where.error(line_of("template"), what, "give either 'config' or 'template', not both")
    kind = own[0] if own else next((k for k in ("config", "template") if k in defaults), None)
    if kind is None:
        raise where.error(line, what, "needs 'config' (a config file) or 'template' (a config "
                          "with ${...} substitutions), here or in defaults")
    source = get(kind) if own else defaults[kind]
    if not isinstance(source, str) or not source:
        raise where.error(line_of(kind), what, f"{kind}: expected the path of a YAML file")
    source = os.path.normpath(os.path.join(base, source))
    if not os.path.isfile(source):
        raise where.error(line_of(kind), what, f"{kind}: {source}: no such file")

    substitutions = {}
    for scope in (defaults, entry):
        subs = scope.get("substitutions", {})
        if not isinstance(subs, dict):
            raise where.error(_line_of(scope, "substitutions"), what,
                              "substitutions: expected a mapping of names to values")
        substitutions.update(subs)
    if kind == "config" and "substitutions" in entry:
        raise where.error(_line_of(entry, "substitutions"), what,
                          "substitutions apply to a 'template', not to a 'config' file")

    out = entry.get("out", name)
    if not isinstance(out, str) or not out or os.path.isabs(out) or ".." in out.split("/"):
        raise where.error(_line_of(entry, "out"), what, "out: expected a folder name inside the "
                          f"batch's output folder (got {out!r})")
    out = os.path.normpath(os.path.join(out_root, out))

    if kind == "config":
        text = _read(source, "config")
        return Trial(name, subcommand, source, out, source, _fingerprint(subcommand, None, text))
    values = {"trial": name, "manifest_dir": base, **substitutions}
    text, used = _render(source, _read(source, "template"), values, where, line_of("template"),
                         what)
    unused = sorted(set(entry.get("substitutions", {})) - used)
    if unused:
        raise where.error(_line_of(entry, "substitutions"), what, f"substitutions: '{unused[0]}' "
                          f"is not used by the template {source}")
    config = _parse_config_text(text, source, where, line_of("template"), what)
    # Paths in the config are taken from its project_root, which is relative to the template.
    if isinstance(config.get("project_root"), str):
        config["project_root"] = os.path.normpath(
            os.path.join(os.path.dirname(source), config["project_root"]))
    trial = Trial(name, subcommand, config, out, source, "", text)
    trial.fingerprint = _fingerprint(subcommand, config, "")
    return trial


def available_message(subcommand, available):
    return (f"the installed motid module has no motid.{subcommand} (it has: "
            f"{', '.join(available) or 'no pipelines'}); rebuild it with the motid command "
            "(MOTID_BUILD_APPS=ON) from a version that has it")


def load_manifest(path, out=None, available=None):
    """Reads and validates the manifest at `path`. `out` (the --out folder) overrides the
    manifest's; `available` (subcommand names the motid module has) rejects trials that cannot
    run. Raises ManifestError naming the file, line, trial and key."""
    path = os.path.abspath(path)
    where = _Where(path)
    text = _read(path, "manifest")
    try:
        root = yaml.load(text, Loader=_LineLoader)
    except ManifestError as e:
        raise ManifestError(f"{path}:{e}") from None
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        raise where.error(mark.line + 1 if mark else 0, "",
                          f"malformed YAML: {getattr(e, 'problem', None) or e}") from None
    if not isinstance(root, dict):
        raise where.error(0, "", "the top level must be a mapping with 'trials' (and optionally "
                          "out, retries, defaults)")
    _check_keys(where, root, TOP_KEYS, "")
    base = os.path.dirname(path)

    out_root = out
    if out_root is None:
        out_root = root.get("out")
        if not isinstance(out_root, str) or not out_root:
            raise where.error(_line_of(root, "out"), "out", "expected the output folder of the "
                              "batch (relative to the manifest), or give --out")
        out_root = os.path.join(base, out_root)
    out_root = os.path.abspath(out_root)

    retries = root.get("retries", 2)
    if isinstance(retries, bool) or not isinstance(retries, int) or not 0 <= retries <= 100:
        raise where.error(_line_of(root, "retries"), "retries",
                          f"expected an integer in [0, 100], got {retries!r}")

    defaults = root.get("defaults", _Map())
    if not isinstance(defaults, dict):
        raise where.error(_line_of(root, "defaults"), "defaults", "expected a mapping")
    _check_keys(where, defaults, DEFAULT_KEYS, "defaults")
    if "config" in defaults and "template" in defaults:
        raise where.error(_line_of(defaults, "template"), "defaults",
                          "give either 'config' or 'template', not both")

    entries = root.get("trials")
    if not isinstance(entries, list) or not entries:
        raise where.error(_line_of(root, "trials"), "trials", "expected a non-empty list of trials")
    trials, names, outs = [], {}, {}
    for index, entry in enumerate(entries):
        trial = _resolve_trial(where, index, entry, defaults, base, out_root, available)
        line = entry.line if isinstance(entry, _Map) else 0
        if trial.name in names:
            raise where.error(line, f"trial {index + 1} '{trial.name}'",
                              f"name: '{trial.name}' is also trial {names[trial.name] + 1}")
        if trial.out in outs:
            raise where.error(line, f"trial {index + 1} '{trial.name}'",
                              f"out: {trial.out} is also the output of trial '{outs[trial.out]}'")
        names[trial.name] = index
        outs[trial.out] = trial.name
        trials.append(trial)
    return Manifest(path, out_root, retries, trials)
