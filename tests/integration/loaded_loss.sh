# Nothing lost on a busy machine: three concurrent launches of the default scenario beside a CPU hog
# and a disk writer (dd ... conv=fsync in a loop), as issue 14 measured it; every log must hold every
# message (no seq gaps). lcm-logger 1.3.1 lost 49 messages over 15 such runs there (its 31-message
# queue fills while its writes block); the launcher's default recorder, shipsim-record, must lose none.
#   LOADED_TRIALS=N (default 1)  trials of three launches each
#   SHIPSIM_RECORDER=lcm-logger  measure the old recorder instead (expected to fail)
# Prints "loaded_loss: recorder R, T trials, L launches, M messages lost" for the bench to collect.
# Timing: nothing is timed. The 120 s limit on each launch is a hang guard (the launch takes
# 10-20 s on the loaded machine); what is asserted is loss (seq gaps) and completion, in both builds.
. "$(dirname "$0")/lib.sh"
trials=${LOADED_TRIALS:-1}
recorder=${SHIPSIM_RECORDER:-shipsim-record}
scenario_copy "$ROOT/scenarios/default.ini" "$TMP/default.ini"

# The load: one busy loop per core (the network's four processes and the recorders compete with
# it) and a writer that forces its data to disk again and again (the recorder's writes stall).
hogs=()
for _ in 1 2; do
  setsid bash -c 'while :; do :; done' &
  hogs+=($!)
done
for w in 1 2; do
  setsid bash -c "while :; do dd if=/dev/zero of='$TMP/dd$w.bin' bs=1M count=${LOADED_DD_MB:-256} conv=fsync status=none; done" &
  hogs+=($!)
done
stop_hogs() {  # each load runs in its own process group (dd included)
  local h
  for h in "${hogs[@]}"; do kill -- "-$h" 2>/dev/null; done
  wait "${hogs[@]}" 2>/dev/null; rm -f "$TMP"/dd*.bin; }
trap stop_hogs EXIT

lost=0
launches=0
for t in $(seq 1 "$trials"); do
  pids=()
  for k in 1 2 3; do
    # Bounded in time: a launch that hangs is killed (and fails the test) after 120 s.
    timeout -s INT 120 "$LAUNCH" --recorder "$recorder" --scenario "$TMP/default.ini" \
      --out "$TMP/t$t-$k" > "$TMP/t$t-$k.stdout" 2> "$TMP/t$t-$k.stderr" &
    pids+=($!)
  done
  for k in 1 2 3; do
    wait "${pids[$((k - 1))]}"
    rc=$?
    launches=$((launches + 1))
    check "trial $t launch $k: exit status 0 (was $rc; $(tail -n 2 "$TMP/t$t-$k.stderr"))" [ "$rc" = 0 ]
    gaps=$(grep -o '"seq_gaps":{[^}]*}' "$TMP/t$t-$k/summary.json" 2>/dev/null |
      grep -o ':[0-9]*' | tr -d ':' | awk '{ s += $1 } END { print s + 0 }')
    lost=$((lost + gaps))
    check "trial $t launch $k: no seq gaps ($gaps messages lost)" [ "$gaps" = 0 ]
    check "trial $t launch $k: reached t_end = 60 s" grep -q '"final_state":{"t_s":60,' "$TMP/t$t-$k/summary.json"
  done
done
stop_hogs
trap - EXIT
echo "loaded_loss: recorder $recorder, $trials trials, $launches launches, $lost messages lost"

# A recorder that gets no CPU for a while (what a loaded machine does to it, made repeatable):
# the recorders are stopped 5 times for 0.2 s during a launch, while the network keeps exchanging
# about 6000 force messages a second. The socket buffer must hold them and the recorder must catch
# up without dropping. lcm-logger (default socket buffer, 31-message queue) loses hundreds here.
"$LAUNCH" --recorder "$recorder" --scenario "$TMP/default.ini" --out "$TMP/stalled" \
  > "$TMP/stalled.stdout" 2> "$TMP/stalled.stderr" &
launch_pid=$!
# Both recorders (main bus and force bus, docs/PROTOCOL.md "Two buses"; one with lcm-logger on a
# single bus) once their logs exist.
rec_pids=""
for _ in $(seq 1 150); do
  rec_pids=$(pgrep -f -- "$recorder.*$TMP/stalled/(run|force).lcmlog" | tr '\n' ' ')
  [ "$(echo $rec_pids | wc -w)" -ge 2 ] && [ -s "$TMP/stalled/run.lcmlog" ] && break
  sleep 0.02
done
check "the stalled run's two recorders were found ($rec_pids)" [ "$(echo $rec_pids | wc -w)" -ge 2 ]
for _ in 1 2 3 4 5; do
  sleep 0.2
  [ -n "$rec_pids" ] && kill -STOP $rec_pids 2>/dev/null
  sleep 0.2
  [ -n "$rec_pids" ] && kill -CONT $rec_pids 2>/dev/null
done
wait "$launch_pid"
rc=$?
check "stalled recorder: launch exit status 0 (was $rc)" [ "$rc" = 0 ]
gaps=$(grep -o '"seq_gaps":{[^}]*}' "$TMP/stalled/summary.json" 2>/dev/null |
  grep -o ':[0-9]*' | tr -d ':' | awk '{ s += $1 } END { print s + 0 }')
echo "loaded_loss: recorder $recorder stopped 5 x 0.2 s: $gaps messages lost"
check "stalled recorder: no seq gaps ($gaps messages lost)" [ "$gaps" = 0 ]
check "stalled recorder: every force request logged" \
  grep -q '"SHIPSIM_FORCE_REQUEST":4800[,}]' "$TMP/stalled/summary.json"
sleep 0.2
check "no process left behind" [ -z "$(leftover_processes)" ]
finish
