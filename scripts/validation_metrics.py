#!/usr/bin/python3
"""Validation metrics of one polycrack run directory: validation_metrics.py RUN_DIR [RUN_DIR ...]

Reads RUN_DIR/summary.json, series.csv and breaks.csv and prints (or returns, through
metrics(dir)) the numbers the validation report compares with the paper and the laboratory
(docs/validation.md):

  peak_MPa            peak compressive stress (load / (width * thickness))
  strain_peak_pm      longitudinal strain at the peak (band gauge) [per mille]
  E_GPa               secant slope of stress over longitudinal strain between 10 % and 40 % of
                      the peak on the rising branch [GPa]
  ratio_ref           mean lateral/longitudinal strain ratio between 20 % and 40 % of the peak
  ratio_dev70/80      largest |ratio / ratio_ref - 1| over the rising branch between 20 % and
                      70 % (80 %) of the peak
  ratio_peak          ratio at the peak row
  ratio_post_max      largest ratio after the peak while the load is still above 30 % of it
  breaks_before80     fraction of all bars broken by collapse that broke below 80 % of the peak
                      on the rising branch (breaks.csv: load of the step they broke in)
  breaks_at_peak      fraction of the final broken bars broken at the peak
  end_sector_share    fraction of all breaks by collapse in the two sectors that face the
                      platens, |y - y_c| / (h/2) > |x - x_c| / (w/2) (the diagonals split the
                      specimen into four triangles; each pair holds half the area). Damage
                      spread evenly: 0.5. Axial splitting (vertical cracks through the height,
                      low platen friction): above 0.5. Cone / hour-glass failure (high friction:
                      the confined cones under the platens stay whole, the sides burst): below

                      0.5. The specimen is the config's rectangle [0, width] x [0, height].
  end_sector_share_peak  the same for the breaks up to the peak

The ratio is taken between 20 % and 80 %: below 20 % the loading wave of the sudden platen start
still runs through the specimen (tests/regression/compression_run_test.cpp uses 5 % for the
slope; the ratio, a quotient of two small strains, needs more).
"""
import csv
import json
import math
import os
import sys


def read_csv(path):
    with open(path, newline="") as stream:
        rows = list(csv.reader(stream))
    header = [h.strip() for h in rows[0]]
    columns = {name: [] for name in header}
    for row in rows[1:]:
        if not row:
            continue
        for name, value in zip(header, row):
            try:
                columns[name].append(float(value))
            except ValueError:
                columns[name].append(float("nan"))
    return columns


def metrics(run_dir):
    with open(os.path.join(run_dir, "summary.json")) as stream:
        summary = json.load(stream)
    series = read_csv(os.path.join(run_dir, "series.csv"))
    breaks = read_csv(os.path.join(run_dir, "breaks.csv"))
    load = series["load_N"]
    stress = series["stress_Pa"]
    strain = series["strain_long"]
    ratio = series["strain_ratio"]
    peak_row = max(range(len(load)), key=lambda r: load[r])
    peak = load[peak_row]
    rising = range(0, peak_row + 1)

    def rows_between(lo, hi):
        return [r for r in rising if lo * peak <= load[r] <= hi * peak]

    # secant slope between the first row above 10 % and the last row below 40 %
    band = rows_between(0.10, 0.40)
    modulus = float("nan")
    if len(band) >= 2:
        a, b = band[0], band[-1]
        if strain[a] != strain[b]:
            modulus = (stress[b] - stress[a]) / (-(strain[b] - strain[a]))
    ref_rows = [r for r in rows_between(0.20, 0.40) if math.isfinite(ratio[r])]
    ratio_ref = sum(ratio[r] for r in ref_rows) / len(ref_rows) if ref_rows else float("nan")

    def deviation(hi):
        rows = [r for r in rows_between(0.20, hi) if math.isfinite(ratio[r])]
        return max((abs(ratio[r] / ratio_ref - 1.0) for r in rows), default=float("nan"))

    post = [r for r in range(peak_row + 1, len(load)) if load[r] >= 0.3 * peak and math.isfinite(ratio[r])]
    ratio_post_max = max((ratio[r] for r in post), default=float("nan"))
    total_breaks = len(breaks.get("load_N", []))
    final_broken = summary.get("broken_bars_final", total_breaks)
    peak_step = series["step"][peak_row] if "step" in series else None
    before80 = 0
    for k in range(total_breaks):
        if peak_step is not None and breaks["step"][k] > peak_step:
            continue
        if breaks["load_N"][k] < 0.8 * peak:
            before80 += 1
    specimen = summary.get("config", {}).get("specimen", {})
    half_w, half_h = 0.5 * specimen.get("width", float("nan")), 0.5 * specimen.get("height", float("nan"))

    def end_sector_share(last_step):
        rows = [k for k in range(total_breaks) if last_step is None or breaks["step"][k] <= last_step]
        inside = sum(1 for k in rows
                     if abs(breaks["y_m"][k] - half_h) / half_h > abs(breaks["x_m"][k] - half_w) / half_w)
        return inside / len(rows) if rows else float("nan")

    return {
        "run": run_dir,
        "particles": summary.get("particles"),
        "bars": summary.get("bars"),
        "steps": summary.get("steps"),
        "dt_s": summary.get("dt_s"),
        "wall_s": summary.get("wall_s"),
        "end_reason": summary.get("end_reason"),
        "peak_MPa": summary["peak_stress_Pa"] / 1e6,
        "strain_peak_pm": -1000.0 * strain[peak_row],
        "E_GPa": modulus / 1e9,
        "ratio_ref": ratio_ref,
        "ratio_dev70": deviation(0.70),
        "ratio_dev80": deviation(0.80),
        "ratio_peak": ratio[peak_row],
        "ratio_post_max": ratio_post_max,
        "broken_final": final_broken,
        "breaks_before80": before80 / final_broken if final_broken else float("nan"),
        "breaks_at_peak": summary.get("broken_bars_at_peak", 0) / final_broken if final_broken else float("nan"),
        "end_sector_share": end_sector_share(None),
        "end_sector_share_peak": end_sector_share(peak_step),
    }


FIELDS = ["peak_MPa", "strain_peak_pm", "E_GPa", "ratio_ref", "ratio_dev70", "ratio_dev80", "ratio_peak",
          "ratio_post_max", "breaks_before80", "breaks_at_peak", "end_sector_share", "end_sector_share_peak",
          "broken_final", "particles", "wall_s"]


def main(argv):
    if len(argv) < 2:
        print(__doc__.strip().splitlines()[0], file=sys.stderr)
        return 2
    print("run".ljust(28) + " ".join(f.rjust(14) for f in FIELDS))
    for run_dir in argv[1:]:
        m = metrics(run_dir)
        cells = []
        for f in FIELDS:
            v = m[f]
            cells.append((f"{v:.3f}" if isinstance(v, float) else str(v)).rjust(14))
        print(os.path.basename(run_dir.rstrip("/")).ljust(28) + " ".join(cells))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
