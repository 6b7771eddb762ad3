#!/usr/bin/env bash
# `groundfusion sweep --slurm` on a real one-node Slurm cluster (CTest label `cluster`).
#   tools/slurm_test.sh GROUNDFUSION WORKDIR
# 1. starts munged + slurmctld + slurmd (tools/slurm_local.sh, everything under WORKDIR/cluster);
# 2. runs a quick 8-run sweep unsharded, here, as the reference;
# 3. submits it as a 4-task array + merge (--slurm --submit), waits (bounded), and checks the
#    merged sweep.json equals the reference run for run (seeds, exit codes, every result but
#    the timing);
# 4. submits it again and cancels task 2 after its first run finished: the merge never runs,
#    `sweep merge` names the missing run; `sbatch --array=2` reruns the task (it skips the run it
#    finished) and the merge, after it, equals the reference again;
# 5. stops the daemons by their PIDs and removes WORKDIR/cluster.
# Exit 77 (CTest: skipped, with the reason) when not root or without slurm-wlm/munge.
set -euo pipefail
gf="$(realpath "$1")"
work="$(realpath -m "$2")"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
: "${GF_DATA_DIR:=$here}"
export GF_DATA_DIR
[ "$(id -u)" = 0 ] || { echo "slurm_test.sh: not measured: the test cluster's daemons need root"; exit 77; }
for b in munged slurmctld slurmd sbatch; do
  command -v "$b" >/dev/null || { echo "slurm_test.sh: not measured: $b not installed (tools/setup.sh)"; exit 77; }
done

rm -rf "$work"
mkdir -p "$work"
cluster="$work/cluster"
cleanup() { bash "$here/tools/slurm_local.sh" stop "$cluster" || true; rm -rf "$cluster"; }
trap cleanup EXIT
bash "$here/tools/slurm_local.sh" start "$cluster" >/dev/null
export SLURM_CONF="$cluster/slurm.conf"
echo "slurm_test.sh: cluster up: $(sinfo -h -o '%P %a %D node(s) %T, %c CPUs')"

sweep=(sweep "$here/scenarios/static1.yaml" --quick --set estimator.set.use_wheel_anomaly=true,false --seeds 4)
t0=$(date +%s.%N)
"$gf" "${sweep[@]}" --jobs 2 --out "$work/ref" >"$work/ref.log"
t_ref=$(echo "$(date +%s.%N) - $t0" | bc)

# wait_jobs ID... : until none of the jobs is pending or running (bounded: 300 s)
wait_jobs() {
  local ids
  ids="$(IFS=,; echo "$*")"
  for _ in $(seq 600); do
    [ -z "$(squeue -h -j "$ids" -t PENDING,RUNNING,CONFIGURING,COMPLETING 2>/dev/null)" ] && return 0
    sleep 0.5
  done
  echo "slurm_test.sh: jobs $ids still queued after 300 s" >&2
  squeue >&2 || true
  return 1
}
# task_states ARRAY_ID : "task=STATE" of every array task (from the controller, MinJobAge 1 h)
task_states() {
  scontrol -o show job "$1" | sed -n 's/.*ArrayTaskId=\([0-9]*\) .*JobState=\([A-Z_]*\) .*/\1=\2/p' | sort -n | tr '\n' ' '
}
job_state() { scontrol -o show job "$1" | sed -n 's/.*JobState=\([A-Z_]*\) .*/\1/p' | head -1; }
job_reason() { scontrol -o show job "$1" | sed -n 's/.*Reason=\([A-Za-z_]*\) .*/\1/p' | head -1; }

