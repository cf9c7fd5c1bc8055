#!/usr/bin/env bash
# End-to-end benchmark of `polycrack run` (issue 6), in one session:
#   1. the paper's cube (examples/cube.toml) for a fixed number of steps with 1 and 2 threads (and
#      2 threads with OMP_WAIT_POLICY=passive, row "2p"):
#      particle-steps/s (summary.json: steps x particles / wall_s, the run loop), median of R runs,
#      the 2-thread speed-up, peak RSS (/usr/bin/time -v), and whether series.csv is identical for
#      1 and 2 threads;
#   2. memory: the cube at N and 4N steps, peak_memory_mib of summary.json within a tolerance;
#   3. the scaling series: the same test at about 1k, 5k, 20k, 100k particles (specimen.particle_size),
#      ns per particle-step and the ratio to the 1k case;
#   4. the peers of ../shared/bench/peers (LAMMPS, Box2D) run by their own run.sh, and the ratio
#      polycrack / peer. Skipped with a message when they are not installed
#      (apt-get install -y lammps libbox2d-dev);
#   5. the paper's test to collapse (issue 18): the cube from rest to the end of the run with 2
#      threads, once: the loop's wall seconds against the target of 60 s, particle-steps/s against
#      5 M, and what LAMMPS's polygons on 2 ranks (4.) would need for the same steps of the same
#      particle count (the peer at the same stiffness needs the same step).
# Figures on a shared machine drift: compare ratios taken in one session, and quote the load
# average printed at the start and the end.
#
# usage: bench/e2e.sh [--quick | --full] [--runs R] [--peer-runs P] [--steps N] [--bin PATH]
#                     [--work DIR] [--scaling-threads T] [--no-cube] [--no-memory] [--no-scaling] [--no-peers]
#                     [--no-collapse]
#   default  R = 3, cube N = 2000 steps, scaling 4e6 particle-steps per size (at least 200 steps)
#            up to 100k, peers once (about 8 minutes on the shared 2-core machine)
#   --quick  R = 1, N = 500, scaling 1e6 particle-steps per size (at least 50 steps) up to 20k,
#            memory 250/1000 steps, no run to collapse
#   --full   R = 5, N = 5000, scaling 1e7 particle-steps per size (at least 500 steps), peers 3 times
#   --peer-runs P  runs of each peer script (median; default 1)
#   --bin    the polycrack binary (default: build-e2e/apps/polycrack/polycrack, else build/...)
#   --scaling-threads  threads of the scaling series (default 1: the cost per particle, without
#            the parallel overheads; 2 gives the issue's configuration)
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/.." && pwd)
peers_dir=$(cd "$root/.." && pwd)/shared/bench/peers
[ -d "$peers_dir" ] || peers_dir=/work/shared/bench/peers

runs=3
steps=2000
scaling_budget=4000000      # particle-steps per size of the scaling series
scaling_sizes="0.00316 0.0014 0.0007 0.000313"   # m: about 1k, 5k, 20k, 100k particles
memory_steps=""             # default: N and 4N
memory_tolerance=5          # per cent
scaling_threads=1
scaling_min_steps=200
peer_runs=1
bin=""
work=/tmp/polycrack-e2e
do_cube=1 do_memory=1 do_scaling=1 do_peers=1 do_collapse=1

while [ $# -gt 0 ]; do
  case "$1" in
    --quick) runs=1; steps=500; scaling_budget=1000000; scaling_min_steps=50; scaling_sizes="0.00316 0.0014 0.0007"; memory_steps="250 1000"; do_collapse=0 ;;
    --full) runs=5; peer_runs=3; steps=5000; scaling_budget=10000000; scaling_min_steps=500 ;;
    --runs) runs=$2; shift ;;
    --peer-runs) peer_runs=$2; shift ;;
    --steps) steps=$2; shift ;;
    --bin) bin=$2; shift ;;
    --work) work=$2; shift ;;
    --scaling-threads) scaling_threads=$2; shift ;;
    --no-cube) do_cube=0 ;;
    --no-memory) do_memory=0 ;;
    --no-scaling) do_scaling=0 ;;
    --no-peers) do_peers=0 ;;
    --no-collapse) do_collapse=0 ;;
    -h|--help) sed -n '2,32p' "$0"; exit 0 ;;
    *) echo "e2e.sh: unknown option '$1' (--help lists them)" >&2; exit 2 ;;
  esac
  shift
