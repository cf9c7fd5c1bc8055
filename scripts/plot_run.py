#!/usr/bin/python3
"""Plots of one polycrack run: plot_run.py RUN_DIR

Reads RUN_DIR/series.csv (the channels of the run's test: every test has time_s, displacement_m,
load_N, stress_Pa, broken_bars, kinetic_energy_J, contacts; the compression test also
strain_long, strain_lat, strain_ratio, optional strain_ratio_rve) and RUN_DIR/breaks.csv
(time_s, x_m, y_m, angle_rad, load_N), and writes into RUN_DIR/pictures/:

  stress_strain.png      compression: stress [MPa] against longitudinal strain [per mille], peak marked
  strain_ratio.png       compression: lateral / longitudinal strain ratio against load / peak load
                         (paper Fig. 4), laboratory band 0.15-0.22 shaded, pre- and post-peak branches
  biaxial.png            biaxial: axial and lateral stress [MPa] against the axial and the lateral
                         strain [per mille]
  load_displacement.png  every other test: load [kN] against the moving body's travel [mm], with
                         the test's nominal stress on the right axis, peak marked
  load_cmod.png          bending: load [kN] against the crack mouth opening [mm] (and the
                         fracture energy of summary.json in the legend)
  damage.png             broken bars against load / peak load and against time (paper Fig. 5)

Runs with Debian's /usr/bin/python3 (matplotlib, numpy). Each PNG is written to a temporary name
and renamed into place. Exit status 0 on success, 2 with a one-line message for bad input.
"""
import csv
import os
import sys

try:
    import numpy as np
except ImportError:  # reported by main()
    np = None

SERIES_COLUMNS = ["time_s", "displacement_m", "load_N", "stress_Pa", "broken_bars", "kinetic_energy_J", "contacts"]
COMPRESSION_COLUMNS = ["strain_long", "strain_lat", "strain_ratio"]
TEST_TITLES = {"compression": "compression", "brazilian": "Brazilian splitting", "bending": "three-point bending",
               "tension": "direct tension", "biaxial": "biaxial compression"}
BREAKS_COLUMNS = ["time_s", "x_m", "y_m", "angle_rad", "load_N"]
LAB_RATIO_BAND = (0.15, 0.22)  # lateral/longitudinal strain ratio of normal concrete (docs/model.md 8)


class InputError(Exception):
    pass


def read_table(path, required):
    """Columns of a numeric CSV as {name: numpy array}; InputError names the file and the problem."""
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
    missing = [name for name in required if name not in header]
    if missing:
        raise InputError(f"{path}: missing column(s) {', '.join(missing)}")
    data = [row for row in rows[1:] if row]
    values = {}
    for c, name in enumerate(header):
        try:
            values[name] = np.array([float(row[c]) for row in data], dtype=float)
        except (ValueError, IndexError):
            raise InputError(f"{path}: column {name}: not a number in every row")
    return values


def save(figure, path):
    """Writes the figure as PNG to a temporary name, then renames it into place."""
    temporary = os.path.join(os.path.dirname(path), f".{os.path.basename(path)}.tmp.{os.getpid()}")
    try:
        figure.savefig(temporary, format="png", dpi=150)
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)


def oriented(values, at):
    """values with the sign that makes values[at] non-negative (compression shown positive)."""
    return -values if values[at] < 0 else values


def plot_stress_strain(plt, series, peak, path):
    stress = oriented(series["stress_Pa"], peak) / 1e6          # [MPa]
    strain = oriented(series["strain_long"], peak) * 1e3        # [per mille]
    figure, axes = plt.subplots(figsize=(6, 4.5))
    axes.plot(strain, stress, color="tab:blue", lw=1.5, label="simulation")
    axes.plot([strain[peak]], [stress[peak]], "o", color="tab:red",
              label=f"peak {stress[peak]:.3g} MPa at {strain[peak]:.3g} \u2030")
    axes.set_xlabel("longitudinal strain [\u2030]")
    axes.set_ylabel("compressive stress [MPa]")
    axes.set_title("Stress-strain curve")
    axes.set_xlim(left=min(0.0, float(min(strain))))
    axes.set_ylim(bottom=min(0.0, float(min(stress))))
    axes.grid(True, alpha=0.3)
    axes.legend(loc="best")
    figure.tight_layout()
    save(figure, path)
    plt.close(figure)


def plot_load_displacement(plt, series, peak, test, path):
    travel = series["displacement_m"] * 1e3   # [mm]
    load = series["load_N"] / 1e3              # [kN]
    figure, axes = plt.subplots(figsize=(6, 4.5))
    axes.plot(travel, load, color="tab:blue", lw=1.5, label="simulation")
    strength = series["stress_Pa"][peak] / 1e6
    axes.plot([travel[peak]], [load[peak]], "o", color="tab:red",
              label=f"peak {load[peak]:.3g} kN: strength {strength:.3g} MPa")
    axes.set_xlabel("travel of the moving body [mm]")
    axes.set_ylabel("load [kN]")
    axes.set_title(f"Load-displacement curve ({TEST_TITLES.get(test, test)})")
    axes.set_xlim(left=0.0)
    axes.set_ylim(bottom=min(0.0, float(np.nanmin(load))))
    stress_axes = axes.twinx()
    ratio = series["stress_Pa"][peak] / series["load_N"][peak] if series["load_N"][peak] else 0.0
    low, high = axes.get_ylim()
    stress_axes.set_ylim(low * 1e3 * ratio / 1e6, high * 1e3 * ratio / 1e6)
    stress_axes.set_ylabel("nominal stress [MPa]")
    axes.grid(True, alpha=0.3)
    axes.legend(loc="best")
    figure.tight_layout()
    save(figure, path)
    plt.close(figure)


