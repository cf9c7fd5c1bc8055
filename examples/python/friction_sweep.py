#!/usr/bin/python3
"""The compressive strength against the platens' friction, scripted with the Python module
(docs/python.md): polycrack.run for each friction coefficient (with the platens' tangential
springs, docs/validation.md "friction"), the strengths from the returned summaries, one plot.

  PYTHONPATH=build/lib/python3/dist-packages examples/python/friction_sweep.py [OUT_DIR] [--quick]

--quick runs a 4 cm square to a small displacement (seconds; what the test suite does)."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import polycrack  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
QUICK = os.path.join(HERE, "..", "quick.toml")


def main(argv):
    quick = "--quick" in argv
    args = [a for a in argv[1:] if a != "--quick"]
    out = args[0] if args else "out/friction_sweep"
    small = ["specimen.width=0.04", "specimen.height=0.04", "loading.velocity=1.0",
             "run.max_displacement=0.0002"] if quick else []
    frictions = [0.02, 0.3] if quick else [0.02, 0.1, 0.3, 0.6]
    strengths = []
    for mu in frictions:
        summary = polycrack.run(QUICK, out=os.path.join(out, f"mu_{mu}"), force=True, plots=False,
                                set=small + [f"loading.platen_friction={mu}", "loading.platen_shear_stiffness=7.5e9",
                                             "output.vtk_every=0"])
        strengths.append(summary["strength_Pa"] / 1e6)
        print(f"platen friction {mu}: f_c = {strengths[-1]:.2f} MPa ({summary['end_reason']})")
    figure, axes = plt.subplots(figsize=(5.5, 4))
    axes.plot(frictions, strengths, "o-")
    axes.set_xlabel("platen friction coefficient [-]")
    axes.set_ylabel("compressive strength [MPa]")
    axes.set_title("strength against platen friction")
    axes.grid(True, alpha=0.3)
    figure.tight_layout()
    figure.savefig(os.path.join(out, "strength_vs_friction.png"), dpi=110)
    print(f"wrote {os.path.join(out, 'strength_vs_friction.png')}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
