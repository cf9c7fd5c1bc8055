#!/usr/bin/python3
"""The 3D validation (scripts/validate --suite 3d; docs/validation.md, "The 3D concrete in the
laboratory's tests").

One material for all: the [material] and [bonds] sections and the specimen's particle size and
disorder of --material3d (default examples/concrete3d.toml) are overlaid on every case; the cases
set only their specimen, platens and loading (the 3D examples of examples/ at the material's
particle size). One thread per run, --jobs runs at a time.

  cube_greased_sK   examples/cube3d.toml, brush platens (friction 0.02), seeds 1-5
  cube_dry_sK       the same, dry steel platens (friction 0.6), seeds 1-5
  cylinder_dry_sK   examples/cylinder3d.toml at 100 x 200 mm, dry platens, 1 m/s (5 / s), seeds 1-3
  tension           a prism 100 x 200 x 100 mm between glued grips 2 a deep, 0.1 m/s
  brazilian         examples/brazilian3d.toml (D 100 mm, L 50 mm, strips 10 mm, 0.5 m/s)
  bending           examples/bending3d.toml as a beam of 100 x 100 x 400 mm, span 320 mm, notch
                    20 mm (RILEM TC 50-FMC's proportions), 0.25 m/s: G_F
  triaxial_0.1      examples/triaxial3d.toml at a confining pressure of 0.1 f_c (f_c of
  triaxial_0.2        cube_greased_s1, the same platens), and 0.2 f_c
  biaxial_0.5       examples/triaxial3d.toml as test.kind = "biaxial", sigma_x / sigma_y = 0.5
  biaxial_1.0       the same, equal biaxial; the z faces free
--quick: seed 1 only, no cylinder, triaxial at 0.1 f_c and equal biaxial only (a few minutes).
The platens' tangential springs are k_s = 7.5e9 Pa in every case (the plane friction study's).

points(out_dir) compares them with the laboratory, one point each (measured, expected, the band
its source allows, the verdict "within" or "miss"); a point whose cases have not run is left out:

  f_c                        30-45 MPa (a normal concrete; the greased cubes' mean)
  CoV of f_c                 at most 5 % over the seeds (greased, dry; two seeds or more)
  f_c dry / greased          1.1-1.3 (RILEM TC 148-SSC: the platens' restraint)
  strain at peak             1.8-2.8 per mille (fib MC2010 Table 5.1-8, eps_c1), greased mean
  elastic strain ratio       0.15-0.22, greased mean
  strain ratio 80 % / 40 %   flat to about 80 % of the peak: the ratio at 80 % of the peak over
                             the ratio at 40 %, band 0.95-1.05 (greased mean)
  micro-cracking onset       the first bond on the failure surface (damaged_bonds > 0), as a share
                             of the peak stress: 0.3-0.5 (greased mean)
  steep broken faces         greased: the share of the broken face area within 30 degrees of the
                             load axis above the lattice's own share by at least 0.05 (axial
                             splitting); measured on the last VTK frame (crack_orientation3d)
  cylinder / cube            about 0.8 (fib MC2010: C30/37), band 0.75-0.85 (dry platens)
  f_t / f_c                  0.07-0.10
  f_t / f_ct,sp              0.9 (EN 1992-1-1 3.1.2 (8)), band 0.8-1.0
  G_F                        73 f_cm^0.18 N/m (fib MC2010 5.1-9), band +-30 %
  k at 0.1 f_c, 0.2 f_c      (f - f_c) / p, p the held lateral stress at the peak (mean of x and
                             z): about 4 (Richart et al. 1928: 4.1), band 3-5; a run that ends
                             at the strain limit (1 %) has peaked where its stress has fallen 5 %
                             below its largest row by then (confined_peak), else its stresses at
                             the end give a lower bound
  f_c (alpha) / f_c          Kupfer & Gerstle 1973 (1 + 3.65 alpha) / (1 + alpha)^2: 1.25 at 0.5,
                             1.16 at 1; band +-10 %
  biaxial splitting          the share of the broken face area whose normal lies within 30 degrees
                             of z (faces parallel to the plate's free faces) above the lattice's
                             own share by at least 0.05 (Kupfer et al. 1969: the plates split
                             parallel to their free faces), on the last VTK frame
  the wall time of every case and the suite's sum.
"""
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import time
import tomllib

