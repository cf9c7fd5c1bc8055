#!/usr/bin/python3
"""The pictures of an ensemble directory written by `polycrack ensemble` (docs/ensembles.md).

Reads ENSEMBLE_DIR/realisations.csv, statistics.csv, crack_probability.csv, crack_distances.csv and
the series.csv and crack_faces.csv of every completed realisation (status 0) under runs/, and writes to ENSEMBLE_DIR/pictures/:
  crack_probability.png      fraction of the realisations with a broken bar in each cell of the
                             specimen at the end of the run, one panel per swept value
  stress_strain_overlay.png  the stress-strain curves of all completed realisations, one colour
                             per swept value
  peak_stress_vs_particles.png  (only for a sweep of specimen.particle_size) peak stress against
                             particle count, each realisation a point, mean +- one standard
                             deviation per particle size as the scatter band (mesh objectivity)
  biaxial_envelope.png       (only for a sweep of loading.stress_ratio, biaxial runs) each
                             realisation's lateral and axial stress at the peak over the uniaxial
                             strength f_c0 (the mean strength of the realisations at ratio 0), the
                             mean per ratio, and Kupfer et al. (1969)'s envelope
  crack_scatter.png          (with crack_distances.csv) the crack faces of the first swept value's
                             first four realisations overlaid, and per swept value the pattern distance and
                             the cracked-cell overlap of every pair of realisations
Each picture is written to a temporary name and renamed. Usage: plot_ensemble.py ENSEMBLE_DIR
(run with /usr/bin/python3: matplotlib from Debian). Exit status 0, 2 for missing or bad input.
"""
import csv
import json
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


