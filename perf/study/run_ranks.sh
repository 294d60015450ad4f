#!/usr/bin/env bash
# The sweep spread over MPI ranks: small collapses (dry, reduced scale, one a seed) run in
# one process on 1 and on RANKS threads, then under `mpirun -n RANKS talus sweep` (groups
# of one rank, one thread each), each from cold (every run makes its sample); prints the
# walls, the ratios and whether every run's state_hash agrees. Target: <= 0.6x of the
# sequential wall on a 2-core machine.
#
# usage: bash perf/study/run_ranks.sh [build dir]
#   DECK=inputs/dry_small/column_a1.yaml   SEEDS=1,2,3,4   RANKS=2   WORK=out/perf/ranks
#   CSV=perf/results/sweep_ranks.csv
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD="${1:-build}"
TALUS="$BUILD/talus"
DECK="${DECK:-inputs/dry_small/column_a1.yaml}"
SEEDS="${SEEDS:-1,2,3,4}"
RANKS="${RANKS:-2}"
WORK="${WORK:-out/perf/ranks}"
CSV="${CSV:-perf/results/sweep_ranks.csv}"
export OMP_PROC_BIND="${OMP_PROC_BIND:-false}"
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
rm -rf "$WORK"; mkdir -p "$WORK" "$(dirname "$CSV")"
args=(sweep "$DECK" --grid run/seed="$SEEDS" --kokkos-threads=1 --set run/snapshot_every=0
      --set run/plot=false --set column/sample_dir="$WORK/samples")
stamp() { date +%s.%N; }
t0=$(stamp)
"$TALUS" "${args[@]}" --out "$WORK/seq1" > "$WORK/seq1.log"
t1=$(stamp); rm -rf "$WORK/samples"
"$TALUS" "${args[@]/--kokkos-threads=1/--kokkos-threads=$RANKS}" --out "$WORK/seqT" > "$WORK/seqT.log"
t2=$(stamp); rm -rf "$WORK/samples"
mpirun --oversubscribe -n "$RANKS" "$TALUS" "${args[@]}" --out "$WORK/np" > "$WORK/np.log"
t3=$(stamp)
python3 - "$WORK" "$RANKS" "$t0" "$t1" "$t2" "$t3" "$CSV" "$SEEDS" <<'PY'
import csv, os, sys
work, ranks, t0, t1, t2, t3, out, seeds = sys.argv[1], int(sys.argv[2]), *map(float, sys.argv[3:7]), *sys.argv[7:9]
def hashes(d):
    with open(f"{work}/{d}/sweep.csv") as f:
        return [r["state_hash"] for r in csv.DictReader(f)]
s1, sT, par = t1 - t0, t2 - t1, t3 - t2
same = hashes("seq1") == hashes("seqT") == hashes("np")
n = len(seeds.split(","))
print(f"{n} points: one process on 1 thread {s1:.1f} s, on {ranks} threads {sT:.1f} s; "
      f"mpirun -n {ranks} (1 thread a rank) {par:.1f} s = {par / s1:.3f}x and {par / sT:.3f}x; "
      f"state hashes {'identical' if same else 'DIFFER'}")
new = not os.path.exists(out)
with open(out, "a") as f:
    if new:
        f.write("points,ranks,seq_t1_s,seq_tN_s,mpirun_s,ratio_t1,ratio_tN,same_hashes\n")
    f.write(f"{n},{ranks},{s1:.2f},{sT:.2f},{par:.2f},{par / s1:.4f},{par / sT:.4f},{int(same)}\n")
PY