import validation_lab

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SEEDS = 5
CYLINDER_SEEDS = 3
GREASED, DRY = 0.02, 0.6
PLATEN_SHEAR_STIFFNESS = 7.5e9  # Pa
ROWS_EVERY = 25  # steps per series row: about 80 rows to the cube's peak, 20 in the elastic fit's window
FINISHED = ("collapse", "max_displacement", "max_steps", "separated", "no_peak_by_max_strain")
KUPFER = {"0.5": (1.0 + 3.65 * 0.5) / 1.5 ** 2, "1.0": (1.0 + 3.65) / 4.0}


def material_sets(material_file):
    """The --set overlay of a 3D material: specimen.particle_size and disorder, [material], [bonds]."""
    with open(material_file, "rb") as stream:
        config = tomllib.load(stream)
    if config.get("specimen", {}).get("dimensions") != 3:
        raise SystemExit(f"scripts/validate: {material_file}: specimen.dimensions = 3 expected (a 3D material)")
    sets = [f"specimen.{key}={config['specimen'][key]!r}" for key in ("particle_size", "disorder")
            if key in config["specimen"]]
    for section in ("material", "bonds"):
        for key, value in config.get(section, {}).items():
            text = f'"{value}"' if isinstance(value, str) else (str(value).lower() if isinstance(value, bool) else repr(value))
            sets.append(f"{section}.{key}={text}")
    return sets


def _platens(friction):
    return [f"loading.platen_friction={friction}", f"loading.platen_shear_stiffness={PLATEN_SHEAR_STIFFNESS!r}"]


def cases(quick):
    """The cases that need no other case's result (name, example, sets)."""
    seeds = [1] if quick else list(range(1, SEEDS + 1))
    last_frame = ["output.vtk_every=100000"]  # the last frame only: the broken faces' orientation
    out = []
    for k in seeds:
        out.append({"name": f"cube_greased_s{k}", "example": "cube3d.toml",
                    "sets": [f"specimen.seed={k}"] + _platens(GREASED) + last_frame})
    for k in seeds:
        out.append({"name": f"cube_dry_s{k}", "example": "cube3d.toml",
                    "sets": [f"specimen.seed={k}"] + _platens(DRY) + last_frame})
    if not quick:
        for k in range(1, CYLINDER_SEEDS + 1):
            out.append({"name": f"cylinder_dry_s{k}", "example": "cylinder3d.toml",
                        "sets": [f"specimen.seed={k}", "specimen.diameter=0.1", "specimen.height=0.2",
                                 "loading.velocity=1.0", "run.max_displacement=0.0012"] + _platens(DRY)})
    # The tension test at 0.1 m/s: a grip started at v sends a stress wave of rho c v into the
    # prism it is glued to (2400 kg/m^3, c = sqrt(E / rho) about 4 km/s: 1 MPa at 0.1 m/s, 16 MPa
    # at 1.5 m/s), which must stay well below the tensile strength. The strips and platens press
    # through their contacts, whose stiffness ramps the load up.
    out.append({"name": "tension", "example": "tension3d.toml",
                "sets": ["specimen.width=0.1", "specimen.depth=0.1", "specimen.height=0.2", "loading.velocity=0.1",
                         "run.max_displacement=0.0001", "loading.grip_length=0.0"]})
    out.append({"name": "brazilian", "example": "brazilian3d.toml", "sets": []})
    # The notched beam of RILEM TC 50-FMC's proportions at the material's cells: h = b = 100 mm
    # (8 cells), L = 4 h, S = 3.2 h, a0 = h / 5, the slot one cell wide; the nose at 0.25 m/s.
    out.append({"name": "bending", "example": "bending3d.toml",
                "sets": ["specimen.width=0.4", "specimen.height=0.1", "specimen.depth=0.1", "specimen.notch_depth=0.02",
                         "specimen.notch_width=0.0125", "loading.span=0.32", "loading.velocity=0.25",
                         "run.max_displacement=0.001"]})
    out.append({"name": "biaxial_1.0", "example": "triaxial3d.toml",
                "sets": ['test.kind="biaxial"', "loading.lateral_pressure=0", "loading.stress_ratio=1.0"]
                + _platens(GREASED) + last_frame})
    if not quick:
        out.append({"name": "biaxial_0.5", "example": "triaxial3d.toml",
                    "sets": ['test.kind="biaxial"', "loading.lateral_pressure=0", "loading.stress_ratio=0.5"]
                    + _platens(GREASED) + last_frame})
    return out


