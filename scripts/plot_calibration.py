#!/usr/bin/python3
"""The pictures of a calibration search written by `polycrack calibrate --target/--class`
(docs/calibration.md "Calibration to a target").

Reads DIR/calibration.json and writes to DIR/pictures/:
  calibration_convergence.png  per evaluation: the objective (sum of squared relative misses,
                               log scale) and each target's relative miss, with the tolerance band
  calibration_achieved.png     each target's achieved value (mean over the seeds of the best
                               evaluation, error bar one standard deviation) over its target, with
                               the tolerance band around 1
Each picture is written to a temporary name and renamed. Usage: plot_calibration.py DIR
(run with /usr/bin/python3: matplotlib from Debian). Exit status 0, 2 for missing or bad input.
"""
import json
import os
import sys

# The scripts are installed side by side (share/polycrack/): the run's script writes the pictures.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_run import InputError, save  # noqa: E402


def read_record(directory):
    path = os.path.join(directory, "calibration.json")
    if not os.path.isfile(path):
        raise InputError(f"{path}: missing")
    try:
        with open(path, encoding="utf-8") as f:
            record = json.load(f)
    except (OSError, ValueError) as error:
        raise InputError(f"{path}: {error}")
    for key in ("targets", "history", "tolerance"):
        if key not in record:
            raise InputError(f"{path}: no '{key}' (not the record of a calibration search)")
    if not record["history"]:
        raise InputError(f"{path}: no evaluation yet")
    return record


def miss(value, target):
    return float("nan") if value is None else (value - target) / target


def plot_convergence(plt, record, pictures):
    from matplotlib.ticker import MaxNLocator
    history = record["history"]
    targets = record["targets"]
    tolerance = record["tolerance"]
    evaluations = [e["evaluation"] + 1 for e in history]
    figure, (objective, misses) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    objective.semilogy(evaluations, [max(e["objective"], 1e-12) for e in history], "o-", color="black", ms=3)
    objective.set_ylabel("objective: sum of (miss)^2")
    objective.grid(True, alpha=0.3)
    for name, target in targets.items():
        misses.plot(evaluations, [100.0 * miss(e["achieved"].get(name), target) for e in history], "o-", ms=3, label=name)
    misses.axhspan(-100.0 * tolerance, 100.0 * tolerance, color="tab:green", alpha=0.15, label=f"tolerance {tolerance:g}")
    misses.axhline(0.0, color="black", lw=0.8)
    misses.xaxis.set_major_locator(MaxNLocator(integer=True))
    misses.set_xlabel("evaluation")
    misses.set_ylabel("achieved / target - 1 [%]")
    misses.grid(True, alpha=0.3)
    misses.legend(fontsize=8)
    best = record.get("best_evaluation")
    title = f"Calibration: {len(history)} evaluations"
    if best is not None:
        title += f", best {best + 1}"
        for axis in (objective, misses):
            axis.axvline(best + 1, color="tab:red", lw=0.8, ls="--")
    if record.get("complete"):
        title += ", converged" if record.get("converged") else f", {record.get('stop_reason')}"
    figure.suptitle(title, fontsize=11)
    figure.tight_layout()
    save(figure, os.path.join(pictures, "calibration_convergence.png"))
    plt.close(figure)


def plot_achieved(plt, record, pictures):
    targets = record["targets"]
    achieved = record.get("achieved", {})
    scatter = record.get("std", {})
    tolerance = record["tolerance"]
    names = list(targets)
    ratios = [float("nan") if achieved.get(n) is None else achieved[n] / targets[n] for n in names]
    errors = [0.0 if scatter.get(n) is None else scatter[n] / targets[n] for n in names]
    figure, axis = plt.subplots(figsize=(6, 4))
    axis.bar(range(len(names)), ratios, yerr=errors, capsize=4, color="tab:blue")
    axis.axhspan(1.0 - tolerance, 1.0 + tolerance, color="tab:green", alpha=0.15, label=f"tolerance {tolerance:g}")
    axis.axhline(1.0, color="black", lw=0.8)
    axis.set_xticks(range(len(names)))
    axis.set_xticklabels(names)
    axis.set_ylabel("achieved / target (mean over the seeds, +- 1 std)")
    axis.legend(fontsize=8)
    axis.grid(True, axis="y", alpha=0.3)
    title = "Achieved against target"
    if "class" in record:
        title += f": {record['class']['name']}"
    axis.set_title(title, fontsize=11)
    figure.tight_layout()
    save(figure, os.path.join(pictures, "calibration_achieved.png"))
    plt.close(figure)


def main(argv):
    if len(argv) != 2:
        print("usage: plot_calibration.py DIR", file=sys.stderr)
        return 2
    directory = argv[1]
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as error:
        print(f"plot_calibration.py: {error} (install python3-matplotlib)", file=sys.stderr)
        return 2
    try:
        record = read_record(directory)
        pictures = os.path.join(directory, "pictures")
        os.makedirs(pictures, exist_ok=True)
        plot_convergence(plt, record, pictures)
        plot_achieved(plt, record, pictures)
    except InputError as error:
        print(f"plot_calibration.py: {error}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
