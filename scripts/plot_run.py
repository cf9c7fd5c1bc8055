#!/usr/bin/python3
"""Plots of one polycrack run: plot_run.py RUN_DIR

Reads RUN_DIR/series.csv (the channels of the run's test: every test has time_s, displacement_m,
load_N, stress_Pa, broken_bars, kinetic_energy_J, contacts; the compression test also
strain_long, strain_lat, strain_ratio, optional strain_ratio_rve) and RUN_DIR/breaks.csv
(time_s, x_m, y_m, load_N; the plane run adds angle_rad, the 3D run z_m), and writes into RUN_DIR/pictures/:

  stress_strain.png      compression: stress [MPa] against longitudinal strain [per mille], peak marked
  strain_ratio.png       compression: lateral / longitudinal strain ratio against load / peak load
                         (paper Fig. 4), laboratory band 0.15-0.22 shaded, pre- and post-peak branches
  biaxial.png            biaxial: axial and lateral stress [MPa] against the axial and the lateral
                         strain [per mille]
  load_displacement.png  every other test: load [kN] against the moving body's travel [mm], with
                         the test's nominal stress on the right axis, peak marked
  cyclic_load_displacement.png  a run with loading.displacement_path (series.csv's path_segment,
                         path_direction): load [kN] against the travel [mm], the loading rows in blue,
                         the unloading ones in red, each cycle's residual displacement of
                         summary.json ("cycles") marked on the zero-load line
  load_cmod.png          bending: load [kN] against the crack mouth opening [mm] (and the
                         fracture energy of summary.json in the legend)
  damage.png             broken bars against load / peak load and against time (paper Fig. 5)
  crack_opening.png      the crack faces at the end (crack_faces.csv) as segments coloured by their
                         opening [um or mm], over the particles at the end (vtk/particles_final.vtp,
                         else vtk/specimen.vtp) in faint grey
  crack_rose.png         rose diagrams of the faces' angles to the loading axis (y), length-weighted,
                         axial (0-180 deg and its mirror), of the faces broken by the peak row and of
                         all faces at the end, with their axial mean (docs/cracks.md)
  crack_length_load.png  the total reference length of the faces broken up to each series row against
                         the row's load [kN] and against load / peak load
  ae_events_map.png      the acoustic-emission events (events.csv, docs/emission.md) at their
                         locations over the crack faces at the end, coloured by time, sized by magnitude
  ae_load.png            the load, the cumulative events (ae_events) and the b-value (b_value) against
                         the moving body's travel, the peak marked
  magnitude_frequency.png  the events' magnitude-frequency distribution, cumulative and per bin of 0.1,
                         with the completeness magnitude and Aki's b (the maximum-curvature method)

The AE pictures need RUN_DIR/events.csv and the series channels ae_events and b_value; a run without
the channels skips them, a run with the channels but without events.csv with a note on stderr. The crack pictures need RUN_DIR/crack_faces.csv; a run without crack faces (or a run directory
from before issue 19) skips them with a note on stderr and still ends with status 0.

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
BREAKS_COLUMNS = ["time_s", "x_m", "y_m", "load_N"]  # angle_rad (2D) or z_m (3D) beside them
FACE_COLUMNS = ["crack", "x0_m", "y0_m", "x1_m", "y1_m", "length_m", "opening_m", "birth_time_s"]
EVENT_COLUMNS = ["id", "time_s", "x_m", "y_m", "breaks", "energy_J", "moment_Nm", "magnitude", "source_type",
                 "load_N"]
MAGNITUDE_BIN = 0.1  # dM of the b-value (analysis/emission.hpp kMagnitudeBin)
ROSE_BIN_DEG = 7.5  # width of a rose diagram's sectors [deg]
LAB_RATIO_BAND = (0.15, 0.22)  # lateral/longitudinal strain ratio of normal concrete (docs/model.md 8)


class InputError(Exception):
    pass


def read_table(path, required, text=()):
    """Columns of a CSV as {name: numpy array}, numbers but for the `text` columns (arrays of words);
    InputError names the file and the problem."""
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
            if name in text:
                values[name] = np.array([row[c] for row in data], dtype=object)
            else:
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


def plot_cyclic(plt, series, summary, test, path):
    travel = series["displacement_m"] * 1e3   # [mm]
    load = series["load_N"] / 1e3              # [kN]
    direction = series["path_direction"]
    figure, axes = plt.subplots(figsize=(6, 4.5))
    # Consecutive rows of one direction as one line, joined to the row before so the curve is whole.
    start = 0
    labelled = set()
    for end in range(1, travel.size + 1):
        if end < travel.size and direction[end] == direction[start]:
            continue
        loading = direction[start] > 0
        label = "loading" if loading else "unloading"
        first = max(start - 1, 0)
        axes.plot(travel[first:end], load[first:end], color="tab:blue" if loading else "tab:red", lw=1.3,
                  label=None if label in labelled else label)
        labelled.add(label)
        start = end
    residuals = [c["residual_displacement_m"] for c in summary.get("cycles", [])
                 if isinstance(c.get("residual_displacement_m"), (int, float))]
    if residuals:
        axes.plot(np.array(residuals) * 1e3, np.zeros(len(residuals)), "kx", ms=7, label="residual displacement")
    axes.axhline(0.0, color="0.6", lw=0.8)
    axes.set_xlabel("travel of the moving body [mm]")
    axes.set_ylabel("load [kN]")
    axes.set_title(f"Cyclic load-displacement curve ({TEST_TITLES.get(test, test)})")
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


def read_vtp_polygons(path):
    """The polygon cells (Polys) of a polycrack .vtp file (formats/vtk_writer: inline binary,
    base64 of a UInt64 byte count and the values, or ascii) as a list of (k, 2) arrays [m]; None
    when the file is missing or unreadable (the crack map is then drawn without the specimen)."""
    import base64
    import xml.etree.ElementTree as ElementTree
    try:
        root = ElementTree.parse(path).getroot()
        order = "<" if root.get("byte_order", "LittleEndian") == "LittleEndian" else ">"

        def values(element):
            kind = {"Float64": "f8", "Int64": "i8"}[element.get("type")]
            if element.get("format") == "ascii":
                return np.array(element.text.split(), dtype=kind)
            raw = base64.b64decode("".join(element.text.split()))
            count = int(np.frombuffer(raw[:8], dtype=order + "u8")[0])
            return np.frombuffer(raw[8:8 + count], dtype=order + kind)

        piece = root.find("PolyData/Piece")
        points = values(piece.find("Points/DataArray")).reshape(-1, 3)[:, :2]
        cells = {a.get("Name"): values(a) for a in piece.find("Polys").findall("DataArray")}
        connectivity, offsets = cells["connectivity"], cells["offsets"]
        starts = np.concatenate([[0], offsets[:-1]])
        return [points[connectivity[a:b]] for a, b in zip(starts, offsets)]
    except (OSError, ElementTree.ParseError, AttributeError, KeyError, TypeError, ValueError):
        return None


def read_faces(run_dir):
    """crack_faces.csv as columns, or None (with a note on stderr) when the run has no crack faces."""
    path = os.path.join(run_dir, "crack_faces.csv")
    if not os.path.isfile(path):
        print(f"plot_run.py: note: {path} missing (a run from before the crack analysis): "
              "crack_opening.png, crack_rose.png and crack_length_load.png not drawn", file=sys.stderr)
        return None
    faces = read_table(path, FACE_COLUMNS)
    if faces["length_m"].size == 0:
        print("plot_run.py: note: no crack faces (no bond broke): crack_opening.png, crack_rose.png and "
              "crack_length_load.png not drawn", file=sys.stderr)
        return None
    return faces


def face_angles_deg(faces):
    """Each face's signed angle to the loading axis y [deg], counter-clockwise positive, in
    (-90, 90]: the direction (dx, dy) is the axis turned by phi = atan2(-dx, dy), taken modulo 180
    (a face's direction sign does not matter)."""
    phi = np.degrees(np.arctan2(-(faces["x1_m"] - faces["x0_m"]), faces["y1_m"] - faces["y0_m"]))
    phi = np.mod(phi, 180.0)
    return np.where(phi > 90.0, phi - 180.0, phi)


def axial_mean_deg(phi_deg, weights):
    """Length-weighted axial mean (Mardia & Jupp 2000, 9.3.3; docs/cracks.md): the signed mean in
    (-90, 90] and the coherence sqrt(C^2 + S^2) / sum w in [0, 1]."""
    doubled = np.radians(2.0 * phi_deg)
    c, s = float(np.sum(weights * np.cos(doubled))), float(np.sum(weights * np.sin(doubled)))
    total = float(np.sum(weights))
    return np.degrees(np.arctan2(s, c)) / 2.0, (np.hypot(c, s) / total if total > 0.0 else 0.0)


def reference_lengths(faces):
    """The faces' reference lengths [m] (length_m for a crack_faces.csv without that column)."""
    return faces["reference_length_m"] if "reference_length_m" in faces else faces["length_m"]


def plot_crack_opening(plt, faces, run_dir, path):
    from matplotlib.collections import LineCollection, PolyCollection
    opening = faces["opening_m"]
    scale, unit = (1e6, "\u00b5m") if np.nanmax(np.abs(opening)) < 1e-3 else (1e3, "mm")
    value = opening * scale
    segments = np.stack([np.column_stack([faces["x0_m"], faces["y0_m"]]),
                         np.column_stack([faces["x1_m"], faces["y1_m"]])], axis=1) * 1e3  # [mm]
    figure, axes = plt.subplots(figsize=(6.5, 5.5))
    polygons = None
    for name in ("particles_final.vtp", "specimen.vtp"):
        polygons = read_vtp_polygons(os.path.join(run_dir, "vtk", name))
        if polygons:
            axes.add_collection(PolyCollection([p * 1e3 for p in polygons], facecolor="0.95", edgecolor="0.82",
                                               linewidth=0.3, zorder=1))
            break
    finite = value[np.isfinite(value)]
    high = float(np.percentile(finite, 98)) if finite.size else 1.0
    low = min(0.0, float(np.percentile(finite, 2))) if finite.size else 0.0  # closing faces below 0
    if not high > low:
        high = low + 1.0
    order = np.argsort(np.where(np.isfinite(value), value, -np.inf), kind="stable")  # widest on top
    lines = LineCollection(segments[order], cmap="inferno_r", linewidth=1.6, zorder=2)
    lines.set_array(value[order])
    lines.set_clim(low, high)
    axes.add_collection(lines)
    from mpl_toolkits.axes_grid1 import make_axes_locatable
    bar_axes = make_axes_locatable(axes).append_axes("right", size="4%", pad=0.12)
    below = finite.size and float(np.min(finite)) < low
    above = finite.size and float(np.max(finite)) > high
    bar = figure.colorbar(lines, cax=bar_axes,
                          extend="both" if below and above else "min" if below else "max" if above else "neither")
    bar.set_label(f"opening [{unit}] (normal jump across the face)")
    everything = segments.reshape(-1, 2)
    if polygons:
        everything = np.concatenate([everything, np.concatenate(polygons) * 1e3])
    margin = 0.03 * float(np.max(np.ptp(everything, axis=0)))
    axes.set_xlim(everything[:, 0].min() - margin, everything[:, 0].max() + margin)
    axes.set_ylim(everything[:, 1].min() - margin, everything[:, 1].max() + margin)
    axes.set_aspect("equal")
    axes.set_xlabel("x [mm]")
    axes.set_ylabel("y [mm] (loading axis)")
    cracks = int(np.unique(faces["crack"]).size)
    axes.set_title(f"Crack faces at the end by opening: {opening.size} faces, {cracks} cracks,\n"
                   f"{np.sum(faces['length_m']) * 1e3:.4g} mm long, largest opening "
                   f"{np.nanmax(value):.3g} {unit}", fontsize=10)
    figure.tight_layout()
    save(figure, path)
    plt.close(figure)


def axial_label(angle):
    """The tick label of a rose diagram's direction `angle` [deg, 0-360): its axial angle in
    (-90, 90] (a direction and its opposite are one), 90 written as +-90."""
    axial = angle if angle < 90 else angle - 180 if angle < 270 else angle - 360
    return "\u00b190\u00b0" if abs(axial) == 90 else f"{axial}\u00b0"


def plot_crack_rose(plt, faces, series, peak, path):
    phi = face_angles_deg(faces)
    weight = faces["length_m"]
    peak_time = series["time_s"][peak]
    at_peak = faces["birth_time_s"] <= peak_time  # NaN birth times: not at the peak
    edges = np.arange(0.0, 180.0 + 0.5 * ROSE_BIN_DEG, ROSE_BIN_DEG)
    panels = [(at_peak, f"at the peak (t = {peak_time * 1e3:.3g} ms, "
                        f"load {abs(series['load_N'][peak]) / 1e3:.3g} kN)"),
              (np.ones_like(at_peak), f"at the end (t = {series['time_s'][-1] * 1e3:.3g} ms)")]
    histograms = []
    for chosen, _ in panels:
        folded = np.mod(phi[chosen], 180.0)
        counts, _ = np.histogram(folded, bins=edges, weights=weight[chosen])
        total = float(np.sum(weight[chosen]))
        histograms.append(100.0 * counts / total if total > 0.0 else counts)
    top = max(float(np.max(h)) for h in histograms) * 1.1 or 1.0
    figure, axes = plt.subplots(1, 2, figsize=(11, 6.2), subplot_kw={"projection": "polar"})
    from matplotlib.ticker import MaxNLocator
    for ax, (chosen, title), histogram in zip(axes, panels, histograms):
        ax.set_theta_zero_location("N")  # 0 = the loading axis, up as in the specimen
        ax.set_theta_direction(1)        # counter-clockwise positive, as inclination_deg
        centres = np.radians(0.5 * (edges[:-1] + edges[1:]))
        for shift in (0.0, np.pi):       # axial data: each face also at phi + 180 deg
            ax.bar(centres + shift, histogram, width=np.radians(ROSE_BIN_DEG), bottom=0.0, color="tab:blue",
                   edgecolor="white", linewidth=0.5, alpha=0.85)
        ax.set_ylim(0.0, top)
        ax.yaxis.set_major_locator(MaxNLocator(4))
        ax.set_thetagrids(range(0, 360, 30), [axial_label(a) for a in range(0, 360, 30)])
        ax.set_rlabel_position(112.5)
        ax.tick_params(axis="y", labelsize=7, labelcolor="0.35")
        count = int(np.count_nonzero(chosen))
        if count:
            mean, coherence = axial_mean_deg(phi[chosen], weight[chosen])
            for direction in (mean, mean + 180.0):
                ax.plot(np.radians([direction, direction]), [0.0, top], color="tab:red", lw=1.2)
            ax.set_title(f"{title}\n{count} faces, {np.sum(weight[chosen]) * 1e3:.4g} mm; axial mean "
                         f"{mean:.3g}\u00b0 (red), coherence {coherence:.2f}", fontsize=9.5, pad=14)
        else:
            ax.set_title(f"{title}\nno face broken yet", fontsize=9.5, pad=14)
    figure.suptitle("Orientation of the crack faces: length-weighted rose diagrams")
    figure.text(0.5, 0.02, "angle of a face to the loading axis y [deg], counter-clockwise positive "
                "(0\u00b0 up = parallel to the load); radius: share of the face length [%] per "
                f"{ROSE_BIN_DEG:g}\u00b0 sector", ha="center", fontsize=9)
    figure.tight_layout(rect=(0.0, 0.05, 1.0, 0.94))
    save(figure, path)
    plt.close(figure)


def crack_length_by_row(faces, time):
    """The total reference length [m] of the faces broken at or before each of the times `time`
    [s] (a face without a birth time, NaN, is never counted)."""
    birth = faces["birth_time_s"]
    known = np.isfinite(birth)
    order = np.argsort(birth[known], kind="stable")
    cumulative = np.concatenate([[0.0], np.cumsum(reference_lengths(faces)[known][order])])
    return cumulative[np.searchsorted(birth[known][order], time, side="right")]


def plot_crack_length_load(plt, faces, series, peak, peak_load, path):
    length = crack_length_by_row(faces, series["time_s"]) * 1e3  # [mm]
    load = np.abs(series["load_N"])
    figure, (by_load, by_fraction) = plt.subplots(1, 2, figsize=(11, 4.5))
    pre, post = slice(0, peak + 1), slice(peak, None)
    for ax, x, label in ((by_load, load / 1e3, "load [kN]"), (by_fraction, load / peak_load, "load / peak load [-]")):
        ax.plot(x[pre], length[pre], color="tab:blue", lw=1.5, label="pre-peak")
        ax.plot(x[post], length[post], color="tab:orange", lw=1.5, ls="--", label="post-peak")
        ax.plot([x[peak]], [length[peak]], "o", color="tab:red", label=f"peak: {length[peak]:.3g} mm of cracks")
        ax.set_xlabel(label)
        ax.set_ylabel("total crack length [mm]")
        ax.set_xlim(left=0.0)
        ax.set_ylim(bottom=0.0)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="best")
    by_fraction.set_xlim(0.0, 1.02)
    by_load.set_title("against load")
    by_fraction.set_title("against load fraction")
    figure.suptitle("Total crack length: reference length of the faces broken up to each row")
    figure.tight_layout()
    save(figure, path)
    plt.close(figure)