def plot_biaxial(plt, series, peak, path):
    axial = series["stress_Pa"] / 1e6           # [MPa], compression positive
    lateral = series["stress_lat_Pa"] / 1e6
    strain_long = series["strain_long"] * 1e3   # [per mille], tension positive
    strain_lat = series["strain_lat"] * 1e3
    figure, axes = plt.subplots(figsize=(6, 4.5))
    axes.plot(strain_long, axial, color="tab:blue", lw=1.5, label="axial stress vs axial strain")
    axes.plot(strain_lat, axial, color="tab:orange", lw=1.5, label="axial stress vs lateral strain")
    axes.plot(strain_long, lateral, color="tab:blue", lw=1.0, ls="--", label="lateral stress vs axial strain")
    axes.plot([strain_long[peak]], [axial[peak]], "o", color="tab:red",
              label=f"peak {axial[peak]:.3g} MPa, lateral {lateral[peak]:.3g} MPa")
    axes.axvline(0.0, color="0.5", lw=0.8)
    axes.set_xlabel("strain [\u2030] (tension positive)")
    axes.set_ylabel("compressive stress [MPa]")
    axes.set_title("Biaxial compression")
    axes.set_ylim(bottom=min(0.0, float(np.nanmin(axial))))
    axes.grid(True, alpha=0.3)
    axes.legend(loc="best", fontsize=8)
    figure.tight_layout()
    save(figure, path)
    plt.close(figure)


def plot_load_cmod(plt, series, peak, summary, path):
    cmod = series["cmod_m"] * 1e3      # [mm]
    load = series["load_N"] / 1e3      # [kN]
    figure, axes = plt.subplots(figsize=(6, 4.5))
    energy = summary.get("fracture_energy_J_m2")
    label = "simulation" if energy is None else f"simulation: G_F = {energy:.3g} N/m"
    axes.plot(cmod, load, color="tab:blue", lw=1.5, label=label)
    axes.plot([cmod[peak]], [load[peak]], "o", color="tab:red",
              label=f"peak {load[peak]:.3g} kN at CMOD {cmod[peak] * 1e3:.3g} \u00b5m")
    axes.set_xlabel("crack mouth opening CMOD [mm]")
    axes.set_ylabel("load [kN]")
    axes.set_title("Load-CMOD curve (three-point bending)")
    axes.set_xlim(left=min(0.0, float(np.nanmin(cmod))))
    axes.set_ylim(bottom=min(0.0, float(np.nanmin(load))))
    axes.grid(True, alpha=0.3)
    axes.legend(loc="best")
    figure.tight_layout()
    save(figure, path)
    plt.close(figure)


def read_summary(run_dir):
    """summary.json of the run as a dict ({} when missing or unreadable)."""
    import json
    try:
        with open(os.path.join(run_dir, "summary.json"), encoding="utf-8") as f:
            value = json.load(f)
            return value if isinstance(value, dict) else {}
    except (OSError, ValueError):
        return {}


def test_kind(run_dir):
    """The test of the run (summary.json's "test"; compression for older runs)."""
    import json
    try:
        with open(os.path.join(run_dir, "summary.json"), encoding="utf-8") as f:
            return str(json.load(f).get("test", "compression"))
    except (OSError, ValueError):
        return "compression"


def plot_strain_ratio(plt, series, peak, load_fraction, path):
    figure, axes = plt.subplots(figsize=(6, 4.5))
    axes.axhspan(*LAB_RATIO_BAND, color="tab:green", alpha=0.15,
                 label=f"laboratory {LAB_RATIO_BAND[0]}-{LAB_RATIO_BAND[1]}")
    pre, post = slice(0, peak + 1), slice(peak, None)
    ratio = series["strain_ratio"]
    axes.plot(load_fraction[pre], ratio[pre], color="tab:blue", lw=1.5, label="pre-peak (gauges)")
    axes.plot(load_fraction[post], ratio[post], color="tab:orange", lw=1.5, ls="--", label="post-peak (gauges)")
    shown = [ratio]
    if "strain_ratio_rve" in series:
        rve = series["strain_ratio_rve"]
        axes.plot(load_fraction[pre], rve[pre], color="tab:purple", lw=1.0, label="pre-peak (RVE)")
        axes.plot(load_fraction[post], rve[post], color="tab:purple", lw=1.0, ls=":", label="post-peak (RVE)")
        shown.append(rve)
    finite = np.concatenate([r[np.isfinite(r)] for r in shown])
    top = float(np.percentile(finite, 98)) * 1.1 if finite.size else 1.0
    axes.set_ylim(0.0, min(max(top, 0.5), 2.0))
    axes.set_xlim(0.0, 1.02)
    axes.set_xlabel("load / peak load [-]")
    axes.set_ylabel("lateral / longitudinal strain [-]")
    axes.set_title("Strain ratio (paper Fig. 4)")
    axes.grid(True, alpha=0.3)
    axes.legend(loc="upper left")
    figure.tight_layout()
    save(figure, path)
    plt.close(figure)