def confined_cases(quick, strength):
    """The triaxial cases at fractions of the uniaxial strength `strength` [Pa] (cube_greased_s1)."""
    fractions = ["0.1"] if quick else ["0.1", "0.2"]
    return [{"name": f"triaxial_{f}", "example": "triaxial3d.toml",
             "sets": [f"loading.lateral_pressure={float(f) * strength!r}"] + _platens(GREASED)} for f in fractions]


def command(binary, case, run_dir, material, verb="run"):
    """`polycrack run` of a case (or `polycrack check` of its config with verb "check")."""
    line = [binary, verb, os.path.join(ROOT, "examples", case["example"])]
    if verb == "run":
        line += ["--out", run_dir, "--threads", "1", "--quiet", "--no-plots"]
    line += ["--set", "output.vtk_every=0", "--set", f"output.every={ROWS_EVERY}"]
    for s in list(material) + case["sets"]:
        line += ["--set", s]
    return line


def check_suite(binary, material_file, quick):
    """`polycrack check` of every case's config with the material (the confined ones at a pressure
    of 1 MPa): the first refusal ends the suite before anything runs, with polycrack's line."""
    material = material_sets(material_file)
    for case in cases(quick) + confined_cases(quick, 1e7):
        result = subprocess.run(command(binary, case, "", material, "check"), capture_output=True, text=True)
        if result.returncode != 0:
            lines = result.stderr.strip().splitlines()
            raise SystemExit(f"scripts/validate: 3d/{case['name']} with {material_file}: "
                             + (lines[-1] if lines else f"refused (exit {result.returncode})"))


def summary_of(out_dir, name):
    path = os.path.join(out_dir, "cases", name, "summary.json")
    if not os.path.isfile(path):
        return None
    try:
        with open(path) as stream:
            s = json.load(stream)
    except (OSError, ValueError):
        return None
    return s if s.get("end_reason") in FINISHED else None


def run_one(binary, case, out_dir, material):
    """Runs a case unless it has finished; its wall time goes to validate_times.json."""
    import shutil
    run_dir = os.path.join(out_dir, "cases", case["name"])
    if summary_of(out_dir, case["name"]):
        print(f"3d/{case['name']}: done before, skipped", flush=True)
        return
    if os.path.isdir(run_dir):
        shutil.rmtree(run_dir)
    print(f"3d/{case['name']}: run (examples/{case['example']} {' '.join(case['sets'])}) ...", flush=True)
    start = time.monotonic()
    status = subprocess.call(command(binary, case, run_dir, material))
    elapsed = time.monotonic() - start
    if os.path.isdir(run_dir):
        with open(os.path.join(run_dir, "validate_times.json"), "w") as stream:
            json.dump({"wall_s": elapsed}, stream)
    print(f"3d/{case['name']}: exit {status}, {elapsed:.0f} s wall", flush=True)
    if status != 0:
        raise SystemExit(f"scripts/validate: 3d/{case['name']} failed (exit {status}); see {run_dir}")


def run_suite(binary, out_dir, material_file, quick, jobs, only=None):
    import concurrent.futures
    check_suite(binary, material_file, quick)
    material = material_sets(material_file)
    os.makedirs(out_dir, exist_ok=True)

    def selected(batch):
        return [c for c in batch if not only or c["name"] in only]

    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        for future in [pool.submit(run_one, binary, c, out_dir, material) for c in selected(cases(quick))]:
            future.result()
        reference = summary_of(out_dir, "cube_greased_s1")
        if reference:
            confined = selected(confined_cases(quick, reference["strength_Pa"]))
            for future in [pool.submit(run_one, binary, c, out_dir, material) for c in confined]:
                future.result()


def _series(out_dir, name):
    with open(os.path.join(out_dir, "cases", name, "series.csv")) as stream:
        return list(csv.DictReader(stream))


