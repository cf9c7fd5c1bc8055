#!/usr/bin/python3
"""The mesostructure's validation (scripts/validate --suite mesostructure; docs/validation.md,
"The mesostructured concrete beside the homogeneous lattice").

Two materials side by side, one material for all tests each, on the same specimens (the
particle size of the material file, 2 mm for examples/concrete.toml):

  homogeneous   the default material, no [mesostructure]
  concrete      the [material], [bonds] and [mesostructure] sections of the material file
                (default examples/concrete.toml)

and per material the cases (each an example of examples/ with the material overlaid by --set):

  compression, compression_s2 .. _s5   examples/quick.toml: the paper's 10 cm cube, seeds 1-5
                                       (specimen, aggregates and strength multipliers alike)
  friction_low, friction_high          the cube, seed 1, platen friction 0.02 and 0.6 with the
                                       platens' tangential springs (k_s = 7.5e9 Pa)
  brazilian, bending, tension,         the laboratory's other tests (scripts/validation_lab.py);
  biaxial_0.0, _0.5, _1.0              the biaxial ones end at 1 mm of platen travel (1 % strain)

A material's directory holds cases/NAME like scripts/validation_lab.py's, so that its verdicts
apply as they are (f_c is the seed-1 cube's). points(dir) adds the compression points of issue 20:

  broken share at 30 / 50 / 70 %  of the bonds broken by the peak, the share broken when the load
                                  first reached that fraction of the peak (laboratory: stable
                                  micro-cracking from 30-50 % of f_c, Hsu et al. 1963, Newman
                                  1966); verdict: at least 1 % by 50 % and 5 % by 70 % (30 %:
                                  shown, no verdict)
  ratio departure                 the load fraction on the rising branch where the strain ratio
                                  first leaves its elastic value (20-40 % of the peak) by more
                                  than 10 % (paper Fig. 4, Schlueter 1987: about 0.8; band 0.7-0.9)
  friction strength ratio         f_c(mu 0.6) / f_c(mu 0.02) (laboratory 1.1-1.3, RILEM TC 148-SSC)
  friction failure modes          the crack analysis's failure_mode (docs/cracks.md): axial_splitting
                                  at 0.02 and cone at 0.6 expected
  seed scatter                    the coefficient of variation of the five cubes' strength (a few
                                  per cent: band 0-5 %)

crack_pictures(dir, image) draws the crack pattern of the seed-1 cube at 50, 80 and 100 % of the
peak on the rising branch and at collapse: the specimen's particles by phase (specimen.vtp and the
phase field of particles_final.vtp, read by VTK), each bond broken by then as a short stroke across
it at its midpoint (breaks.csv), coloured by its phase pair.
"""
import csv
import json
import math
import os
import tomllib

import validation_lab
import validation_metrics

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PLATEN_SHEAR_STIFFNESS = 7.5e9  # Pa, as the compression suite's friction cases
SEEDS = 5
BIAXIAL_TRAVEL = "run.max_displacement=0.001"  # m
MATERIALS = ("homogeneous", "concrete")


def material_sets(material_file, material):
    """The --set overlay of a material: the particle size (and disorder) of the material file for
    both, its [material], [bonds] and [mesostructure] sections for the concrete."""
    with open(material_file, "rb") as stream:
        config = tomllib.load(stream)
    sets = [f"specimen.{key}={config['specimen'][key]!r}" for key in ("particle_size", "disorder")
            if key in config.get("specimen", {})]
    if material == "concrete":
        for section in ("material", "bonds", "mesostructure"):
            for key, value in config.get(section, {}).items():
                text = f'"{value}"' if isinstance(value, str) else (str(value).lower() if isinstance(value, bool) else repr(value))
                sets.append(f"{section}.{key}={text}")
    return sets


def cases():
    """The cases of one material (validation_lab's form: name, example, sets)."""
    def seeded(k):
        return [f"specimen.seed={k}", f"mesostructure.seed={k}", f"mesostructure.strength_seed={k}"]
    out = [{"name": "compression" if k == 1 else f"compression_s{k}", "example": "quick.toml", "sets": seeded(k)}
           for k in range(1, SEEDS + 1)]
    for level, mu in (("low", 0.02), ("high", 0.6)):
        out.append({"name": f"friction_{level}", "example": "quick.toml",
                    "sets": seeded(1) + [f"loading.platen_friction={mu}",
                                         f"loading.platen_shear_stiffness={PLATEN_SHEAR_STIFFNESS!r}"]})
    # The biaxial cases end at 1 mm of platen travel (1 % strain, five times the uniaxial strain at
    # the peak) instead of the example's 3 mm: under confinement the lattice's load may still rise
    # there, and the last 2 mm would cost three times the run.
    for c in validation_lab.CASES:
        if c["name"] == "compression":
            continue
        extra = [BIAXIAL_TRAVEL] if c["name"].startswith("biaxial") else []
        out.append(dict(c, sets=c["sets"] + extra))
    return out