def plot_damage(plt, series, breaks, peak, peak_load, path):
    peak_time = series["time_s"][peak]
    figure, (by_load, by_time) = plt.subplots(1, 2, figsize=(11, 4.5))
    if breaks["time_s"].size:
        # One step per broken bar, in time order.
        order = np.argsort(breaks["time_s"], kind="stable")
        time = breaks["time_s"][order]
        fraction = np.abs(breaks["load_N"][order]) / peak_load
        count = np.arange(1, time.size + 1)
    else:
        time = series["time_s"]
        fraction = np.abs(series["load_N"]) / peak_load
        count = series["broken_bars"]
    pre = time <= peak_time
    by_load.plot(fraction[pre], count[pre], color="tab:blue", lw=1.5, label="pre-peak")
    by_load.plot(fraction[~pre], count[~pre], color="tab:orange", lw=1.5, ls="--", label="post-peak")
    by_load.set_xlim(0.0, 1.02)
    by_load.set_xlabel("load / peak load [-]")
    by_load.set_ylabel("broken bars [-]")
    by_load.set_title("Damage against load")
    by_load.legend(loc="upper left")
    by_load.grid(True, alpha=0.3)
    by_time.step(time * 1e3, count, where="post", color="tab:red", lw=1.5, label="broken bars")
    by_time.axvline(peak_time * 1e3, color="0.4", ls=":", label="peak load")
    by_time.set_xlabel("time [ms]")
    by_time.set_ylabel("broken bars [-]")
    by_time.set_title("Damage against time")
    load_axes = by_time.twinx()
    load_axes.plot(series["time_s"] * 1e3, np.abs(series["load_N"]) / 1e3, color="tab:blue", lw=1.0, alpha=0.6,
                   label="load")
    load_axes.set_ylabel("load [kN]")
    lines = by_time.get_legend_handles_labels()
    more = load_axes.get_legend_handles_labels()
    by_time.legend(lines[0] + more[0], lines[1] + more[1], loc="upper left")
    by_time.grid(True, alpha=0.3)
    figure.suptitle("Damage evolution (paper Fig. 5)")
    figure.tight_layout()
    save(figure, path)
    plt.close(figure)


def main(argv):
    if len(argv) != 2 or argv[1] in ("-h", "--help"):
        print("usage: plot_run.py RUN_DIR", file=sys.stderr)
        return 2
    run_dir = argv[1]
    if np is None:
        print("plot_run.py: numpy is missing; run with /usr/bin/python3", file=sys.stderr)
        return 2
    try:
        if not os.path.isdir(run_dir):
            raise InputError(f"{run_dir}: not a directory")
        series = read_table(os.path.join(run_dir, "series.csv"), SERIES_COLUMNS)
        breaks = read_table(os.path.join(run_dir, "breaks.csv"), BREAKS_COLUMNS)
        if series["time_s"].size < 2:
            raise InputError(f"{os.path.join(run_dir, 'series.csv')}: needs at least 2 rows")
        load = series["load_N"]
        magnitude = np.where(np.isfinite(load), np.abs(load), -1.0)
        peak = int(np.argmax(magnitude))
        peak_load = float(magnitude[peak])
        if not peak_load > 0.0:
            raise InputError(f"{os.path.join(run_dir, 'series.csv')}: load_N is never above zero")
    except InputError as error:
        print(f"plot_run.py: {error}", file=sys.stderr)
        return 2
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as error:
        print(f"plot_run.py: matplotlib is missing ({error}); run with /usr/bin/python3", file=sys.stderr)
        return 2

    pictures = os.path.join(run_dir, "pictures")
    os.makedirs(pictures, exist_ok=True)
    load_fraction = magnitude / peak_load
    if all(name in series for name in COMPRESSION_COLUMNS):
        plot_stress_strain(plt, series, peak, os.path.join(pictures, "stress_strain.png"))
        plot_strain_ratio(plt, series, peak, load_fraction, os.path.join(pictures, "strain_ratio.png"))
    elif all(name in series for name in ("stress_lat_Pa", "strain_long", "strain_lat")):
        plot_biaxial(plt, series, peak, os.path.join(pictures, "biaxial.png"))
    else:
        plot_load_displacement(plt, series, peak, test_kind(run_dir), os.path.join(pictures, "load_displacement.png"))
        if "cmod_m" in series:
            plot_load_cmod(plt, series, peak, read_summary(run_dir), os.path.join(pictures, "load_cmod.png"))
    plot_damage(plt, series, breaks, peak, peak_load, os.path.join(pictures, "damage.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