def compression_metrics(out_dir, name, summary):
    """The strain ratio at 40 % and 80 % of the peak on the rising branch, and the micro-cracking
    onset: the stress of the first row with damaged_bonds > 0 over the peak (NaN without it)."""
    rows = _series(out_dir, name)
    peak = summary["strength_Pa"]
    rising = []
    for r in rows:
        rising.append(r)
        if float(r["stress_Pa"]) >= peak * (1.0 - 1e-12):
            break

    def ratio_at(fraction):
        for r in rising:
            if float(r["stress_Pa"]) >= fraction * peak:
                return float(r["strain_ratio"])
        return math.nan

    onset = next((float(r["stress_Pa"]) / peak for r in rows if float(r.get("damaged_bonds", 0.0)) > 0.0), math.nan)
    return {"ratio_40": ratio_at(0.4), "ratio_80": ratio_at(0.8), "onset": onset}


def face_shares(out_dir, name, axis):
    """(share of the broken face area whose normal lies within 30 degrees of `axis`, the lattice's
    own share) of a run's last VTK frame, or None without one. axis 1 (y, the load): a normal
    within 60 degrees of the plane across it, |n_y| < 0.5, the steep faces of splitting parallel
    to the load; axis 2 (z): |n_z| > cos 30 deg, the faces parallel to the free z faces of a
    biaxial plate (its splitting)."""
    from pathlib import Path
    vtk_dir = Path(out_dir) / "cases" / name / "vtk"
    faces = sorted(vtk_dir.glob("broken_faces_*.vtp"))
    particles = sorted(vtk_dir.glob("particles_*.vtu"))
    if not faces or not particles:
        return None
    sys.path.insert(0, os.path.join(ROOT, "scripts"))
    import crack_orientation3d as co
    normals, areas = co.broken_faces(faces[-1])
    if len(areas) == 0:
        return None
    if axis == 1:
        steep, _ = co.statistics(normals, areas)
        lattice, _ = co.statistics(*co.lattice_faces(particles[0]))
        return steep, lattice

    def across(n, a):
        return a[abs(n[:, axis]) > math.cos(math.radians(30.0))].sum() / a.sum()
    return across(normals, areas), across(*co.lattice_faces(particles[0]))


PEAK_DROP = 0.05  # a confined curve has peaked when it has fallen this far below its largest stress


def confined_peak(out_dir, name, summary):
    """(the axial stress at the peak, the mean of the lateral stresses x and z held then, whether
    it is a peak) of a triaxial case. The run policy's peak (its load below 0.7 of the largest)
    is taken where the run has one; a confined run whose stress has fallen by at least PEAK_DROP
    from its largest row by the end has peaked there too (a gentle softening the policy's 0.7
    does not see); else the stresses at the end, a lower bound."""
    if summary.get("peak_reached", True):
        return (summary["strength_Pa"], 0.5 * (summary["stress_x_at_peak_Pa"] + summary["stress_z_at_peak_Pa"]), True)
    path = os.path.join(out_dir, "cases", name, "series.csv")
    if os.path.isfile(path):
        rows = _series(out_dir, name)
        top = max(rows, key=lambda r: float(r["stress_Pa"]))
        if float(rows[-1]["stress_Pa"]) <= (1.0 - PEAK_DROP) * float(top["stress_Pa"]):
            return (float(top["stress_Pa"]), 0.5 * (float(top["stress_x_Pa"]) + float(top["stress_z_Pa"])), True)
    return (summary["stress_at_end_Pa"], 0.5 * (summary["stress_x_at_end_Pa"] + summary["stress_z_at_end_Pa"]), False)


def _point(name, measured, expected, band, source, unit="", seeds=1):
    return dict(validation_lab._point(name, measured, expected, band, source, unit), seeds=seeds)


def _seeded(out_dir, prefix, count):
    found = [(f"{prefix}{k}", summary_of(out_dir, f"{prefix}{k}")) for k in range(1, count + 1)]
    return [(n, s) for n, s in found if s]