def read_events(run_dir, series):
    """events.csv as columns (source_type as an array of words), or None: without the series' AE
    channels (a run directory written before them) silently, without the file with a note on stderr."""
    if "ae_events" not in series or "b_value" not in series:
        return None
    path = os.path.join(run_dir, "events.csv")
    if not os.path.isfile(path):
        print(f"plot_run.py: note: {path} missing, the acoustic-emission pictures are skipped", file=sys.stderr)
        return None
    return read_table(path, EVENT_COLUMNS, text=("source_type",))


def aki_b(magnitudes):
    """(b, M_c, N): Aki's b with Utsu's correction above the maximum-curvature M_c (docs/emission.md)."""
    finite = magnitudes[np.isfinite(magnitudes)]
    if finite.size < 2:
        return float("nan"), float("nan"), 0
    bins = np.rint(finite / MAGNITUDE_BIN).astype(int)
    values, counts = np.unique(bins, return_counts=True)
    complete = values[int(np.argmax(counts))]
    above = bins[bins >= complete] * MAGNITUDE_BIN
    completeness = complete * MAGNITUDE_BIN
    if above.size < 2:
        return float("nan"), completeness, int(above.size)
    return float(np.log10(np.e) / (above.mean() - (completeness - MAGNITUDE_BIN / 2))), completeness, int(above.size)