def read_summary(path):
    """A run's summary.json as a dict; InputError names the file and the problem."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: missing")
    try:
        with open(path) as stream:
            return json.load(stream)
    except (OSError, UnicodeDecodeError, ValueError) as error:
        raise InputError(f"{path}: cannot read: {error}")


def kupfer_gerstle_envelope(np):
    """Kupfer, Hilsdorf & Ruesch (1969), "Behavior of concrete under biaxial stresses", ACI J. 66(8)
    656-666, measured envelope in biaxial compression, as fitted by Kupfer & Gerstle (1973),
    "Behavior of concrete under biaxial stresses", J. Eng. Mech. Div. ASCE 99(4) 853-866:
        (s1 + s2)^2 - s2 - 3.65 s1 = 0,   s_i = sigma_i / f_c (compression positive, s1 <= s2);
    with proportional loading s1 = alpha s2:  s2 = (1 + 3.65 alpha) / (1 + alpha)^2.
    Returns (lateral, axial) / f_c along the envelope, alpha from 0 to 1 (axial the larger) and
    back on the mirrored branch (lateral the larger)."""
    alpha = np.linspace(0.0, 1.0, 101)
    larger = (1.0 + 3.65 * alpha) / (1.0 + alpha) ** 2
    lateral = np.concatenate([alpha * larger, larger[::-1]])
    axial = np.concatenate([larger, alpha[::-1] * larger[::-1]])
    return lateral, axial


def biaxial_envelope_points(directory, key, rows):
    """The envelope of a loading.stress_ratio sweep from the completed realisations' summary.json:
    (reference ratio, f_c0 [Pa], [(alpha, sigma_lat / f_c0, sigma_axial / f_c0)]), stresses at the
    peak, compression positive (strength_Pa, lateral_stress_at_peak_Pa; at the end for a run that
    has not peaked by run.max_strain: stress_at_end_Pa, lateral_stress_at_end_Pa). f_c0 is the mean strength
    of the realisations at ratio 0, or, without any, at the smallest ratio (the reference)."""
    realisations = os.path.join(directory, "realisations.csv")
    members = []
    for row in rows:
        path = os.path.join(directory, "runs", row["run"], "summary.json")
        summary = read_summary(path)
        if summary.get("test") != "biaxial":
            raise InputError(f"{path}: test {summary.get('test')!r}: a sweep of {key} needs biaxial runs")
        values = []
        # A run that ended at run.max_strain without a peak: the stresses at its end (a lower bound).
        names = ("strength_Pa", "lateral_stress_at_peak_Pa")
        if summary.get("peak_reached") is False and summary.get("end_reason") == "no_peak_by_max_strain":
            names = ("stress_at_end_Pa", "lateral_stress_at_end_Pa")
        for name in names:
            value = summary.get(name)
            if not isinstance(value, (int, float)) or isinstance(value, bool) or not math.isfinite(value):
                raise InputError(f"{path}: {name}: not a number ({value!r})")
            values.append(float(value))
        members.append((number(row, key, realisations), values[1], values[0]))
    ratios = sorted({alpha for alpha, _, _ in members})
    reference = 0.0 if 0.0 in ratios else ratios[0]
    strengths = [axial for alpha, _, axial in members if alpha == reference]
    f_c0 = sum(strengths) / len(strengths)
    if not f_c0 > 0.0:
        raise InputError(f"{realisations}: the mean strength at {key} = {reference:g} is {f_c0:g} Pa, "
                         "not a positive compressive strength")
    return reference, f_c0, [(alpha, lateral / f_c0, axial / f_c0) for alpha, lateral, axial in members]


def plot_biaxial_envelope(plt, np, directory, pictures, key, rows):
    reference, f_c0, points = biaxial_envelope_points(directory, key, rows)
    figure, axes = plt.subplots(figsize=(6.0, 5.6))
    lateral, axial = kupfer_gerstle_envelope(np)
    axes.plot(lateral, axial, "-", color="0.35", lw=1.2,
              label="Kupfer et al. (1969), fit of Kupfer & Gerstle (1973)")
    axes.plot([p[1] for p in points], [p[2] for p in points], "o", color="tab:blue", alpha=0.5, ms=4,
              label="realisations")
    ratios = sorted({p[0] for p in points})
    means = [(np.mean([p[1] for p in points if p[0] == a]), np.mean([p[2] for p in points if p[0] == a]))
             for a in ratios]
    axes.plot([m[0] for m in means], [m[1] for m in means], "s", color="tab:orange", ms=7,
              label="mean per stress ratio")
    for alpha, (x, y) in zip(ratios, means):
        axes.annotate(f"{alpha:g}", (x, y), textcoords="offset points", xytext=(6, 4), fontsize=8)
    if reference == 0.0:
        norm = "f_c0"
        axes.set_title(f"Biaxial envelope: f_c0 = {f_c0 / 1e6:.3g} MPa (mean strength at {key} = 0)", fontsize=10)
    else:
        norm = f"f_c(alpha = {reference:g})"
        axes.set_title(f"Biaxial envelope: no realisation at {key} = 0;\n"
                       f"normalised by the mean strength at the smallest ratio, {reference:g}: "
                       f"{f_c0 / 1e6:.3g} MPa", fontsize=10)
    axes.set_xlabel(f"lateral compressive stress at the peak / {norm}")
    axes.set_ylabel(f"axial compressive stress at the peak / {norm}")
    top = max([1.4] + [1.05 * p[2] for p in points] + [1.05 * p[1] for p in points])
    axes.set_xlim(0.0, top)
    axes.set_ylim(0.0, top)
    axes.set_aspect("equal")
    axes.grid(True, alpha=0.3)
    axes.legend(loc="lower left", fontsize=8)
    figure.tight_layout()
    save(figure, os.path.join(pictures, "biaxial_envelope.png"))
    plt.close(figure)


def read_faces(path):
    """The crack faces of a run's crack_faces.csv as [(x0, y0, x1, y1)] [m] (None when missing)."""
    if not os.path.isfile(path):
        return None
    _, rows = read_rows(path)
    return [tuple(number(r, c, path) for c in ("x0_m", "y0_m", "x1_m", "y1_m")) for r in rows]


