# A user's --lcm-url on port P also takes port P + 1 (its force bus, docs/PROTOCOL.md "Two buses"):
# a launch holding either port's lock stops a second one before anything starts (exit 2, one
# line naming the port); a lock whose launcher died is taken over; the locks go with the run.
. "$(dirname "$0")/lib.sh"
scenario_copy "$ROOT/scenarios/default.ini" "$TMP/default.ini"
port=$(( 20000 + RANDOM % 40000 ))
url="udpm://239.255.76.67:$port?ttl=0"
force_lock="/tmp/shipsim-port-$((port + 1)).lock"
rm -rf "/tmp/shipsim-port-$port.lock" "$force_lock"

# Another launch (this shell stands for it: alive) holds the force port.
mkdir "$force_lock" && echo $$ > "$force_lock/pid"
expect_error "force port held" "port $((port + 1)) (the force bus)" \
  "$LAUNCH" --scenario "$TMP/default.ini" --set integrator.t_end=2 --lcm-url "$url" --out "$TMP/held"
check "nothing written when refused" [ ! -e "$TMP/held/run.lcmlog" ]
check "the main port's lock was given back" [ ! -e "/tmp/shipsim-port-$port.lock" ]

# Its launcher died without cleaning up (a pid that no longer runs): taken over.
bash -c 'exit 0' & dead=$!; wait $dead
echo $dead > "$force_lock/pid"
"$LAUNCH" --scenario "$TMP/default.ini" --set integrator.t_end=2 --lcm-url "$url" --out "$TMP/stale" \
  > /dev/null 2> "$TMP/stale.err"
check "stale lock taken over: exit 0 ($(cat "$TMP/stale.err"))" [ $? = 0 ]
check "both locks released after the run" bash -c "[ ! -e '$force_lock' ] && [ ! -e '/tmp/shipsim-port-$port.lock' ]"
finish