def points(out_dir):
    """The laboratory points of the finished cases."""
    out = []
    greased = _seeded(out_dir, "cube_greased_s", SEEDS)
    dry = _seeded(out_dir, "cube_dry_s", SEEDS)
    cylinders = _seeded(out_dir, "cylinder_dry_s", CYLINDER_SEEDS)
    fc = statistics.mean(s["strength_Pa"] for _, s in greased) if greased else None
    fc_dry = statistics.mean(s["strength_Pa"] for _, s in dry) if dry else None
    if fc:
        out.append(_point("f_c (greased platens)", fc / 1e6, 37.5, (30.0, 45.0), "a normal concrete", "MPa",
                          len(greased)))
        eps = statistics.mean(-1e3 * s["strain_at_peak"] for _, s in greased)
        out.append(_point("strain at peak", eps, 2.3, (1.8, 2.8), "fib MC2010 Table 5.1-8 (eps_c1)", "per mille",
                          len(greased)))
        ratios = [s["elastic_strain_ratio"] for _, s in greased if s.get("elastic_strain_ratio") is not None]
        if ratios:
            out.append(_point("elastic strain ratio", statistics.mean(ratios), 0.2, (0.15, 0.22), "concrete 0.15-0.22",
                              "", len(ratios)))
        metrics = [compression_metrics(out_dir, n, s) for n, s in greased]
        flat = statistics.mean(m["ratio_80"] / m["ratio_40"] for m in metrics)
        out.append(_point("strain ratio at 80 % / at 40 % of the peak", flat, 1.0, (0.95, 1.05),
                          "flat to about 80 % of the peak (Kupfer et al. 1969)", "", len(greased)))
        onsets = [m["onset"] for m in metrics if math.isfinite(m["onset"])]
        if onsets:
            out.append(_point("micro-cracking onset / peak stress", statistics.mean(onsets), 0.4, (0.3, 0.5),
                              "micro-cracking from 30-50 % of the peak (Kupfer et al. 1969)", "", len(onsets)))
        shares = [x for x in (face_shares(out_dir, n, 1) for n, _ in greased) if x]
        if shares:
            excess = statistics.mean(steep - lattice for steep, lattice in shares)
            out.append(_point("greased: steep broken faces above the lattice's share", excess, 0.1, (0.05, 1.0),
                              "axial splitting under greased platens (RILEM TC 148-SSC)", "", len(shares)))
    for label, runs in (("greased", greased), ("dry", dry)):
        if len(runs) >= 2:
            values = [s["strength_Pa"] for _, s in runs]
            cov = 100.0 * statistics.stdev(values) / statistics.mean(values)
            out.append(_point(f"CoV of f_c ({label})", cov, 5.0, (0.0, 5.0), "at most 5 % over five seeds", "%",
                              len(runs)))
    if fc and fc_dry:
        out.append(_point("f_c dry / greased", fc_dry / fc, 1.2, (1.1, 1.3), "RILEM TC 148-SSC: 10-30 % stronger",
                          "", min(len(dry), len(greased))))
    if fc_dry and cylinders:
        cylinder = statistics.mean(s["strength_Pa"] for _, s in cylinders)
        out.append(_point("cylinder / cube (dry)", cylinder / fc_dry, 0.8, (0.75, 0.85),
                          "fib MC2010: C30/37 (30 / 37 MPa)", "", len(cylinders)))
    tension, brazilian = summary_of(out_dir, "tension"), summary_of(out_dir, "brazilian")
    if fc and tension:
        out.append(_point("f_t / f_c", tension["strength_Pa"] / fc, 0.085, (0.07, 0.10), "normal concrete 0.07-0.10"))
    if tension and brazilian:
        out.append(_point("f_t / f_ct,sp", tension["strength_Pa"] / brazilian["strength_Pa"], 0.9, (0.8, 1.0),
                          "EN 1992-1-1 3.1.2(8): f_ct = 0.9 f_ct,sp"))
    bending = summary_of(out_dir, "bending")
    if fc and bending and "fracture_energy_J_m2" in bending:
        expected = 73.0 * (fc / 1e6) ** 0.18
        out.append(_point("G_F", bending["fracture_energy_J_m2"], expected, (0.7 * expected, 1.3 * expected),
                          "fib MC2010 (5.1-9): G_F = 73 f_cm^0.18", "N/m"))
    reference = summary_of(out_dir, "cube_greased_s1")
    for fraction in ("0.1", "0.2"):
        confined = summary_of(out_dir, f"triaxial_{fraction}")
        if reference and confined:
            stress, held, peaked = confined_peak(out_dir, f"triaxial_{fraction}", confined)
            name = f"triaxial k at p = {fraction} f_c" + ("" if peaked else " (no peak: a lower bound)")
            out.append(_point(name, (stress - reference["strength_Pa"]) / held, 4.0, (3.0, 5.0),
                              "Richart et al. 1928: f = f_c + 4.1 p, p the held lateral stress"))
    for alpha, expected in KUPFER.items():
        plate = summary_of(out_dir, f"biaxial_{alpha}")
        if reference and plate:
            peaked = plate.get("peak_reached", True)
            stress = plate["strength_Pa"] if peaked else plate["stress_at_end_Pa"]
            name = f"f_c (alpha = {alpha}) / f_c" + ("" if peaked else " (no peak: stress at the end)")
            out.append(_point(name, stress / reference["strength_Pa"], expected, (0.9 * expected, 1.1 * expected),
                              "Kupfer et al. 1969; Kupfer & Gerstle 1973 (1 + 3.65 a) / (1 + a)^2"))
        split = face_shares(out_dir, f"biaxial_{alpha}", 2) if plate else None
        if split:
            out.append(_point(f"biaxial {alpha}: broken faces parallel to the free faces above the lattice's share",
                              split[0] - split[1], 0.1, (0.05, 1.0),
                              "Kupfer et al. 1969: the plates split parallel to their free faces"))
    return out


