#!/usr/bin/python3
"""The laboratory's tests in the validation (scripts/validate --suite lab; docs/validation.md).

One material for all: each case runs an example of examples/ as it stands (the default material,
no key of the material changed), so that the numbers compare the tests with each other:

  compression     examples/quick.toml       f_c, the reference of the ratios
  brazilian       examples/brazilian.toml   f_ct,sp = 2 P / (pi D d); where the bonds break
  bending         examples/bending.toml     G_F, the flexural strength; where the crack runs
  tension         examples/tension.toml     f_t = P / (w d)
  biaxial_0.0     examples/biaxial.toml, loading.stress_ratio = 0    (the rig's uniaxial case)
  biaxial_0.5     examples/biaxial.toml, loading.stress_ratio = 0.5
  biaxial_1.0     examples/biaxial.toml, loading.stress_ratio = 1

verdicts(out_dir) compares them with the laboratory, one point each (measured, expected, the
source, and whether the measured value lies within the band the source allows):

  f_t / f_c               0.07-0.10 for normal concrete; fib Model Code 2010 f_ctm = 0.3 f_ck^(2/3),
                          f_ck = f_cm - 8 MPa
  f_t / f_ct,sp           0.9 (EN 1992-1-1, 3.1.2 (8)); band 0.8-1.0
  G_F                     fib Model Code 2010 (5.1-9): G_F = 73 f_cm^0.18 [N/m, f_cm in MPa]; band
                          +-30 % (the scatter of the code's data)
  f_c,biaxial / f_c       Kupfer, Hilsdorf & Ruesch 1969: 1.26 at alpha = 0.5, 1.16 at alpha = 1
                          (Kupfer & Gerstle 1973: (1 + 3.65 alpha) / (1 + alpha)^2); band +-10 %
  f_c at alpha = 0        the rig's uniaxial case against the compression test: 1, band +-5 %
  Brazilian crack         the splitting crack along the loaded diameter: the share of the
                          diameter's length, from 0.1 D to 0.9 D in ten bins, with a broken bond
                          within D / 8 of it (a split through the disc covers nearly all; crushing
                          under the strips covers the two end bins); verdict: at least 0.8
  bending crack           from the notch tip to the nose: the share of the ligament, from the
                          notch tip a0 to 0.9 h in ten bins, with a broken bond within h / 4 of
                          mid-span; verdict: at least 0.8
"""
import csv
import json
import math
import os

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

CASES = [
    {"name": "compression", "example": "quick.toml", "sets": []},
    {"name": "brazilian", "example": "brazilian.toml", "sets": []},
    {"name": "bending", "example": "bending.toml", "sets": []},
    {"name": "tension", "example": "tension.toml", "sets": []},
    {"name": "biaxial_0.0", "example": "biaxial.toml", "sets": ["loading.stress_ratio=0.0"]},
    {"name": "biaxial_0.5", "example": "biaxial.toml", "sets": ["loading.stress_ratio=0.5"]},
    {"name": "biaxial_1.0", "example": "biaxial.toml", "sets": ["loading.stress_ratio=1.0"]},
]


def command(binary, case, run_dir, material_sets=()):
    """The polycrack command line of a case (one thread, as every validation run); `material_sets`
    (KEY=VALUE) overlay a material before the case's own sets."""
    line = [binary, "run", os.path.join(ROOT, "examples", case["example"]), "--out", run_dir, "--threads", "1",
            "--quiet", "--set", "output.vtk_every=0", "--set", "output.checkpoint_every=20"]
    for s in list(material_sets) + case["sets"]:
        line += ["--set", s]
    return line


def summary_of(out_dir, name):
    """The summary.json of case `name` under out_dir/cases, None when it has not run."""
    path = os.path.join(out_dir, "cases", name, "summary.json")
    if not os.path.isfile(path):
        return None
    with open(path) as stream:
        return json.load(stream)


def _breaks(out_dir, name):
    with open(os.path.join(out_dir, "cases", name, "breaks.csv")) as stream:
        return [(float(r["x_m"]), float(r["y_m"])) for r in csv.DictReader(stream)]


