# Shared by the integration tests: runs the calling test inside a private network namespace
# (loopback up, multicast routed on it), so its LCM traffic can reach nothing else, and gives it a
# clean scratch directory. Needs root (CI runs as root).
set -u
if [ -z "${SHIPSIM_IN_NETNS:-}" ]; then
  exec unshare -n env SHIPSIM_IN_NETNS=1 bash "$0" "$@"
fi
ip link set lo up
ip link set lo multicast on
ip route add 224.0.0.0/4 dev lo

ROOT=${SHIPSIM_ROOT:?}
BIN=${SHIPSIM_BIN_DIR:?}
NAME=$(basename "$0" .sh)
TMP=${SHIPSIM_TEST_TMP:-/tmp/shipsim-tests}/$NAME
rm -rf "$TMP"
mkdir -p "$TMP"
export SHIPSIM_BIN_DIR="$BIN"
LAUNCH="$ROOT/scripts/shipsim-launch"
passed=0
failed=0

check() {  # check DESCRIPTION COMMAND...: one assertion
  local what=$1
  shift
  if "$@"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAILED: $what" >&2
  fi
}
# signal_and_wait SIGNAL PID LAUNCHER: sends SIGNAL to a node, waits for the launcher; sets rc (the
# launcher's exit status) and elapsed (seconds from the signal to that exit).
signal_and_wait() {
  kill -"$1" "$2"
  local t0 t1
  t0=$(date +%s.%N)
  wait "$3"
  rc=$?
  t1=$(date +%s.%N)
  elapsed=$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')
}
# wait_until_running LOG: waits (up to 30 s) until the recorder has written the integrator's first
# SHIPSIM_STATE to LOG: every node has started (the hull's tables are built, the sea is in) and the
# run is stepping. "started" from the launcher only means the processes were spawned.
wait_until_running() {
  for _ in $(seq 1 300); do
    grep -qa SHIPSIM_STATE "$1" 2>/dev/null && return 0
    sleep 0.1
  done
  return 1
}
holds() {  # holds JQ-CONDITION FILE: the JSON file satisfies the condition
  jq -e "$1" "$2" > /dev/null
}
# A bad input: exit status 2, one line on stderr that names PATTERN.
expect_error() {  # expect_error WHAT PATTERN COMMAND...
  local what=$1 pattern=$2
  shift 2
  "$@" > "$TMP/out" 2> "$TMP/err"
  local rc=$?
  check "$what: exit status 2 (was $rc)" [ "$rc" = 2 ]
  check "$what: one line on stderr ($(wc -l < "$TMP/err"))" [ "$(wc -l < "$TMP/err")" = 1 ]
  check "$what: names '$pattern' ($(cat "$TMP/err"))" grep -qF -- "$pattern" "$TMP/err"
}
finish() {
  # Loss diagnostics of this namespace (kernel UDP counters), for a failing run's log.
  [ "$failed" = 0 ] || awk '/^Udp:/ { n++ } n == 2 && /^Udp:/ { print "udp: InErrors " $4 ", RcvbufErrors " $6; exit }' /proc/net/snmp >&2
  echo "$NAME: $passed passed, $failed failed"
  [ "$failed" = 0 ]
  exit $?
}
# A private copy of a scenario, so this test's processes can be told apart by their command line.
scenario_copy() {
  local src=$1 dst=$2
  sed "s|^hull = \.\./hulls/|hull = $ROOT/hulls/|" "$src" > "$dst"
}
leftover_processes() {  # processes whose command line names this test's scratch directory
  pgrep -f -- "$TMP" | grep -v "^$$\$" || true
}
