# scripts/slurm/campaign.sbatch against a real single-node Slurm (Debian's slurmctld and slurmd,
# started here on localhost on ports of their own, auth/none since this is one machine, state in
# the test's scratch folder, stopped by their pids at the end): sbatch --wait runs the small
# campaign on 2 tasks and it completes with every case once. Skipped (exit 0, says so) when
# Slurm or MPI is not installed.
set -u
ROOT=${SHIPSIM_ROOT:?}
BIN=${SHIPSIM_BIN_DIR:?}
TMP=${SHIPSIM_TEST_TMP:-/tmp/shipsim-tests}/slurm_campaign
for tool in slurmctld slurmd sbatch sinfo mpirun; do
  command -v $tool > /dev/null || { echo "slurm_campaign: skipped, $tool not installed"; exit 0; }
done
ldd "$BIN/shipsim-campaign" | grep -q libmpi || { echo "slurm_campaign: skipped, built without MPI"; exit 0; }
rm -rf "$TMP"
mkdir -p "$TMP/state" "$TMP/spool"
host=$(hostname -s)
port=$((20000 + $$ % 20000))
cat > "$TMP/slurm.conf" <<CONF
ClusterName=shipsimtest
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/none
CredType=cred/none
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$TMP/state
SlurmdSpoolDir=$TMP/spool
SlurmctldPidFile=$TMP/slurmctld.pid
SlurmdPidFile=$TMP/slurmd.pid
SlurmctldLogFile=$TMP/slurmctld.log
SlurmdLogFile=$TMP/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
ReturnToService=2
SchedulerType=sched/builtin
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=10 State=UP
CONF
export SLURM_CONF="$TMP/slurm.conf"
slurmctld -D -i > "$TMP/slurmctld.out" 2>&1 &
ctld=$!
slurmd -D > "$TMP/slurmd.out" 2>&1 &
sd=$!
cleanup() { kill $ctld $sd 2> /dev/null; wait $ctld $sd 2> /dev/null; }
trap cleanup EXIT
ok=0
for _ in $(seq 60); do
  sinfo -h -o %T 2> /dev/null | grep -q idle && { ok=1; break; }
  sleep 0.5
done
if [ $ok = 0 ]; then
  echo "slurm_campaign: FAILED: the node did not come up"; tail -5 "$TMP/slurmctld.log" "$TMP/slurmd.log"; exit 1
fi
cd "$ROOT"
# Open MPI does not free its own allocations at MPI_Finalize (see tests/integration/campaign.sh):
# no leak check for the ranks in an ASan build.
ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" SHIPSIM_BIN_DIR="$BIN" timeout 240 sbatch --wait -N 1 -n 2 -t 5 -o "$TMP/job.out" \
  scripts/slurm/campaign.sbatch tests/campaign/small.ini "$TMP/out" > "$TMP/sbatch.out" 2>&1
rc=$?
failed=0
[ $rc = 0 ] || { echo "FAILED: sbatch --wait exit $rc: $(cat "$TMP/sbatch.out"; tail -5 "$TMP/job.out")"; failed=1; }
n=$(tail -n +3 "$TMP/out/cases.csv" 2> /dev/null | cut -d, -f1 | sort -u | wc -l)
[ "$n" = 16 ] || { echo "FAILED: $n distinct cases recorded, not 16"; failed=1; }
grep -q '"ranks":2' "$TMP/out/timing.json" 2> /dev/null || { echo "FAILED: not 2 ranks: $(cat "$TMP/out/timing.json")"; failed=1; }
grep -q '"complete":true' "$TMP/out/campaign.json" 2> /dev/null || { echo "FAILED: campaign not complete"; failed=1; }
[ $failed = 0 ] && echo "slurm_campaign: passed (job output $(tail -1 "$TMP/job.out"))"
exit $failed
