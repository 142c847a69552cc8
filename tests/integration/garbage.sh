# Garbage on our channels: while a run is under way, shipsim-inject (tests/tools/inject.cpp)
# publishes every kind of malformed message on every channel a node subscribes to (wrong
# fingerprints, empty, short, truncated and padded buffers, forged array and string lengths up to
# 2^31 - 1, batch sizes beyond 64, NaN and infinite numbers) and spoofs answers carrying the ids
# the integrator waits for. The run must complete as if nothing happened: exit 0, t_end reached, a
# trajectory bit-identical to a clean run's, and each node's warning counting exactly what was
# sent to the channels it reads. The log, garbage included, must still read.
. "$(dirname "$0")/lib.sh"
scenario_copy "$ROOT/scenarios/default.ini" "$TMP/default.ini"
sets=(--set integrator.t_end=60)

"$LAUNCH" --scenario "$TMP/default.ini" "${sets[@]}" --out "$TMP/clean" > "$TMP/clean.out" 2> "$TMP/clean.err"
check "clean run: exit 0" [ $? = 0 ]
check "clean run: no warning ($(grep -c warning "$TMP/clean.err"))" [ "$(grep -c 'warning' "$TMP/clean.err")" = 0 ]

port=$(( 20000 + RANDOM % 40000 ))
url="udpm://239.255.76.67:$port?ttl=0"
"$BIN/shipsim-inject" --lcm-url "$url" --wait-seq 3 --spoof 24 > "$TMP/inject.out" 2> "$TMP/inject.err" &
injector=$!
"$LAUNCH" --scenario "$TMP/default.ini" "${sets[@]}" --lcm-url "$url" --out "$TMP/dirty" > "$TMP/dirty.out" 2> "$TMP/dirty.err"
rc=$?
wait $injector
irc=$?
check "injector finished while the run was under way (rc $irc: $(cat "$TMP/inject.err"))" [ "$irc" = 0 ]
check "run under garbage: exit 0 (was $rc; $(tail -n 3 "$TMP/dirty.err"))" [ "$rc" = 0 ]
check "run under garbage: reached t_end" grep -q '"final_state":{"t_s":60,' "$TMP/dirty/summary.json"

# The trajectory: every state the integrator published (each seq once: a re-sent state is logged
# twice), without the injected ones, which all carry a NaN or an infinity.
states() {
  "$BIN/shipsim-log" csv "$1" --channel SHIPSIM_STATE | grep -viE 'nan|inf' | awk -F, '!seen[$0]++'
}
states "$TMP/clean/run.lcmlog" > "$TMP/clean.csv"
states "$TMP/dirty/run.lcmlog" > "$TMP/dirty.csv"
check "clean log has 601 states ($(($(wc -l < "$TMP/clean.csv") - 1)))" [ "$(wc -l < "$TMP/clean.csv")" = 602 ]
check "trajectory under garbage bit-identical to the clean run (17 digits)" cmp -s "$TMP/clean.csv" "$TMP/dirty.csv"
injected_states=$("$BIN/shipsim-log" csv "$TMP/dirty/run.lcmlog" --channel SHIPSIM_STATE | grep -ciE 'nan|inf')
check "the log holds the injected non-finite states ($injected_states)" [ "$injected_states" -ge 24 ]
"$BIN/shipsim-log" summary "$TMP/dirty/run.lcmlog" --json > "$TMP/dirty.json"
check "the log with garbage reads cleanly (summary exit 0)" [ $? = 0 ]
bad=$(grep -o '"bad_messages":[0-9]*' "$TMP/dirty.json" | cut -d: -f2)
check "the summary counts the undecodable messages ($bad)" [ "${bad:-0}" -gt 0 ]

# Each node's warning: "prog: warning: rejected N malformed messages: CH n (...); CH n (...)".
expect() { awk -v c="$1" '$1 == "expect" && $2 == c { print $3 }' "$TMP/inject.out"; }
counted() {  # counted PROG CHANNEL
  grep "^$1: warning: rejected" "$TMP/dirty.err" | grep -o "$2 [0-9]*" | awk '{ print $2 }'
}
same_positive_count() { [ -n "$1" ] && [ "$1" -gt 0 ] && [ "$2" = "$1" ]; }
for pair in shipsim-hull:SHIPSIM_FORCE_REQUEST shipsim-hull:SHIPSIM_WAVE_FIELD shipsim-hull:SHIPSIM_EVENT \
            shipsim-integrator:SHIPSIM_FORCE_REPLY shipsim-integrator:SHIPSIM_RUDDER_CMD \
            shipsim-integrator:SHIPSIM_HULL_PROPERTIES \
            shipsim-autopilot:SHIPSIM_STATE shipsim-autopilot:SHIPSIM_EVENT; do
  prog=${pair%%:*}
  ch=${pair#*:}
  e=$(expect "$ch")
  c=$(counted "$prog" "$ch")
  check "$prog rejected and counted every message injected on $ch (sent ${e:-?}, counted ${c:-none})" \
    same_positive_count "$e" "$c"
done
for reason in "wrong fingerprint" truncated "bad length" "trailing bytes" non-finite "bad batch size"; do
  check "the warnings name '$reason'" grep -q "$reason" "$TMP/dirty.err"
done
check "no node crashed (no error line)" [ "$(grep -c 'error' "$TMP/dirty.err")" = 0 ]
sleep 0.2
check "no process left behind ($(leftover_processes | tr '\n' ' '))" [ -z "$(leftover_processes)" ]
finish