# same_runs A B : the two sweep.json files hold the same runs with the same results, timing aside
same_runs() {
  /usr/bin/python3 - "$1" "$2" <<'EOF'
import json, sys
def runs(path):
    out = {}
    for r in json.load(open(path)):
        res = dict(r["results"] or {})
        res.pop("timing", None)  # wall-clock figures differ between any two runs
        out[(r["combo_index"], r["seed"])] = (r["exit_code"], res)
    return out
a, b = runs(sys.argv[1]), runs(sys.argv[2])
if a != b:
    only = sorted(set(a) ^ set(b))
    diff = [k for k in set(a) & set(b) if a[k] != b[k]]
    sys.exit(f"differ: runs on one side only {only}, different results {sorted(diff)}")
print(f"{len(a)} runs equal (seeds {sorted({k[1] for k in a})}, metrics and checks identical)")
EOF
}

echo "== 4-shard array + merge"
t0=$(date +%s.%N)
out1="$("$gf" "${sweep[@]}" --slurm --submit --array-size 4 --out "$work/s1")"
array1=$(sed -n 's/^array_job=//p' <<<"$out1")
merge1=$(sed -n 's/^merge_job=//p' <<<"$out1")
echo "array job $array1, merge job $merge1"
wait_jobs "$array1" "$merge1"
t_slurm=$(echo "$(date +%s.%N) - $t0" | bc)
echo "tasks: $(task_states "$array1"); merge: $(job_state "$merge1")"
[ "$(job_state "$merge1")" = COMPLETED ] || { cat "$work/s1/slurm/merge.log" >&2; exit 1; }
same_runs "$work/ref/sweep.json" "$work/s1/all/sweep.json"
printf 'wall time: unsharded here (--jobs 2) %.1f s, 4-shard array + merge %.1f s\n' "$t_ref" "$t_slurm"

echo "== one task cancelled, rerun"
out2="$("$gf" "${sweep[@]}" --slurm --submit --array-size 4 --out "$work/s2")"
array2=$(sed -n 's/^array_job=//p' <<<"$out2")
merge2=$(sed -n 's/^merge_job=//p' <<<"$out2")
# Task 2 holds c0_s13 and c1_s13 (every 4th run of the 8 from 2): cancel it once c0_s13 is done.
for _ in $(seq 600); do [ -f "$work/s2/shard2/c0_s13/results.json" ] && break; sleep 0.5; done
[ -f "$work/s2/shard2/c0_s13/results.json" ] || { echo "task 2 never finished its first run" >&2; exit 1; }
scancel "${array2}_2"
echo "cancelled task ${array2}_2 after its first run"
for _ in $(seq 600); do [ "$(job_reason "$merge2")" = DependencyNeverSatisfied ] && break; sleep 0.5; done
echo "tasks: $(task_states "$array2"); merge $merge2: $(job_state "$merge2") ($(job_reason "$merge2"))"
[ "$(job_reason "$merge2")" = DependencyNeverSatisfied ] || { echo "the merge should wait forever" >&2; exit 1; }
scancel "$merge2"
rc=0
"$gf" sweep merge "$work"/s2/shard{0..3} --out "$work/s2/all" >"$work/merge_missing.log" || rc=$?
cat "$work/merge_missing.log"
[ "$rc" = 2 ] && grep -q "missing  c1_s13" "$work/merge_missing.log" && ! grep -q "missing  c0_s13" "$work/merge_missing.log" \
  || { echo "sweep merge should name c1_s13 alone as missing and exit 2 (exit $rc)" >&2; exit 1; }
rerun=$(sbatch --parsable --array=2 "$work/s2/slurm/sweep.sbatch")
merge3=$(sbatch --parsable --dependency=afterok:"$rerun" "$work/s2/slurm/merge.sbatch")
echo "rerun of task 2: job $rerun, merge job $merge3"
wait_jobs "$rerun" "$merge3"
echo "rerun: $(task_states "$rerun"); merge: $(job_state "$merge3")"
grep -q "1 of 2 runs already complete" "$work/s2/slurm/shard_2.log" \
  || { echo "the rerun task should have skipped its finished run" >&2; exit 1; }
[ "$(job_state "$merge3")" = COMPLETED ] || { cat "$work/s2/slurm/merge.log" >&2; exit 1; }
same_runs "$work/ref/sweep.json" "$work/s2/all/sweep.json"
echo "slurm_test.sh: passed"
