#!/usr/bin/python3
"""The paper's Fig. 4 from the Python API alone (docs/python.md): a compression test stepped row by
row, the lateral over longitudinal strain ratio against the load over the peak load, drawn from
the series' numpy arrays; the laboratory band 0.15-0.22 shaded.

  PYTHONPATH=build/lib/python3/dist-packages examples/python/strain_ratio.py [OUT.png] [--quick]

--quick stops early on a 4 cm square (seconds; what the test suite does)."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import polycrack  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def main(argv):
    quick = "--quick" in argv
    args = [a for a in argv[1:] if a != "--quick"]
    out = args[0] if args else "strain_ratio.png"
    small = ["specimen.width=0.04", "specimen.height=0.04", "loading.velocity=1.0",
             "run.max_displacement=0.0002"] if quick else []
    test = polycrack.Test.from_file(os.path.join(HERE, "..", "quick.toml"), set=small)
    print(f"{test.particle_count} particles, {test.bond_count} bonds, dt = {test.time_step:.3g} s")
    test.run_to_end()
    series = test.series
    load, ratio = series["load_N"], series["strain_ratio"]
    peak = test.peak_row
    fraction = load / load[peak]
    figure, axes = plt.subplots(figsize=(6, 4.5))
    axes.axhspan(0.15, 0.22, color="0.85", label="laboratory 0.15-0.22")
    axes.plot(fraction[:peak + 1], ratio[:peak + 1], "-", label="before the peak")
    axes.plot(fraction[peak:], ratio[peak:], "--", label="after the peak")
    axes.set_xlim(0, 1.02)
    axes.set_ylim(0, max(1.0, float(np.nanmax(ratio[:peak + 1])) * 1.1))
    axes.set_xlabel("load / peak load [-]")
    axes.set_ylabel("-lateral / longitudinal strain [-]")
    axes.set_title(f"strain ratio ({test.end_reason} after {test.step} steps)")
    axes.legend()
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    print(f"peak {load[peak] / 1e3:.1f} kN; wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