_summary = validation_lab.summary_of  # the summary.json of case `name` under a material's directory


def rising_rows(series):
    """(rows of the rising branch up to the peak, the peak load)."""
    load = series["load_N"]
    peak_row = max(range(len(load)), key=lambda r: load[r])
    return range(peak_row + 1), load[peak_row]


def first_step_at(series, fraction):
    """The step of the first row whose load reaches `fraction` of the peak (rising branch)."""
    rows, peak = rising_rows(series)
    for r in rows:
        if series["load_N"][r] >= fraction * peak:
            return series["step"][r]
    return None


def compression_metrics(run_dir):
    """Issue 20's compression numbers of one run: broken shares, the ratio's departure, and the
    validation metrics (validation_metrics.metrics)."""
    m = validation_metrics.metrics(run_dir)
    series = validation_metrics.read_csv(os.path.join(run_dir, "series.csv"))
    breaks = validation_metrics.read_csv(os.path.join(run_dir, "breaks.csv"))
    steps = breaks.get("step", [])
    peak_step = first_step_at(series, 1.0)
    at_peak = sum(1 for s in steps if s <= peak_step)
    for fraction in (0.3, 0.5, 0.7):
        step = first_step_at(series, fraction)
        m[f"broken_share_{int(100 * fraction)}"] = (sum(1 for s in steps if s <= step) / at_peak) if at_peak else 0.0
    m["broken_at_peak"] = at_peak
    rows, peak = rising_rows(series)
    load, ratio = series["load_N"], series["strain_ratio"]
    departure = None
    for r in rows:
        if load[r] >= 0.2 * peak and math.isfinite(ratio[r]) and abs(ratio[r] / m["ratio_ref"] - 1.0) > 0.1:
            departure = max(load[q] for q in rows if q <= r) / peak
            break
    m["ratio_departure"] = departure
    return m


_point = validation_lab._point  # one laboratory point with its verdict


def points(material_dir):
    """The laboratory points of one material: issue 20's compression points, then the other
    tests' (validation_lab.verdicts)."""
    out = []
    run = os.path.join(material_dir, "cases", "compression")
    if _summary(material_dir, "compression"):
        m = compression_metrics(run)
        # At 30 % informative only (micro-cracking may or may not have begun); by 50 % it has
        # (at least 1 % of the peak's), by 70 % it grows (at least 5 %).
        for fraction, band in ((30, None), (50, (0.01, 1.0)), (70, (0.05, 1.0))):
            point = _point(f"broken share of the peak's at {fraction} % of the peak", m[f"broken_share_{fraction}"],
                           {30: 0.01, 50: 0.05, 70: 0.2}[fraction], band or (0.0, 1.0),
                           "micro-cracking from 30-50 % of f_c (Hsu et al. 1963; Newman 1966)")
            if band is None:
                point["verdict"] = "-"
            out.append(point)
        departure = m["ratio_departure"]
        out.append(_point("strain ratio leaves its elastic value by 10 % at load / peak",
                          departure if departure is not None else float("nan"), 0.8, (0.7, 0.9),
                          "paper Fig. 4; Schlueter 1987: about 0.8 (nan: not before the peak)"))
    low, high = _summary(material_dir, "friction_low"), _summary(material_dir, "friction_high")
    if low and high:
        out.append(_point("f_c (platen friction 0.6) / f_c (0.02)", high["strength_Pa"] / low["strength_Pa"], 1.2,
                          (1.1, 1.3), "cubes under dry vs greased platens 10-30 % stronger (RILEM TC 148-SSC)"))
        for name, summary, expected in (("0.02", low, "axial_splitting"), ("0.6", high, "cone")):
            mode = summary.get("failure_mode")
            out.append({"point": f"failure mode at platen friction {name}", "measured": mode, "expected": expected,
                        "band_low": None, "band_high": None, "unit": "", "source": "RILEM TC 148-SSC 1997",
                        "verdict": "within" if mode == expected else "miss"})
    peaks = [s["strength_Pa"] / 1e6 for s in (_summary(material_dir, c["name"]) for c in cases()
                                             if c["name"].startswith("compression")) if s]
    if len(peaks) >= 2:
        mean = sum(peaks) / len(peaks)
        std = math.sqrt(sum((p - mean) ** 2 for p in peaks) / (len(peaks) - 1))
        out.append(_point(f"coefficient of variation of f_c over {len(peaks)} seeds", std / mean, 0.03, (0.0, 0.05),
                          "laboratory series: a few per cent (paper section 3)"))
    return out + validation_lab.verdicts(material_dir)


