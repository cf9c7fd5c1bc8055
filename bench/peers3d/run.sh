#!/bin/sh
# The 3D peers on polycrack's voro++ cells, same session (bench/README.md, "3D peers"):
# YADE's Polyhedra (overlap volume, CGAL), LAMMPS's body/rounded/polyhedron (contact points of
# rounded polyhedra), YADE's CPM spheres (the cheap-contact reference) and polycrack's own
# examples/cube3d.toml on the same cells, 1 and 2 threads/ranks, RUNS rounds interleaved.
# Prints one line per run (particle-steps/s = steps x particles / the peer's loop seconds) into
# WORK/results.txt and the medians at the end.
#   usage: bench/peers3d/run.sh            (from the repository root)
#   env:   RUNS=3 SIZE=0.01 (specimen.particle_size: 0.01 = 1,000 cells) BIN=build/apps/polycrack/polycrack
#          WORK=/tmp/peers3d PC_STEPS=200 YADE_STEPS=5 LMP_STEPS=3 CPM_STEPS=2000 LMP_GAP=0.01
#          PEERS="polycrack yade lammps cpm" THREADS="1 2"
set -e
here=$(cd "$(dirname "$0")" && pwd)
RUNS=${RUNS:-3}; SIZE=${SIZE:-0.01}; BIN=${BIN:-build/apps/polycrack/polycrack}
WORK=${WORK:-/tmp/peers3d}; PC_STEPS=${PC_STEPS:-200}; YADE_STEPS=${YADE_STEPS:-5}
LMP_STEPS=${LMP_STEPS:-3}; CPM_STEPS=${CPM_STEPS:-2000}; LMP_GAP=${LMP_GAP:-0.01}
PEERS=${PEERS:-"polycrack yade lammps cpm"}; THREADS=${THREADS:-"1 2"}
mkdir -p "$WORK/cells" "$WORK/lammps"
res="$WORK/results.txt"; : > "$res"
echo "load before: $(uptime)" | tee -a "$res"
"$BIN" generate examples/cube3d.toml --set specimen.particle_size="$SIZE" --out "$WORK/spec" >/dev/null
/usr/bin/python3 "$here/export_cells.py" "$WORK/spec/specimen.vtu" "$WORK/cells" | tee -a "$res"
/usr/bin/python3 "$here/export_cells.py" "$WORK/spec/specimen.vtu" "$WORK/lammps" --gap "$LMP_GAP" >/dev/null
cells=$(/usr/bin/python3 -c "import json; print(json.load(open('$WORK/cells/cells.json'))['params']['cells'])")
for r in $(seq "$RUNS"); do
  for t in $THREADS; do
    case " $PEERS " in *" polycrack "*)
      out="$WORK/pc_$t"; rm -rf "$out"
      nice "$BIN" run examples/cube3d.toml --set specimen.particle_size="$SIZE" --set run.max_steps="$PC_STEPS" \
        --set output.vtk_every=0 --set output.checkpoint_every=0 --threads "$t" --quiet --no-plots --out "$out" >/dev/null
      /usr/bin/python3 -c "import json; d=json.load(open('$out/summary.json'));
print(f\"polycrack cells={d['particles']} threads=$t steps={d['steps']} dt={d['dt_s']:.4g} loop_s={d['wall_s']:.4f} particle_steps_per_s={d['particle_steps_per_s']:.6g}\")" | tee -a "$res";;
    esac
    case " $PEERS " in *" yade "*)
      nice yade -n -x -j"$t" "$here/yade_polyhedra.py" "$WORK/cells/cells.json" "$YADE_STEPS" 2 2>"$WORK/yade_polyhedra_$t.err" \
        | grep '^yade_polyhedra' | tee -a "$res"
      echo "  (yade stderr: $(grep -c 'Unhandled switch case' "$WORK/yade_polyhedra_$t.err") 'Unhandled switch case' warnings of do_intersect)" | tee -a "$res";;
    esac
    case " $PEERS " in *" lammps "*)
      (cd "$WORK/lammps" && nice mpirun --allow-run-as-root -np "$t" lmp -in "$here/in.polyhedra" -var steps "$LMP_STEPS" -var warm 1 -log none) \
        > "$WORK/lammps_$t.out" 2>&1 || true
      grep 'Loop time' "$WORK/lammps_$t.out" | tail -1 | awk -v t="$t" -v dt="$(awk '/variable dt/ {print $4}' "$WORK/lammps/cells.lmp")" \
        '{ printf "lammps_polyhedron cells=%d ranks=%d steps=%d dt=%.4g loop_s=%s particle_steps_per_s=%.6g\n", $12, t, $9, dt * 1e-3, $4, $9 * $12 / $4 }' | tee -a "$res"
      grep -E 'ERROR|Lost' "$WORK/lammps_$t.out" | head -2 | tee -a "$res";;
    esac
    case " $PEERS " in *" cpm "*)
      nice yade -n -x -j"$t" "$here/yade_cpm.py" "$cells" "$CPM_STEPS" 20 2>/dev/null | grep '^yade_cpm' | tee -a "$res";;
    esac
  done
done
echo "load after: $(uptime)" | tee -a "$res"
/usr/bin/python3 - "$res" <<'PY'
import re, statistics, sys
rows = {}
for line in open(sys.argv[1]):
    m = re.match(r"(\w+) (\w+)=(\d+) (?:threads|ranks)=(\d+) steps=(\d+) dt=(\S+) loop_s=(\S+) particle_steps_per_s=(\S+)", line)
    if m:
        rows.setdefault((m[1], int(m[4])), []).append((float(m[8]), int(m[3]), float(m[6])))
print("median of runs: peer threads particles particle-steps/s (min..max) dt_s particle-steps/s x dt")
for (peer, t), v in sorted(rows.items()):
    r = sorted(x[0] for x in v)
    med = statistics.median(r)
    print(f"{peer} {t} {v[0][1]} {med:.4g} ({r[0]:.4g}..{r[-1]:.4g}) {v[0][2]:.4g} {med * v[0][2]:.4g}")
PY