def crack_coverage(breaks, x_line, half_width, y0, y1, bins=10):
    """Share of the bins of [y0, y1] (a vertical line x = x_line) that hold the midpoint of a break
    within half_width of the line: how much of the line a crack along it covers."""
    hit = [False] * bins
    for x, y in breaks:
        if abs(x - x_line) <= half_width and y0 <= y < y1:
            hit[min(int((y - y0) / (y1 - y0) * bins), bins - 1)] = True
    return sum(hit) / bins


def _point(name, measured, expected, band, source, unit=""):
    low, high = band
    ok = measured is not None and math.isfinite(measured) and low <= measured <= high
    return {"point": name, "measured": measured, "expected": expected, "band_low": low, "band_high": high,
            "unit": unit, "source": source, "verdict": "within" if ok else "miss"}


def verdicts(out_dir):
    """The laboratory points of the finished cases (a point whose cases are missing is left out)."""
    s = {c["name"]: summary_of(out_dir, c["name"]) for c in CASES}
    points = []
    fc = s["compression"]["strength_Pa"] / 1e6 if s["compression"] else None
    if fc and s["tension"]:
        ft = s["tension"]["strength_Pa"] / 1e6
        expected = 0.3 * max(fc - 8.0, 0.0) ** (2.0 / 3.0) / fc
        points.append(_point("f_t / f_c", ft / fc, expected, (0.07, 0.10),
                             "normal concrete 0.07-0.10; fib MC2010 f_ctm = 0.3 f_ck^(2/3)"))
    if s["tension"] and s["brazilian"]:
        ratio = s["tension"]["strength_Pa"] / s["brazilian"]["strength_Pa"]
        points.append(_point("f_t / f_ct,sp", ratio, 0.9, (0.8, 1.0), "EN 1992-1-1 3.1.2(8): f_ct = 0.9 f_ct,sp"))
    if fc and s["bending"]:
        gf = s["bending"]["fracture_energy_J_m2"]
        expected = 73.0 * fc ** 0.18
        points.append(_point("G_F", gf, expected, (0.7 * expected, 1.3 * expected),
                             "fib MC2010 (5.1-9): G_F = 73 f_cm^0.18", "N/m"))
    kupfer = {"0.5": (1.0 + 3.65 * 0.5) / 1.5 ** 2, "1.0": (1.0 + 3.65) / 4.0}
    if fc and s["biaxial_0.0"]:
        ratio = s["biaxial_0.0"]["strength_Pa"] / 1e6 / fc
        points.append(_point("f_c (alpha = 0) / f_c", ratio, 1.0, (0.95, 1.05), "the same test: 1"))
    for alpha, expected in kupfer.items():
        case = s[f"biaxial_{alpha}"]
        if fc and case:
            # A confined run that has not peaked by run.max_strain has no strength: its axial stress
            # at the end is a lower bound, and the point says so.
            peaked = case.get("peak_reached", True)
            stress = case["strength_Pa"] if peaked else case["stress_at_end_Pa"]
            name = f"f_c (alpha = {alpha}) / f_c" + ("" if peaked else " (no peak: stress at the end)")
            points.append(_point(name, stress / 1e6 / fc, expected, (0.9 * expected, 1.1 * expected),
                                 "Kupfer et al. 1969; Kupfer & Gerstle 1973 (1 + 3.65 a) / (1 + a)^2"))
    if s["brazilian"]:
        d = s["brazilian"]["config"]["specimen"]["diameter"]
        coverage = crack_coverage(_breaks(out_dir, "brazilian"), 0.5 * d, d / 8.0, 0.1 * d, 0.9 * d)
        points.append(_point("Brazilian: crack along the loaded diameter (covered share)", coverage, 1.0, (0.8, 1.0),
                             "a splitting crack along the loaded diameter (EN 12390-6)"))
    if s["bending"]:
        spec = s["bending"]["config"]["specimen"]
        length, depth, notch = spec["width"], spec["height"], spec.get("notch_depth", 0.0)
        coverage = crack_coverage(_breaks(out_dir, "bending"), 0.5 * length, 0.25 * depth, notch, 0.9 * depth)
        points.append(_point("bending: crack from the notch tip to the nose (covered share)", coverage, 1.0,
                             (0.8, 1.0), "one crack from the notch tip to the nose (RILEM 50-FMC)"))
    return points


