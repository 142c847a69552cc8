# Killing the hull process mid-run: the integrator names the silent node run.node_timeout_s after
# its last unanswered request, the launcher exits 1 (docs/USER_GUIDE.md: 1 on an error) and leaves
# no process behind, and the log reads cleanly. A hung hull process (SIGSTOP: alive, silent) ends
# the run the same way. The wave process only publishes the latched WAVE_FIELD: once the hull has
# it, its death changes nothing, and the run completes bit-identical to one it lived through.
#
# What is timed, and against what: lib.sh check_detection (the detector at its deadline, the
# launcher's teardown; asserted in the Release build, reported in the sanitizer build).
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
check "the run got under way" wait_until_running "$TMP/run/run.lcmlog"
sleep 1.0  # well into the run
check "the hull process was found" [ -n "$hull" ]
signal_and_wait KILL "$hull" "$launcher"
check "the launcher exits 1 (rc $rc)" [ "$rc" = 1 ]
check_detection killed "$TMP/run/run.lcmlog" "$TMP/stdout" "$(resolved run.rpc_retry_s "$TMP/run/run.lcmlog")" 0 \
  "$TMP/run/force.lcmlog" SHIPSIM_FORCE_REQUEST "$TMP/stderr"
check "the error names the silent node" grep -q "hull_forces (shipsim-hull) silent" "$TMP/stderr"
sleep 0.2
check "no process left behind ($(leftover_processes | tr '\n' ' '))" [ -z "$(leftover_processes)" ]
"$BIN/shipsim-log" summary "$TMP/run/run.lcmlog" --json > "$TMP/summary.json"
check "the log reads cleanly" [ $? = 0 ]
check "its last event is the error from hull_forces" \
  grep -q '"end":{"kind":"error","t_s":[^,]*,"node":"hull_forces"' "$TMP/summary.json"
check "the launcher still wrote summary.json" cmp -s "$TMP/summary.json" "$TMP/run/summary.json"

find_node() {  # find_node EXE SCENARIO STDOUT: the pid once the launcher said it started everything
  local pid=""
  for _ in $(seq 1 100); do
    pid=$(pgrep -f -- "$1 --config $2" || true)
    [ -n "$pid" ] && grep -q "started" "$3" 2>/dev/null && break
    sleep 0.1
  done
  echo "$pid"
}

# A hung hull process: stopped, not dead. The integrator must give up after run.node_timeout_s
# (1 s here) and the launcher must still end it (a stopped process takes no SIGTERM).
cp "$TMP/long.ini" "$TMP/hung.ini"
"$LAUNCH" --scenario "$TMP/hung.ini" --set integrator.t_end=3600 --set run.node_timeout_s=1 \
  --out "$TMP/hung" > "$TMP/hung.out" 2> "$TMP/hung.err" &
launcher=$!
hull=$(find_node shipsim-hull "$TMP/hung.ini" "$TMP/hung.out")
check "hung: the run got under way" wait_until_running "$TMP/hung/run.lcmlog"
sleep 1.0
check "hung: the hull process was found" [ -n "$hull" ]
signal_and_wait STOP "$hull" "$launcher"
check "hung: the launcher exits 1 (rc $rc)" [ "$rc" = 1 ]
check_detection hung "$TMP/hung/run.lcmlog" "$TMP/hung.out" "$(resolved run.rpc_retry_s "$TMP/hung/run.lcmlog")" 0 \
  "$TMP/hung/force.lcmlog" SHIPSIM_FORCE_REQUEST "$TMP/hung.err"
check "hung: the error names the silent node" grep -q "hull_forces (shipsim-hull) silent" "$TMP/hung.err"
check "hung: its last event is the error from hull_forces" \
  holds '.end.kind == "error" and .end.node == "hull_forces"' "$TMP/hung/summary.json"
sleep 0.2
check "hung: no process left behind, the stopped one included ($(leftover_processes | tr '\n' ' '))" \
  [ -z "$(leftover_processes)" ]

# The wave process dies 1 s into a 20 s run: the run completes (exit 0) with the trajectory of an
# undisturbed run, bit for bit.
cp "$TMP/long.ini" "$TMP/wave.ini"
"$BIN/shipsim-run" --config "$TMP/wave.ini" --set integrator.t_end=20 --out "$TMP/wave-ref" > /dev/null
"$LAUNCH" --scenario "$TMP/wave.ini" --set integrator.t_end=20 --out "$TMP/wave" \
  > "$TMP/wave.out" 2> "$TMP/wave.err" &
launcher=$!
wave=$(find_node shipsim-wave "$TMP/wave.ini" "$TMP/wave.out")
check "wave: the run got under way (the hull has the sea)" wait_until_running "$TMP/wave/run.lcmlog"
sleep 1.0
check "wave: the wave process was found" [ -n "$wave" ]
kill -KILL $wave
wait $launcher
rc=$?
check "wave: the run completes, exit 0 (rc $rc: $(tail -n 1 "$TMP/wave.err"))" [ "$rc" = 0 ]
check "wave: it reached t_end" \
  holds '.end.kind == "end" and .end.node == "integrator" and (.end.message | startswith("reached t_end"))' "$TMP/wave/summary.json"
"$BIN/shipsim-log" csv "$TMP/wave-ref/run.lcmlog" --channel SHIPSIM_STATE > "$TMP/wave-a.csv"
"$BIN/shipsim-log" csv "$TMP/wave/run.lcmlog" --channel SHIPSIM_STATE | awk -F, '!seen[$1]++' > "$TMP/wave-b.csv"
check "wave: the trajectory is the undisturbed one (201 states)" \
  bash -c "[ \$(wc -l < '$TMP/wave-a.csv') = 202 ] && cmp -s '$TMP/wave-a.csv' '$TMP/wave-b.csv'"
sleep 0.2
check "wave: no process left behind" [ -z "$(leftover_processes)" ]
finish