def plot_ae_map(plt, events, faces, path):
    from matplotlib.collections import LineCollection
    figure, axes = plt.subplots(figsize=(6.5, 5.5))
    if faces is not None and faces["x0_m"].size:
        segments = np.stack([np.column_stack([faces["x0_m"], faces["y0_m"]]),
                             np.column_stack([faces["x1_m"], faces["y1_m"]])], axis=1) * 1e3
        axes.add_collection(LineCollection(segments, colors="0.55", linewidth=0.8, zorder=1))
    magnitude = events["magnitude"]
    finite = magnitude[np.isfinite(magnitude)]
    low = float(finite.min()) if finite.size else 0.0
    size = 6.0 + 40.0 * (np.where(np.isfinite(magnitude), magnitude, low) - low) / max(float(np.ptp(finite)) if finite.size else 1.0, 1e-9)
    points = axes.scatter(events["x_m"] * 1e3, events["y_m"] * 1e3, c=events["time_s"] * 1e3, s=size, cmap="viridis",
                          edgecolors="none", alpha=0.85, zorder=2)
    figure.colorbar(points, ax=axes).set_label("time of the event [ms]")
    axes.set_aspect("equal")
    axes.autoscale()
    axes.set_xlabel("x [mm]")
    axes.set_ylabel("y [mm] (loading axis)")
    kinds = {kind: int(np.sum(events["source_type"] == kind)) for kind in ("tensile", "mixed", "shear")}
    axes.set_title(f"{events['id'].size} AE events over the crack faces at the end (size: magnitude)\n"
                   f"tensile {kinds['tensile']}, mixed {kinds['mixed']}, shear {kinds['shear']}", fontsize=10)
    figure.tight_layout()
    save(figure, path)
    plt.close(figure)