def wall_times(out_dir):
    """{case: wall seconds} of the finished cases (validate_times.json, else the run's wall_s)."""
    times = {}
    cases_dir = os.path.join(out_dir, "cases")
    if not os.path.isdir(cases_dir):
        return times
    for name in sorted(os.listdir(cases_dir)):
        summary = summary_of(out_dir, name)
        if not summary:
            continue
        path = os.path.join(cases_dir, name, "validate_times.json")
        if os.path.isfile(path):
            with open(path) as stream:
                times[name] = json.load(stream)["wall_s"]
        else:
            times[name] = summary.get("wall_s", math.nan)
    return times


def write(points_list, times, out_dir):
    """DIR/validation_3d.json (with every case's wall time) and .csv; the table printed."""
    validation_lab.write_points(points_list, out_dir, "validation_3d",
                                {"wall_s": times, "total_wall_s": sum(times.values())})
    print(f"\nwall time: {sum(times.values()):.0f} s over {len(times)} cases "
          + ", ".join(f"{n} {t:.0f} s" for n, t in times.items()))


def plot(points_list, out_dir, image_dir):
    """validation_3d.png: measured / expected per point (log axis, the band shaded) beside the
    stress-strain curves of the compression, confined and biaxial cases."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    os.makedirs(image_dir, exist_ok=True)
    fig, (left, right) = plt.subplots(1, 2, figsize=(14, 0.42 * max(len(points_list), 8) + 1.5),
                                      gridspec_kw={"width_ratios": [1.2, 1]})
    validation_lab.draw_points(left, points_list, "The 3D concrete in the laboratory's tests (one material)")
    for name, colour in (("cube_greased_s1", "tab:blue"), ("cube_dry_s1", "tab:orange"), ("triaxial_0.1", "tab:green"),
                         ("triaxial_0.2", "tab:olive"), ("biaxial_0.5", "tab:purple"), ("biaxial_1.0", "tab:red")):
        if not summary_of(out_dir, name) or not os.path.isfile(os.path.join(out_dir, "cases", name, "series.csv")):
            continue
        rows = _series(out_dir, name)
        right.plot([-1e3 * float(r["strain_long"]) for r in rows], [float(r["stress_Pa"]) / 1e6 for r in rows],
                   color=colour, lw=1.2, label=name)
    right.set_xlabel("axial strain (band gauge) [per mille]")
    right.set_ylabel("axial stress [MPa]")
    right.legend(fontsize=8)
    right.set_title("axial stress-strain")
    path = os.path.join(image_dir, "validation_3d.png")
    fig.savefig(path + ".tmp.png", dpi=110, bbox_inches="tight")
    os.replace(path + ".tmp.png", path)
    plt.close(fig)
    print(f"wrote {path}")
