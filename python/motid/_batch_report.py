"""The batch's results: DIR/batch.json (every trial's record with its full summary), DIR/batch.csv
(one row per trial: trial, status, wall time, the failure and the scalar summary keys) and
DIR/batch.png (an overview per subcommand), each written atomically."""
import csv
import io
import json
import os
import tempfile

COLUMNS = ("trial", "subcommand", "status", "wall_time_s", "reused", "error_class", "exit_code",
           "message", "worker", "source", "out")

# What the overview plots per subcommand: summary keys, with their axis labels.
PLOTTED = {
    "calibrate": (("mean_frame_rms_m", "marker RMS [m]"),),
    "identify": (("condition_number", "condition number"), ("relative_error", "relative error")),
    "excite": (("condition_number", "condition number"),),
    "optimize": (("cost", "cost"),),
    "dynamics": (("residual_force_rms_n", "residual force RMS [N]"),),
}


def write_atomically(path, data):
    """Writes bytes or text to `path` through a temporary file in the same folder and a rename."""
    folder = os.path.dirname(path) or "."
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{os.path.basename(path)}.")
    try:
        umask = os.umask(0)
        os.umask(umask)
        os.fchmod(fd, 0o666 & ~umask)  # as open() would make it, not mkstemp's 0600
        with os.fdopen(fd, "wb") as f:
            f.write(data.encode() if isinstance(data, str) else data)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


def flat_scalars(summary, prefix=""):
    """The scalar entries of a summary, nested mappings joined with '.' (lists are left to
    batch.json)."""
    out = {}
    for key, value in summary.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            out.update(flat_scalars(value, name + "."))
        elif isinstance(value, (str, int, float, bool)) or value is None:
            out[name] = value
    return out


def _cell(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return f"{value:.9g}"
    return "" if value is None else str(value)


def table_csv(records):
    rows = [{**{c: r.get(c, "") for c in COLUMNS}, **flat_scalars(r.get("summary", {}))}
            for r in records]
    keys = []
    for row in rows:
        keys.extend(k for k in row if k not in COLUMNS and k not in keys)
    text = io.StringIO()
    writer = csv.writer(text, lineterminator="\n")
    writer.writerow([*COLUMNS, *keys])
    for row in rows:
        writer.writerow([_cell(row.get(k)) for k in (*COLUMNS, *keys)])
    return text.getvalue()


def write_tables(out, batch):
    """DIR/batch.json and DIR/batch.csv of the batch (a dict with the records under 'trials')."""
    write_atomically(os.path.join(out, "batch.json"),
                     json.dumps(batch, indent=1, default=str) + "\n")
    write_atomically(os.path.join(out, "batch.csv"), table_csv(batch["trials"]))


def _number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def write_overview(out, records):
    """DIR/batch.png: per subcommand in the batch, its plotted summary keys per trial (failed
    trials marked), and the wall time of every trial. Returns the path, or None without
    matplotlib."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    panels = []
    for sub in dict.fromkeys(r["subcommand"] for r in records):
        rows = [r for r in records if r["subcommand"] == sub]
        for key, label in PLOTTED.get(sub, ()):
            panels.append((f"{sub}: {label}", rows, key))
    panels.append(("wall time per trial [s]", records, "wall_time_s"))
    fig, axes = plt.subplots(len(panels), 1, figsize=(max(6.0, 0.45 * len(records) + 2), 2.6 *
                                                      len(panels)), squeeze=False)
    for ax, (title, rows, key) in zip(axes[:, 0], panels):
        names = [r["trial"] for r in rows]
        values = [r.get(key) if key == "wall_time_s" else r.get("summary", {}).get(key)
                  for r in rows]
        heights = [v if _number(v) else 0.0 for v in values]
        colors = ["tab:blue" if r["status"] == "done" else "tab:red" for r in rows]
        ax.bar(range(len(rows)), heights, color=colors)
        for i, r in enumerate(rows):
            if r["status"] != "done":
                ax.annotate("failed", (i, 0), ha="center", va="bottom", color="tab:red",
                            fontsize=8, rotation=90)
        if key == "condition_number" and any(h > 0 for h in heights):
            ax.set_yscale("log")
        ax.set_xticks(range(len(rows)))
        ax.set_xticklabels(names, rotation=30, ha="right", fontsize=8)
        ax.set_title(title, fontsize=10)
        ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=100)
    plt.close(fig)
    path = os.path.join(out, "batch.png")
    write_atomically(path, buffer.getvalue())
    return path