done
[ -n "$memory_steps" ] || memory_steps="$steps $((4 * steps))"

if [ -z "$bin" ]; then
  for b in "$root/build-e2e/apps/polycrack/polycrack" "$root/build/apps/polycrack/polycrack"; do
    if [ -x "$b" ]; then bin=$b; break; fi
  done
fi
[ -n "$bin" ] && [ -x "$bin" ] || { echo "e2e.sh: no polycrack binary (build one or pass --bin PATH)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "e2e.sh: /usr/bin/time is needed (apt-get install time)" >&2; exit 2; }
mkdir -p "$work"
cube="$root/examples/cube.toml"

# --- helpers ------------------------------------------------------------------------------------
# top-level number of summary.json (written with an indent of 2: top-level keys start at column 3)
json_key() { sed -n "s/^  \"$2\": \([^,]*\),\{0,1\}\$/\1/p" "$1" | head -n 1; }
median() { tr ' ' '\n' | awk 'NF' | sort -g | awk '{ v[NR] = $1 } END { if (NR == 0) print "nan"; else if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
calc() { awk "BEGIN { printf \"$1\n\", $2 }"; }
build_type() {
  local cache
  cache=$(cd "$(dirname "$bin")/../.." && pwd)/CMakeCache.txt
  [ -f "$cache" ] && sed -n 's/^CMAKE_BUILD_TYPE:STRING=//p' "$cache" || echo unknown
}

# run_polycrack DIR THREADS STEPS [--set ...]: one run; leaves DIR/summary.json and DIR/time.txt
run_polycrack() {
  local dir=$1 threads=$2 n=$3
  shift 3
  rm -rf "$dir"
  /usr/bin/time -v -o "$dir.time" "$bin" run "$cube" --out "$dir" --quiet --no-plots --threads "$threads" \
    --set run.max_steps="$n" --set output.vtk_every=0 --set output.checkpoint_every=0 "$@" >"$dir.log" 2>&1 || {
    echo "e2e.sh: polycrack failed (see $dir.log):" >&2; tail -n 5 "$dir.log" >&2; exit 1; }
  mv "$dir.time" "$dir/time.txt"
}
cpu_s() { awk -F: '/User time/ { u = $2 } /System time/ { s = $2 } END { printf "%.3f", u + s }' "$1/time.txt"; }
cpu_percent() { awk -F: '/Percent of CPU/ { gsub(/[ %]/, "", $2); print $2 }' "$1/time.txt"; }
rss_mib() { awk -F: '/Maximum resident set size/ { printf "%.1f", $2 / 1024 }' "$1/time.txt"; }
# contacts per particle in the last series row (column 10 of series.csv)
contacts_per_particle() {
  local particles
  particles=$(json_key "$1/summary.json" particles)
  tail -n 1 "$1/series.csv" | awk -F, -v n="$particles" '{ printf "%.2f", $10 / n }'
}

echo "== polycrack end-to-end benchmark"
echo "date:    $(date -u '+%Y-%m-%d %H:%M UTC')"
echo "machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p' | head -n 1)"
echo "load:    $(uptime | sed 's/.*load average/load average/')"
echo "commit:  $(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)$([ -z "$(git -C "$root" status --porcelain -- src 2>/dev/null)" ] || echo ' (with uncommitted changes in src/)')"
echo "binary:  $bin ($(build_type))"
echo "runs:    median of $runs; work dir $work"

# --- 1. the cube ----------------------------------------------------------------------------------
declare -A cube_psteps
if [ "$do_cube" = 1 ]; then
  echo
  echo "== 1. the paper's cube (examples/cube.toml), $steps steps, median of $runs runs"
  echo "   command: polycrack run examples/cube.toml --out DIR --quiet --no-plots --threads T --set run.max_steps=$steps --set output.vtk_every=0 --set output.checkpoint_every=0"
  echo "   psteps/s = summary.json particle_steps_per_s (wall time of the run loop); CPU% = the process's"
  echo "   share of CPU (/usr/bin/time; 100 per thread on an idle machine); psteps/CPU-s = steps x particles"
  echo "   over the loop's CPU seconds (process CPU of the N-step run minus that of a 1-step run)"
  printf '%-7s %9s %6s %10s %13s %17s %6s %13s %11s %10s\n' threads particles steps "loop_s" "psteps/s" "min..max" "CPU%" "psteps/CPU-s" "peakRSS_MiB" "contacts/p"
  # 2p: 2 threads with OMP_WAIT_POLICY=passive (threads sleep at once at a barrier instead of
  # spinning): on a machine shared with other work a spinning thread can hold the core its
  # partner needs, so the two rows together tell the step's speed-up from the machine's load.
  for t in 1 2 2p; do
    list="" walls="" rss="" cpus="" pct=""
    tn=${t%p}
    if [ "$t" = 2p ]; then export OMP_WAIT_POLICY=PASSIVE; else unset OMP_WAIT_POLICY; fi
    run_polycrack "$work/cube_t${t}_setup" "$tn" 1
    setup_cpu=$(cpu_s "$work/cube_t${t}_setup")
    for r in $(seq 1 "$runs"); do
      d="$work/cube_t${t}_r$r"
      run_polycrack "$d" "$tn" "$steps"
      p=$(json_key "$d/summary.json" particle_steps_per_s)
      list="$list $p"; walls="$walls $(json_key "$d/summary.json" wall_s)"; rss="$rss $(rss_mib "$d")"
      cpus="$cpus $(calc '%.6g' "$(json_key "$d/summary.json" steps) * $(json_key "$d/summary.json" particles) / ($(cpu_s "$d") - $setup_cpu)")"
      pct="$pct $(cpu_percent "$d")"
    done
    med=$(echo "$list" | median)
    cube_psteps[$t]=$med
    lo=$(echo "$list" | tr ' ' '\n' | awk 'NF' | sort -g | head -n 1)
    hi=$(echo "$list" | tr ' ' '\n' | awk 'NF' | sort -g | tail -n 1)
    d="$work/cube_t${t}_r1"
    printf '%-7s %9s %6s %10.3f %13.4g %17s %6s %13.4g %11s %10s\n' "$t" "$(json_key "$d/summary.json" particles)" \
      "$(json_key "$d/summary.json" steps)" "$(echo "$walls" | median)" "$med" "$(calc '%.3g' "$lo")..$(calc '%.3g' "$hi")" \
      "$(echo "$pct" | median)" "$(echo "$cpus" | median)" "$(echo "$rss" | median)" "$(contacts_per_particle "$d")"
  done
  unset OMP_WAIT_POLICY
  echo "2-thread speed-up: $(calc '%.2f' "${cube_psteps[2]} / ${cube_psteps[1]}"), with OMP_WAIT_POLICY=passive $(calc '%.2f' "${cube_psteps[2p]} / ${cube_psteps[1]}") (target >= 1.8)"
  echo "2-thread particle-steps/s vs the 10 M target: $(calc '%.3f' "${cube_psteps[2]} / 1e7")"
  if cmp -s "$work/cube_t1_r1/series.csv" "$work/cube_t2_r1/series.csv" &&
     cmp -s "$work/cube_t1_r1/breaks.csv" "$work/cube_t2_r1/breaks.csv" &&
     cmp -s "$work/cube_t1_r1/series.csv" "$work/cube_t2p_r1/series.csv"; then
    echo "series.csv and breaks.csv identical for 1 and 2 threads: yes"
  else
    echo "series.csv and breaks.csv identical for 1 and 2 threads: NO"
  fi
fi

# --- 2. memory over the run -----------------------------------------------------------------------
if [ "$do_memory" = 1 ]; then
  set -- $memory_steps
  n1=$1 n4=$2
  echo
  echo "== 2. memory over the run: the cube at $n1 and $n4 steps, 1 thread"
  printf '%-8s %18s %16s\n' steps peak_memory_mib "peak RSS (time)"
  for n in "$n1" "$n4"; do
    d="$work/memory_$n"
    if [ "$do_cube" = 1 ] && [ "$n" = "$steps" ]; then
      rm -rf "$d"; cp -r "$work/cube_t1_r1" "$d"   # the N-step run of 1.
    else
      run_polycrack "$d" 1 "$n"
    fi
    printf '%-8s %18s %16s\n' "$n" "$(json_key "$d/summary.json" peak_memory_mib)" "$(rss_mib "$d")"
  done
  m1=$(json_key "$work/memory_$n1/summary.json" peak_memory_mib)
  m4=$(json_key "$work/memory_$n4/summary.json" peak_memory_mib)
  growth=$(calc '%.2f' "100 * ($m4 - $m1) / $m1")
  if awk "BEGIN { exit !($growth <= $memory_tolerance && $growth >= -$memory_tolerance) }"; then
    echo "peak memory growth from $n1 to $n4 steps: $growth % (within $memory_tolerance %): ok"
  else
    echo "peak memory growth from $n1 to $n4 steps: $growth % (beyond $memory_tolerance %): MEMORY GROWS"
  fi
fi

# --- 3. scaling series ----------------------------------------------------------------------------
if [ "$do_scaling" = 1 ]; then
  echo
  echo "== 3. scaling: the cube's test at other particle sizes, $scaling_threads thread(s), about $scaling_budget particle-steps per size (at least $scaling_min_steps steps), median of $runs runs"
  echo "   command: as in 1. with --set specimen.particle_size=A --set run.max_steps=N"
  printf '%-10s %10s %8s %14s %14s %12s %12s %12s\n' "a_m" particles steps "psteps/s(med)" "ns/pstep" "ratio_to_1k" "peakRSS_MiB" "contacts/p"
  base=""
  for a in $scaling_sizes; do
    # particles ~ 5100 (1.4 mm / a)^2
    n=$(awk -v a="$a" -v b="$scaling_budget" -v m="$scaling_min_steps" 'BEGIN { p = 5100 * (0.0014 / a) ^ 2; s = int(b / p); if (s < m) s = m; print s }')
    list="" rss=""
    for r in $(seq 1 "$runs"); do
      d="$work/scale_${a}_r$r"
      run_polycrack "$d" "$scaling_threads" "$n" --set specimen.particle_size="$a"
      list="$list $(json_key "$d/summary.json" particle_steps_per_s)"; rss="$rss $(rss_mib "$d")"
    done
    med=$(echo "$list" | median)
    ns=$(calc '%.1f' "1e9 / $med")
    [ -n "$base" ] || base=$ns
    d="$work/scale_${a}_r1"
    printf '%-10s %10s %8s %14.4g %14s %12s %12s %12s\n' "$a" "$(json_key "$d/summary.json" particles)" "$n" "$med" "$ns" \
      "$(calc '%.2f' "$ns / $base")" "$(echo "$rss" | median)" "$(contacts_per_particle "$d")"
  done
  echo "(target: ns per particle-step flat within 20 % from 1k to 100k particles, ratio 0.8..1.2)"
fi

# --- 4. peers -------------------------------------------------------------------------------------
declare -A peer=()
if [ "$do_peers" = 1 ]; then
  echo
  echo "== 4. peers ($peers_dir), median of $peer_runs run(s) of each run.sh"
  if command -v lmp >/dev/null && command -v mpirun >/dev/null && [ -x /usr/bin/python3 ]; then
    for r in $(seq 1 "$peer_runs"); do
      sh "$peers_dir/lammps/run.sh" "$work/peer-lammps" >"$work/lammps_r$r.txt" 2>&1 || {
        echo "e2e.sh: lammps/run.sh failed (see $work/lammps_r$r.txt)" >&2; break; }
    done
    for key in "hexagons 1" "hexagons 2" "bonded 1" "bonded 2"; do
      set -- $key
      list=$(cat "$work"/lammps_r*.txt | awk -v what="$1" -v np="$2" '
        /^== / { cur = ($2 == what && $(NF - 0) ~ /rank/ && $(NF - 1) == np) }
        /Loop time of/ && cur { printf "%.6g ", $9 * $12 / $4 }')
      peer["lammps $1 $2"]=$(echo "$list" | median)
    done
    echo "LAMMPS (Debian lammps $(dpkg-query -W -f='${Version}' lammps 2>/dev/null)):"
    grep -h 'Loop time' "$work"/lammps_r1.txt | sed 's/^/   /'
  else
    echo "LAMMPS: not installed (apt-get install -y lammps): skipped"
  fi
  if [ -f /usr/include/box2d/box2d.h ] && command -v g++ >/dev/null; then
    list=""
    for r in $(seq 1 "$peer_runs"); do
      sh "$peers_dir/box2d/run.sh" "$work/peer-box2d" >"$work/box2d_r$r.txt" 2>&1 || {
        echo "e2e.sh: box2d/run.sh failed (see $work/box2d_r$r.txt)" >&2; break; }
      list="$list $(sed -n 's/.*particle_steps_per_s \([^ ]*\).*/\1/p' "$work/box2d_r$r.txt")"
    done
    peer["box2d 1"]=$(echo "$list" | median)
    echo "Box2D (libbox2d-dev $(dpkg-query -W -f='${Version}' libbox2d-dev 2>/dev/null)):"
    sed 's/^/   /' "$work/box2d_r1.txt"
  else
    echo "Box2D: not installed (apt-get install -y libbox2d-dev): skipped"
  fi
  if [ ${#peer[@]} -gt 0 ]; then
    printf '%-44s %8s %16s %16s %10s\n' peer threads "peer psteps/s" "polycrack" "ratio"
    for key in "lammps hexagons 1" "lammps hexagons 2" "lammps bonded 1" "lammps bonded 2" "box2d 1"; do
      [ -n "${peer[$key]:-}" ] || continue
      t=${key##* }
      case "$key" in
        "lammps hexagons"*) name="LAMMPS body/rounded/polygon hexagons" ;;
        "lammps bonded"*) name="LAMMPS bonded discs (bond/break + gran)" ;;
        box2d*) name="Box2D 2.4 hexagons + kinematic plate" ;;
      esac
      ours=${cube_psteps[$t]:-}
      if [ -n "$ours" ]; then
        printf '%-44s %8s %16.4g %16.4g %10.2f\n' "$name" "$t" "${peer[$key]}" "$ours" "$(calc '%.4f' "$ours / ${peer[$key]}")"
      else
        printf '%-44s %8s %16.4g %16s %10s\n' "$name" "$t" "${peer[$key]}" "-" "-"
      fi
    done
    echo "(polycrack = the cube of 1. with the same number of threads or ranks; target: 10x LAMMPS's polygons on 2)"
  fi
fi

# --- 5. the run to collapse ----------------------------------------------------------------------
if [ "$do_collapse" = 1 ]; then
  echo
  echo "== 5. the paper's test to collapse: the cube from rest to the end of the run, 2 threads, once"
  echo "   command: polycrack run examples/cube.toml --out DIR --quiet --no-plots --threads 2 --set output.vtk_every=0 --set output.checkpoint_every=0"
  d="$work/collapse"
  rm -rf "$d"
  /usr/bin/time -v -o "$d.time" "$bin" run "$cube" --out "$d" --quiet --no-plots --threads 2 \
    --set output.vtk_every=0 --set output.checkpoint_every=0 >"$d.log" 2>&1 || {
    echo "e2e.sh: polycrack failed (see $d.log):" >&2; tail -n 5 "$d.log" >&2; exit 1; }
  mv "$d.time" "$d/time.txt"
  n=$(json_key "$d/summary.json" steps)
  particles=$(json_key "$d/summary.json" particles)
  wall=$(json_key "$d/summary.json" wall_s)
  psteps=$(json_key "$d/summary.json" particle_steps_per_s)
  echo "steps $n, particles $particles, loop $(calc '%.1f' "$wall") s (target <= 60 s: $(calc '%.2f' "$wall / 60")x of it), whole process $(awk -F': ' '/Elapsed/ { print $2 }' "$d/time.txt") (h:mm:ss)"
  echo "particle-steps/s $(calc '%.4g' "$psteps") (target >= 5 M: $(calc '%.2f' "$psteps / 5e6")x of it), peak $(calc '%.4g' "$(json_key "$d/summary.json" peak_stress_Pa) / 1e6") MPa"
  lammps2=${peer["lammps hexagons 2"]:-}
  if [ -n "$lammps2" ]; then
    echo "LAMMPS polygons on 2 ranks for the same $n steps of $particles particles: $(calc '%.1f' "$n * $particles / $lammps2") s; polycrack / LAMMPS per run: $(calc '%.2f' "$psteps / $lammps2")x faster"
  fi
fi

echo
echo "load at the end: $(uptime | sed 's/.*load average/load average/')"
