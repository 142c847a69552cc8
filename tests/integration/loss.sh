# Injected loss: the nodes skip every N-th message they would publish on the lock-step channels
# (the test-only SHIPSIM_TEST_DROP: the integrator's force requests, hull_forces' replies, the
# autopilot's rudder commands). The integrator re-sends by request id and re-publishes the state;
# hull_forces answers a repeated id from its cache; the autopilot answers a repeated state again
# without advancing its law. The run completes with a trajectory bit-identical to a loss-free run.
# The adaptive pid run checks that a law with memory is not advanced twice by a re-sent state.
. "$(dirname "$0")/lib.sh"
scenario_copy "$ROOT/scenarios/default.ini" "$TMP/default.ini"
drops="SHIPSIM_FORCE_REQUEST:13,SHIPSIM_FORCE_REPLY:7,SHIPSIM_RUDDER_CMD:5"
states() {
  "$BIN/shipsim-log" csv "$1" --channel SHIPSIM_STATE | awk -F, '!seen[$0]++'
}
run_pair() {  # run_pair NAME SETS...: a loss-free and a lossy launch of the same case
  local name=$1
  shift
  "$LAUNCH" --scenario "$TMP/default.ini" --set run.rpc_retry_s=0.01 "$@" --out "$TMP/$name-clean" \
    > "$TMP/$name-clean.out" 2> "$TMP/$name-clean.err"
  check "$name loss-free: exit 0" [ $? = 0 ]
  SHIPSIM_TEST_DROP="$drops" "$LAUNCH" --scenario "$TMP/default.ini" --set run.rpc_retry_s=0.01 "$@" \
    --out "$TMP/$name-lossy" > "$TMP/$name-lossy.out" 2> "$TMP/$name-lossy.err"
  local rc=$?
  check "$name lossy: exit 0 (was $rc; $(tail -n 2 "$TMP/$name-lossy.err"))" [ "$rc" = 0 ]
  for ch in SHIPSIM_FORCE_REQUEST SHIPSIM_FORCE_REPLY SHIPSIM_RUDDER_CMD; do
    local n
    n=$(grep -o "dropped [0-9]* of [0-9]* messages on $ch " "$TMP/$name-lossy.err" | awk '{ print $2 }')
    check "$name lossy: messages were dropped on $ch (${n:-none})" [ "${n:-0}" -gt 0 ]
  done
  states "$TMP/$name-clean/run.lcmlog" > "$TMP/$name-clean.csv"
  states "$TMP/$name-lossy/run.lcmlog" > "$TMP/$name-lossy.csv"
  check "$name: the loss-free run has states ($(wc -l < "$TMP/$name-clean.csv") lines)" \
    [ "$(wc -l < "$TMP/$name-clean.csv")" -gt 100 ]
  check "$name: trajectory under loss bit-identical to the loss-free run" \
    cmp -s "$TMP/$name-clean.csv" "$TMP/$name-lossy.csv"
  local repeats
  repeats=$("$BIN/shipsim-log" gaps "$TMP/$name-lossy/run.lcmlog" --json | grep -o '"repeats":[1-9][0-9]*' | wc -l)
  check "$name: the log shows the retries (channels with repeats: $repeats)" [ "$repeats" -gt 0 ]
}
run_pair rk4 --set integrator.t_end=40
run_pair pid-radau --set integrator.t_end=20 --method radau-iia-3 --set integrator.mode=adaptive \
  --set autopilot.law=pid --set autopilot.ki=0.01
sleep 0.2
check "no process left behind ($(leftover_processes | tr '\n' ' '))" [ -z "$(leftover_processes)" ]
finish