def write_points(points, out_dir, stem, extra=None):
    """DIR/STEM.json ({"points": ...} and `extra`) and DIR/STEM.csv, one point a row; the table
    printed."""
    with open(os.path.join(out_dir, stem + ".json"), "w") as stream:
        json.dump(dict({"points": points}, **(extra or {})), stream, indent=2)
    names = ["point", "measured", "expected", "band_low", "band_high", "unit"]
    names += [k for k in (points[0] if points else {}) if k not in names + ["verdict", "source"]]
    names += ["verdict", "source"]
    with open(os.path.join(out_dir, stem + ".csv"), "w", newline="") as stream:
        writer = csv.DictWriter(stream, fieldnames=names)
        writer.writeheader()
        writer.writerows(points)
    width = max([len(p["point"]) for p in points] + [5])
    print(f"\n{'point':{width}s} {'measured':>9s} {'expected':>9s} {'band':>17s}  verdict")
    for p in points:
        band = f"{p['band_low']:.3g}-{p['band_high']:.3g}"
        print(f"{p['point']:{width}s} {p['measured']:9.3g} {p['expected']:9.3g} {band:>17s}  {p['verdict']}")


def write(points, out_dir):
    """DIR/lab_tests.json and DIR/lab_tests.csv; the table printed."""
    write_points(points, out_dir, "lab_tests")


def draw_points(ax, points, title):
    """Measured / expected per point on a log axis (a floor of 0.01 for bands from 0), the band
    its source allows shaded, green within and red outside."""
    floor = 1e-2
    for k, p in enumerate(points):
        scale = p["expected"] if p["expected"] else 1.0
        ax.fill_betweenx([k - 0.35, k + 0.35], max(p["band_low"] / scale, floor), p["band_high"] / scale, color="0.85")
        value = max(p["measured"] / scale, floor) if math.isfinite(p["measured"]) else math.nan
        ax.plot([value], [k], "o", color="tab:green" if p["verdict"] == "within" else "tab:red")
        ax.annotate(f"{p['measured']:.3g} {p['unit']}".strip(), (value, k), textcoords="offset points",
                    xytext=(6, -3), fontsize=8)
    ax.axvline(1.0, color="0.4", lw=0.8)
    ax.set_xscale("log")
    ax.set_yticks(range(len(points)))
    ax.set_yticklabels([p["point"] for p in points], fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("measured / laboratory (log; grey: the band the source allows)")
    ax.set_title(title)


def _save(plt, fig, path):
    """Writes the figure to a temporary name and renames it into place."""
    fig.savefig(path + ".tmp.png", dpi=110, bbox_inches="tight")
    os.replace(path + ".tmp.png", path)
    plt.close(fig)
    print(f"wrote {path}")


def plot(points, out_dir, image_dir):
    """lab_tests.png: measured / expected per point on a log axis, the allowed band shaded."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import matplotlib.image as mpimg

    os.makedirs(image_dir, exist_ok=True)
    fig, ax = plt.subplots(figsize=(8, 0.45 * len(points) + 1.5))
    draw_points(ax, points, "The default material in the laboratory's tests (one material for all)")
    _save(plt, fig, os.path.join(image_dir, "lab_tests.png"))

    # The crack patterns of the tests side by side, at the end of each run.
    names = [c["name"] for c in CASES
             if os.path.isfile(os.path.join(out_dir, "cases", c["name"], "pictures", "crack_collapse.png"))]
    if names:
        columns = 4
        rows = (len(names) + columns - 1) // columns
        fig, axes = plt.subplots(rows, columns, figsize=(4 * columns, 4.2 * rows))
        flat = list(axes.flat) if hasattr(axes, "flat") else [axes]
        for ax in flat:
            ax.axis("off")
        for ax, n in zip(flat, names):
            ax.imshow(mpimg.imread(os.path.join(out_dir, "cases", n, "pictures", "crack_collapse.png")))
            ax.set_title(n, fontsize=10)
        fig.suptitle("crack patterns at the end of each test (the default material)")
        _save(plt, fig, os.path.join(image_dir, "lab_crack_patterns.png"))