def plot_ae_load(plt, series, peak, path):
    travel = series["displacement_m"] * 1e3
    load = series["load_N"] / 1e3
    figure, (top, bottom) = plt.subplots(2, 1, figsize=(6.5, 6.5), sharex=True)
    top.plot(travel, load, color="tab:blue", lw=1.5, label="load")
    top.plot([travel[peak]], [load[peak]], "o", color="tab:red", label=f"peak {load[peak]:.3g} kN")
    top.set_ylabel("load [kN]")
    events_axes = top.twinx()
    events_axes.plot(travel, series["ae_events"], color="tab:orange", lw=1.5, label="AE events (cumulative)")
    events_axes.set_ylabel("AE events (cumulative)")
    handles = top.get_legend_handles_labels()[0] + events_axes.get_legend_handles_labels()[0]
    top.legend(handles, [h.get_label() for h in handles], loc="upper left", fontsize=8)
    top.grid(True, alpha=0.3)
    top.set_title("Acoustic emission against the loading")
    bottom.plot(travel, series["b_value"], color="tab:green", lw=1.5)
    if not np.any(np.isfinite(series["b_value"])):
        bottom.text(0.5, 0.5, "no b-value: fewer closed events than emission.b_window", transform=bottom.transAxes,
                    ha="center", va="center", color="0.4")
    bottom.axvline(travel[peak], color="tab:red", lw=0.8, ls="--", label="peak")
    bottom.set_xlabel("travel of the moving body [mm]")
    bottom.set_ylabel("b-value (last closed events)")
    bottom.grid(True, alpha=0.3)
    bottom.legend(loc="best", fontsize=8)
    figure.tight_layout()
    save(figure, path)
    plt.close(figure)