def plot_crack_scatter(plt, np, directory, pictures, key, completed):
    """How the crack patterns scatter between specimens (crack_distances.csv, issue 19): the
    realisations' crack faces overlaid (of the first swept value), and per swept value the
    pattern distance and the cracked-cell overlap of every pair."""
    path = os.path.join(directory, "crack_distances.csv")
    if not os.path.isfile(path):
        return
    header, pairs = read_rows(path)
    values = []
    for row in completed:
        value = row[key] if key else ""
        if value not in values:
            values.append(value)
    figure, (patterns, distances, overlaps) = plt.subplots(1, 3, figsize=(13.5, 4.6),
                                                          gridspec_kw={"width_ratios": [1.15, 1, 1]})
    first = [r for r in completed if (r[key] if key else "") == values[0]] if values else []
    shown_at_most = 4  # more overlaid patterns hide each other
    total = len(first)
    first = first[:shown_at_most]
    colours = plt.get_cmap("tab10")
    drawn = 0
    for index, row in enumerate(first):
        faces = read_faces(os.path.join(directory, "runs", row["run"], "crack_faces.csv"))
        if not faces:
            continue
        segments = np.array(faces) * 1e3
        patterns.plot(segments[:, [0, 2]].T, segments[:, [1, 3]].T, color=colours(index % 10), lw=1.0, alpha=0.7)
        patterns.plot([], [], color=colours(index % 10), label=f"seed {row['seed']}")
        drawn += 1
    patterns.set_aspect("equal")
    patterns.set_xlabel("x [mm]")
    patterns.set_ylabel("y [mm]")
    title = (f"crack faces of {drawn} realisations" if drawn == total else f"crack faces of {drawn} of {total} realisations")
    title += f"\n{key} = {values[0]}" if key and values else ""
    patterns.set_title(title, fontsize=10)
    if 0 < drawn <= 10:
        patterns.legend(loc="upper right", fontsize=7, framealpha=0.8)
    for axes, column, scale, label in ((distances, "crack_distance_m", 1e3, "pattern distance [mm]"),
                                       (overlaps, "crack_overlap", 1.0, "overlap of cracked cells [-]")):
        data = []
        for value in values:
            chosen = [r for r in pairs if (r[key] if key else "") == value]
            numbers = [scale * number(r, column, path) for r in chosen]
            data.append([v for v in numbers if np.isfinite(v)])
        positions = np.arange(len(values))
        shown = [d if d else [np.nan] for d in data]
        axes.boxplot(shown, positions=positions, widths=0.5, showfliers=False)
        for position, d in zip(positions, data):
            if d:
                jitter = np.linspace(-0.15, 0.15, len(d)) if len(d) > 1 else [0.0]
                axes.scatter(position + np.asarray(jitter), d, s=10, alpha=0.6, color="tab:red", zorder=3)
        axes.set_xticks(positions)
        axes.set_xticklabels(values if key else ["all pairs"], rotation=30 if key else 0, fontsize=8)
        if key:
            axes.set_xlabel(key)
        axes.set_ylabel(label)
        axes.grid(True, axis="y", alpha=0.3)
    distances.set_title("symmetric mean face distance, per pair", fontsize=10)
    overlaps.set_title("Jaccard overlap of cracked cells, per pair", fontsize=10)
    overlaps.set_ylim(-0.02, 1.02)
    figure.suptitle(f"Crack scatter between specimens: {len(pairs)} pairs", fontsize=11)
    figure.tight_layout()
    save(figure, os.path.join(pictures, "crack_scatter.png"))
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
            if key == "loading.stress_ratio":
                plot_biaxial_envelope(plt, np, directory, pictures, key, completed)
            plot_crack_scatter(plt, np, directory, pictures, key, completed)
    except InputError as error:
        print(f"plot_ensemble.py: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