def write(all_points, out_dir):
    """DIR/mesostructure.json and .csv (one row per point and material), DIR/mesostructure.md (the
    side-by-side table); the table printed."""
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, "mesostructure.json"), "w") as stream:
        json.dump(all_points, stream, indent=2)
    names = ["material", "point", "measured", "expected", "band_low", "band_high", "unit", "verdict", "source"]
    with open(os.path.join(out_dir, "mesostructure.csv"), "w", newline="") as stream:
        writer = csv.DictWriter(stream, fieldnames=names)
        writer.writeheader()
        for material, rows in all_points.items():
            for p in rows:
                writer.writerow(dict(p, material=material))
    # The side-by-side table in Markdown (docs/validation.md quotes it).
    def cell(p):
        if p is None:
            return "-"
        value = p["measured"] if isinstance(p["measured"], str) else f"{p['measured']:.3g}"
        return f"{value} ({p['verdict']})" if p["verdict"] != "-" else value
    keys = []
    for rows in all_points.values():
        keys += [p["point"] for p in rows if p["point"] not in keys]
    lines = ["| point | " + " | ".join(all_points) + " | laboratory | source |", "|---" * (len(all_points) + 3) + "|"]
    for key in keys:
        found = [next((p for p in rows if p["point"] == key), None) for rows in all_points.values()]
        ref = next(p for p in found if p)
        band = ref["expected"] if ref["band_low"] is None else f"{ref['expected']:.3g} ({ref['band_low']:.3g}-{ref['band_high']:.3g})"
        lines.append(f"| {key} | " + " | ".join(cell(p) for p in found) + f" | {band} | {ref['source']} |")
    with open(os.path.join(out_dir, "mesostructure.md"), "w") as stream:
        stream.write("\n".join(lines) + "\n")
    print(f"\n{'point':62s} " + " ".join(f"{m:>16s}" for m in all_points))
    for key in keys:
        cells = []
        for rows in all_points.values():
            p = next((p for p in rows if p["point"] == key), None)
            value = "" if p is None else (p["measured"] if isinstance(p["measured"], str) else f"{p['measured']:.3g}")
            cells.append(f"{value + (' ' + p['verdict'] if p else ''):>16s}")
        print(f"{key:62s} " + " ".join(cells))


PAIR_COLOURS = {0: ("tab:red", "mortar-mortar"), 1: ("tab:orange", "interface"), 2: ("tab:blue", "aggregate")}


def _specimen_polygons(run_dir):
    """The particles' initial polygons (vtk/specimen.vtp) and phases (vtk/particles_final.vtp's
    phase field, all 0 without it), read by VTK."""
    import vtk
    from vtk.util.numpy_support import vtk_to_numpy

    def read(name):
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(os.path.join(run_dir, "vtk", name))
        reader.Update()
        return reader.GetOutput()
    data = read("specimen.vtp")
    polygons = []
    for i in range(data.GetNumberOfCells()):
        cell = data.GetCell(i)
        if cell.GetCellType() in (vtk.VTK_POLYGON, vtk.VTK_TRIANGLE, vtk.VTK_QUAD):
            polygons.append([data.GetPoint(cell.GetPointId(k))[:2] for k in range(cell.GetNumberOfPoints())])
    phase = [0] * len(polygons)
    final = os.path.join(run_dir, "vtk", "particles_final.vtp")
    if os.path.isfile(final):
        field = read("particles_final.vtp").GetCellData().GetArray("phase")
        if field is not None:
            phase = [int(v) for v in vtk_to_numpy(field)]
    return polygons, phase