def plot_magnitude_frequency(plt, events, path):
    magnitude = events["magnitude"]
    finite = np.sort(magnitude[np.isfinite(magnitude)])
    figure, axes = plt.subplots(figsize=(6, 4.5))
    if finite.size:
        bins = np.rint(finite / MAGNITUDE_BIN).astype(int)
        values, counts = np.unique(bins, return_counts=True)
        centres = values * MAGNITUDE_BIN
        cumulative = np.cumsum(counts[::-1])[::-1]
        axes.semilogy(centres, cumulative, "o", color="tab:blue", ms=4, label="N(>= M)")
        axes.semilogy(centres, counts, "s", color="tab:gray", ms=3, label="per bin of 0.1")
        b, completeness, count = aki_b(finite)
        if np.isfinite(b):
            line = np.linspace(completeness, centres.max(), 20)
            axes.semilogy(line, count * 10.0 ** (-b * (line - completeness)), color="tab:red",
                          label=f"Aki b = {b:.2f} +- {b / np.sqrt(count):.2f} (M_c = {completeness:.1f}, N = {count})")
            axes.axvline(completeness, color="tab:red", lw=0.6, ls=":")
    axes.set_xlabel("magnitude M_w")
    axes.set_ylabel("number of events")
    axes.set_title(f"Magnitude-frequency distribution ({finite.size} events)")
    axes.grid(True, which="both", alpha=0.3)
    axes.legend(loc="best", fontsize=8)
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
    if "path_segment" in series and "path_direction" in series:
        plot_cyclic(plt, series, read_summary(run_dir), test_kind(run_dir),
                    os.path.join(pictures, "cyclic_load_displacement.png"))
    plot_damage(plt, series, breaks, peak, peak_load, os.path.join(pictures, "damage.png"))
    try:
        faces = read_faces(run_dir)
    except InputError as error:
        print(f"plot_run.py: {error}", file=sys.stderr)
        return 2
    if faces is not None:
        plot_crack_opening(plt, faces, run_dir, os.path.join(pictures, "crack_opening.png"))
        plot_crack_rose(plt, faces, series, peak, os.path.join(pictures, "crack_rose.png"))
        plot_crack_length_load(plt, faces, series, peak, peak_load, os.path.join(pictures, "crack_length_load.png"))
    try:
        events = read_events(run_dir, series)
    except InputError as error:
        print(f"plot_run.py: {error}", file=sys.stderr)
        return 2
    if events is not None:
        plot_ae_map(plt, events, faces, os.path.join(pictures, "ae_events_map.png"))
        plot_ae_load(plt, series, peak, os.path.join(pictures, "ae_load.png"))
        plot_magnitude_frequency(plt, events, os.path.join(pictures, "magnitude_frequency.png"))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
