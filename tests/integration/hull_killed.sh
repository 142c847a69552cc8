# Killing the hull process mid-run: the integrator stops within 5 s with a message naming the silent
# node, the launcher exits non-zero and leaves no process behind, and the log reads cleanly.
. "$(dirname "$0")/lib.sh"
scenario_copy "$ROOT/scenarios/default.ini" "$TMP/long.ini"
"$LAUNCH" --scenario "$TMP/long.ini" --set integrator.t_end=3600 --out "$TMP/run" \
  > "$TMP/stdout" 2> "$TMP/stderr" &
launcher=$!
hull=""
for _ in $(seq 1 100); do
  hull=$(pgrep -f -- "shipsim-hull --config $TMP/long.ini" || true)
  [ -n "$hull" ] && grep -q "started" "$TMP/stdout" 2>/dev/null && break
  sleep 0.1
done
sleep 1.0  # well into the run
check "the hull process was found" [ -n "$hull" ]
kill -KILL $hull
t0=$(date +%s.%N)
wait $launcher
rc=$?
t1=$(date +%s.%N)
elapsed=$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')
check "the launcher exits non-zero (rc $rc)" [ "$rc" != 0 ]
check "the run stops within 5 s of the kill (took $elapsed s)" awk -v e="$elapsed" 'BEGIN { exit !(e < 5) }'
check "the error names the silent node" grep -q "hull_forces (shipsim-hull) silent" "$TMP/stderr"
sleep 0.2
check "no process left behind ($(leftover_processes | tr '\n' ' '))" [ -z "$(leftover_processes)" ]
"$BIN/shipsim-log" summary "$TMP/run/run.lcmlog" --json > "$TMP/summary.json"
check "the log reads cleanly" [ $? = 0 ]
check "its last event is the error from hull_forces" \
  grep -q '"end":{"kind":"error","t_s":[^,]*,"node":"hull_forces"' "$TMP/summary.json"
check "the launcher still wrote summary.json" cmp -s "$TMP/summary.json" "$TMP/run/summary.json"
finish
