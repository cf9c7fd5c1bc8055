#!/usr/bin/python3
"""The pictures of an ensemble directory written by `polycrack ensemble` (docs/ensembles.md).

Reads ENSEMBLE_DIR/realisations.csv, statistics.csv, crack_probability.csv and the series.csv of
every completed realisation (status 0) under runs/, and writes to ENSEMBLE_DIR/pictures/:
  crack_probability.png      fraction of the realisations with a broken bar in each cell of the
                             specimen at the end of the run, one panel per swept value
  stress_strain_overlay.png  the stress-strain curves of all completed realisations, one colour
                             per swept value
  peak_stress_vs_particles.png  (only for a sweep of specimen.particle_size) peak stress against
                             particle count, each realisation a point, mean +- one standard
                             deviation per particle size as the scatter band (mesh objectivity)
Each picture is written to a temporary name and renamed. Usage: plot_ensemble.py ENSEMBLE_DIR
(run with /usr/bin/python3: matplotlib from Debian). Exit status 0, 2 for missing or bad input.
"""
import csv
import math
import os
import sys

BASE_COLUMNS = ["seed", "particles", "peak_load_N", "peak_stress_Pa", "strain_at_peak",
                "broken_bars_final", "status", "run"]


class InputError(Exception):
    pass


def read_rows(path):
    """Rows of a CSV as a list of {column: text}; InputError names the file and the problem."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: missing")
    try:
        with open(path, newline="") as stream:
            rows = list(csv.reader(stream))
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"{path}: cannot read: {error}")
    if not rows:
        raise InputError(f"{path}: empty, expected a header row")
    header = [name.strip() for name in rows[0]]
    return header, [dict(zip(header, row)) for row in rows[1:] if row]


def number(row, column, path):
    try:
        return float(row[column])
    except (KeyError, ValueError):
        raise InputError(f"{path}: column {column}: not a number ({row.get(column)!r})")


def save(figure, path):
    """Writes the figure as PNG to a temporary name, then renames it into place."""
    temporary = os.path.join(os.path.dirname(path), f".{os.path.basename(path)}.tmp.{os.getpid()}")
    try:
        figure.savefig(temporary, format="png", dpi=150)
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)


def sweep_key_of(header):
    """The swept key: the one column of realisations.csv that is not a base column (or None)."""
    extra = [name for name in header if name not in BASE_COLUMNS]
    return extra[0] if extra else None


def plot_crack_probability(plt, np, directory, pictures):
    path = os.path.join(directory, "crack_probability.csv")
    header, rows = read_rows(path)
    key = header[0] if header and header[0] != "ix" else None
    values = []
    for row in rows:
        value = row[key] if key else ""
        if value not in values:
            values.append(value)
    if not values:
        return
    columns = min(len(values), 3)
    lines = math.ceil(len(values) / columns)
    figure, axes = plt.subplots(lines, columns, figsize=(4.2 * columns, 4.0 * lines), squeeze=False)
    image = None
    for k, value in enumerate(values):
        ax = axes[k // columns][k % columns]
        cells = [r for r in rows if (r[key] if key else "") == value]
        ix = np.array([int(r["ix"]) for r in cells])
        iy = np.array([int(r["iy"]) for r in cells])
        x = np.array([number(r, "x_m", path) for r in cells])
        y = np.array([number(r, "y_m", path) for r in cells])
        fraction = np.array([number(r, "fraction", path) for r in cells])
        grid = np.full((iy.max() + 1, ix.max() + 1), np.nan)
        grid[iy, ix] = fraction
        if ix.max() > ix.min():
            half = (x.max() - x.min()) / (ix.max() - ix.min()) / 2
        elif iy.max() > iy.min():
            half = (y.max() - y.min()) / (iy.max() - iy.min()) / 2
        else:
            half = abs(x[0])  # one cell: its centre is half a cell from the origin
        extent = [1e3 * (x.min() - half), 1e3 * (x.max() + half), 1e3 * (y.min() - half), 1e3 * (y.max() + half)]
        image = ax.imshow(grid, origin="lower", extent=extent, cmap="magma_r", vmin=0.0, vmax=1.0,
                          interpolation="nearest")
        runs = cells[0]["runs"] if cells else "0"
        ax.set_title((f"{value}: " if key else "") + f"{runs} realisations", fontsize=9)
        ax.set_xlabel("x [mm]")
        ax.set_ylabel("y [mm]")
    for k in range(len(values), lines * columns):
        axes[k // columns][k % columns].axis("off")
    figure.colorbar(image, ax=axes.ravel().tolist(), label="fraction with a broken bar in the cell")
    figure.suptitle("Crack probability at the end of the runs" + (f" ({key})" if key else ""))
    save(figure, os.path.join(pictures, "crack_probability.png"))
    plt.close(figure)


def plot_overlay(plt, directory, pictures, key, rows):
    figure, axes = plt.subplots(figsize=(6.5, 4.8))
    values = []
    for row in rows:
        value = row[key] if key else ""
        if value not in values:
            values.append(value)
    colours = plt.get_cmap("viridis")
    for row in rows:
        series_path = os.path.join(directory, "runs", row["run"], "series.csv")
        header, series = read_rows(series_path)
        if "stress_Pa" not in header or "strain_long" not in header:
            raise InputError(f"{series_path}: missing column stress_Pa or strain_long")
        stress = [number(r, "stress_Pa", series_path) for r in series]
        strain = [number(r, "strain_long", series_path) for r in series]
        # Compression shown positive, as in plot_run.py.
        sign_strain = -1.0 if strain and min(strain) < -max(strain) else 1.0
        sign_stress = -1.0 if stress and min(stress) < -max(stress) else 1.0
        index = values.index(row[key] if key else "")
        colour = colours(index / max(1, len(values) - 1)) if len(values) > 1 else "tab:blue"
        axes.plot([1e3 * sign_strain * s for s in strain], [1e-6 * sign_stress * s for s in stress], color=colour,
                  lw=0.8, alpha=0.6)
    if key:
        for index, value in enumerate(values):
            colour = colours(index / max(1, len(values) - 1)) if len(values) > 1 else "tab:blue"
            axes.plot([], [], color=colour, label=f"{key} = {value}")
        axes.legend(loc="best", fontsize=8)
    axes.set_xlabel("longitudinal strain [\u2030]")
    axes.set_ylabel("compressive stress [MPa]")
    axes.set_title(f"Stress-strain curves of {len(rows)} realisations")
    axes.grid(True, alpha=0.3)
    figure.tight_layout()
    save(figure, os.path.join(pictures, "stress_strain_overlay.png"))
    plt.close(figure)


def plot_peak_vs_particles(plt, np, directory, pictures, key, rows):
    path = os.path.join(directory, "realisations.csv")
    particles = np.array([number(r, "particles", path) for r in rows])
    stress = np.array([number(r, "peak_stress_Pa", path) for r in rows]) / 1e6  # compression positive
    figure, axes = plt.subplots(figsize=(6.5, 4.8))
    axes.plot(particles, stress, "o", color="tab:blue", alpha=0.6, ms=4, label="realisations")
    groups = {}
    for row, n, s in zip(rows, particles, stress):
        groups.setdefault(row[key], []).append((n, s))
    means = sorted((np.mean([n for n, _ in g]), np.mean([s for _, s in g]),
                    np.std([s for _, s in g], ddof=1) if len(g) > 1 else 0.0) for g in groups.values())
    n_mean = np.array([m[0] for m in means])
    s_mean = np.array([m[1] for m in means])
    s_std = np.array([m[2] for m in means])
    axes.fill_between(n_mean, s_mean - s_std, s_mean + s_std, color="tab:orange", alpha=0.25,
                      label="mean \u00b1 one standard deviation")
    axes.plot(n_mean, s_mean, "-s", color="tab:orange", ms=5, label="mean per particle size")
    axes.set_xscale("log")
    axes.set_xlabel("particles")
    axes.set_ylabel("peak compressive stress [MPa]")
    axes.set_ylim(bottom=0.0)
    axes.set_title("Peak stress against particle count (mesh objectivity)")
    axes.grid(True, alpha=0.3, which="both")
    axes.legend(loc="best", fontsize=8)
    figure.tight_layout()
    save(figure, os.path.join(pictures, "peak_stress_vs_particles.png"))
    plt.close(figure)


def main(argv):
    if len(argv) != 2:
        print("usage: plot_ensemble.py ENSEMBLE_DIR", file=sys.stderr)
        return 2
    directory = argv[1]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        import numpy as np
    except ImportError as error:
        print(f"plot_ensemble.py: {error} (install python3-matplotlib and python3-numpy)", file=sys.stderr)
        return 2
    try:
        path = os.path.join(directory, "realisations.csv")
        header, rows = read_rows(path)
        missing = [c for c in BASE_COLUMNS if c not in header]
        if missing:
            raise InputError(f"{path}: missing column(s) {', '.join(missing)}")
        key = sweep_key_of(header)
        completed = [r for r in rows if r["status"] == "0"]
        pictures = os.path.join(directory, "pictures")
        os.makedirs(pictures, exist_ok=True)
        plot_crack_probability(plt, np, directory, pictures)
        if completed:
            plot_overlay(plt, directory, pictures, key, completed)
            if key == "specimen.particle_size":
                plot_peak_vs_particles(plt, np, directory, pictures, key, completed)
    except InputError as error:
        print(f"plot_ensemble.py: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