def crack_pictures(material_dirs, image_path):
    """The seed-1 cube of each material at 50, 80, 100 % of the peak (rising branch) and at
    collapse, one row per material."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import LineCollection, PolyCollection

    rows = [(m, d) for m, d in material_dirs
            if _summary(d, "compression") and os.path.isfile(os.path.join(d, "cases", "compression", "vtk", "specimen.vtp"))]
    if not rows:
        return
    stages = [(0.5, "50 % of the peak"), (0.8, "80 %"), (1.0, "the peak"), (None, "collapse")]
    fig, axes = plt.subplots(len(rows), len(stages), figsize=(4.2 * len(stages), 4.5 * len(rows)), squeeze=False)
    for row, (material, material_dir) in enumerate(rows):
        run = os.path.join(material_dir, "cases", "compression")
        polygons, phase = _specimen_polygons(run)
        series = validation_metrics.read_csv(os.path.join(run, "series.csv"))
        breaks = validation_metrics.read_csv(os.path.join(run, "breaks.csv"))
        size = _summary(material_dir, "compression")["config"]["specimen"]["particle_size"]
        fills = ["#d8cdb8" if p == 1 else "#f2f2f2" for p in phase]
        for col, (fraction, title) in enumerate(stages):
            ax = axes[row][col]
            ax.add_collection(PolyCollection(polygons, facecolors=fills, edgecolors="#bbbbbb", linewidths=0.15))
            last = first_step_at(series, fraction) if fraction else float("inf")
            by_pair = {}
            for k, step in enumerate(breaks.get("step", [])):
                if step > last:
                    continue
                x, y, angle = breaks["x_m"][k], breaks["y_m"][k], breaks["angle_rad"][k]
                # a stroke across the bond: the crack face at its midpoint
                dx, dy = -0.5 * size * math.sin(angle), 0.5 * size * math.cos(angle)
                pair = int(breaks["phase_pair"][k]) if "phase_pair" in breaks else 0
                by_pair.setdefault(pair, []).append([(x - dx, y - dy), (x + dx, y + dy)])
            count = 0
            for pair, segments in sorted(by_pair.items()):
                colour, label = PAIR_COLOURS[pair]
                ax.add_collection(LineCollection(segments, colors=colour, linewidths=1.0, label=label))
                count += len(segments)
            ax.autoscale_view()
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            ax.set_title(f"{material}: {title} ({count} broken)", fontsize=9)
            if col == 0 and by_pair:
                ax.legend(fontsize=7, loc="lower left")
    fig.suptitle("crack patterns of the paper's cube, seed 1 (beige: aggregate)")
    validation_lab._save(plt, fig, image_path)


def plot(all_points, material_dirs, image_dir):
    """mesostructure.png: measured / expected per point and material (numeric points); the crack
    patterns (crack_pictures); the stress-strain and strain-ratio curves of the two cubes."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(image_dir, exist_ok=True)
    keys = []
    for rows in all_points.values():
        keys += [p["point"] for p in rows if p["point"] not in keys and not isinstance(p["measured"], str)
                 and p["expected"]]
    fig, ax = plt.subplots(figsize=(9, 0.42 * len(keys) + 1.6))
    markers = {"homogeneous": ("s", -0.15), "concrete": ("o", 0.15)}
    for k, key in enumerate(keys):
        for material, rows in all_points.items():
            p = next((p for p in rows if p["point"] == key), None)
            if p is None or p["measured"] is None or not math.isfinite(p["measured"]):
                continue
            marker, shift = markers.get(material, ("^", 0.0))
            if material == "concrete":
                ax.fill_betweenx([k - 0.35, k + 0.35], max(p["band_low"] / p["expected"], 1e-3),
                                 p["band_high"] / p["expected"], color="0.88")
            value = max(p["measured"] / p["expected"], 1e-3)
            colour = {"within": "tab:green", "miss": "tab:red"}.get(p["verdict"], "0.5")  # "-": no verdict
            ax.plot([value], [k + shift], marker, color=colour,
                    mfc="none" if material == "homogeneous" else None)
            ax.annotate(f"{p['measured']:.3g}", (value, k + shift), textcoords="offset points", xytext=(5, -3), fontsize=7)
    ax.axvline(1.0, color="0.4", lw=0.8)
    ax.set_xscale("log")
    ax.set_yticks(range(len(keys)))
    ax.set_yticklabels(keys, fontsize=7)
    ax.invert_yaxis()
    ax.set_xlabel("measured / laboratory (log; grey: the band)\nopen squares homogeneous, dots concrete; "
                  "green within, red a miss, grey no verdict")
    ax.set_title("homogeneous lattice and mesostructured concrete in the laboratory's tests")
    validation_lab._save(plt, fig, os.path.join(image_dir, "mesostructure.png"))

    crack_pictures(material_dirs, os.path.join(image_dir, "mesostructure_cracks.png"))

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for material, material_dir in material_dirs:
        run = os.path.join(material_dir, "cases", "compression")
        if not _summary(material_dir, "compression"):
            continue
        s = validation_metrics.read_csv(os.path.join(run, "series.csv"))
        axes[0].plot([-1000 * v for v in s["strain_long"]], [v / 1e6 for v in s["stress_Pa"]], label=material)
        rows, peak = rising_rows(s)
        axes[1].plot([s["load_N"][r] / peak for r in rows], [s["strain_ratio"][r] for r in rows], label=material)
    axes[0].set_xlabel("longitudinal strain [per mille]")
    axes[0].set_ylabel("stress [MPa]")
    axes[0].legend(fontsize=8)
    axes[0].set_title("the cube, seed 1")
    axes[1].axvline(0.8, color="0.5", lw=0.8, ls=":")
    axes[1].set_ylim(0, 0.6)
    axes[1].set_xlabel("load / peak load (rising branch)")
    axes[1].set_ylabel("-lateral / longitudinal strain")
    axes[1].legend(fontsize=8)
    axes[1].set_title("strain ratio before the peak")
    validation_lab._save(plt, fig, os.path.join(image_dir, "mesostructure_curves.png"))
