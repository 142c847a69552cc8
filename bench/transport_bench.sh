#!/usr/bin/env bash
# Transport benchmark (issue 14): in one session, medians of REPEATS runs each,
#  - the bare LCM round trip (shipsim-lcm-rtt) of the force messages' size and of 200/2000/20000 B;
#  - the capsize scenario through the process network (shipsim-launch; two buses, and one bus as
#    before issue 14) and in one process
#    (shipsim-run) for merson (h = 0.01 s), rk4 and radau-iia-3 (the scenario's h): wall time per
#    force round trip, its ratio to the bare round trip, and the real-time factor.
# Writes docs/results/transport.md.
#   bench/transport_bench.sh [REPEATS]      (default 5; root: runs in a private network namespace)
set -u
if [ -z "${SHIPSIM_IN_NETNS:-}" ]; then
  exec unshare -n env SHIPSIM_IN_NETNS=1 bash "$0" "$@"
fi
ip link set lo up; ip link set lo multicast on; ip route add 224.0.0.0/4 dev lo
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
. "$root/bench/provenance.sh"
provenance=$(provenance "$root")  # taken before the run: the tree it ran from
bin=${SHIPSIM_BIN_DIR:-$root/build/bin}
export SHIPSIM_BIN_DIR="$bin"
repeats=${1:-5}
scenario="$root/scenarios/capsize.ini"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

num() { grep -o "\"$1\":[-0-9.e+]*" "$2" | head -n 1 | cut -d: -f2; }
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
# The payload size of the first event on CHANNEL in an .lcmlog (LCM event-log format: magic,
# eventnum, timestamp, channel length, data length, all big-endian, then channel and data).
event_size() {  # event_size LOG CHANNEL
  head -c 1000000 "$1" | od -An -v -tu1 | tr -s ' ' '\n' | grep -v '^$' | awk -v want="$2" '
    { b[n++] = $1 }
    END {
      i = 0
      while (i + 28 <= n) {
        cl = ((b[i+20] * 256 + b[i+21]) * 256 + b[i+22]) * 256 + b[i+23]
        dl = ((b[i+24] * 256 + b[i+25]) * 256 + b[i+26]) * 256 + b[i+27]
        ch = ""
        for (k = 0; k < cl; k++) ch = ch sprintf("%c", b[i + 28 + k])
        if (ch == want) { print dl; exit }
        i += 28 + cl + dl
      }
    }'
}

methods=(merson rk4 radau-iia-3)
declare -A wire eval_rt
method_sets() {  # the --set arguments of one method
  case "$1" in
    merson) echo "--method merson --set integrator.h=0.01" ;;
    *) echo "--method $1" ;;
  esac
}

# Network (two buses, and one bus as before issue 14: a main URL on port 65535 has no next port,
# so the force traffic shares it, docs/PROTOCOL.md "Two buses") and in-process runs, interleaved so
# that all see the same machine load.
for m in "${methods[@]}"; do
  for col in net one run; do : > "$tmp/$m.${col}_us"; : > "$tmp/$m.${col}_rt"; done
  : >> "$tmp/rtt_interleaved"
  for i in $(seq 1 "$repeats"); do
    # The two-bus run records its stages (common/lcm/stage_times.hpp: a clock read at each
    # boundary, about 0.1 µs per round trip in all) into $tmp/$m.stages$i/stages_<node>.json.
    mkdir -p "$tmp/$m.stages$i"
    # shellcheck disable=SC2046
    SHIPSIM_STAGE_TIMES="$tmp/$m.stages$i" \
      "$root/scripts/shipsim-launch" --scenario "$scenario" $(method_sets "$m") --out "$tmp/$m.launch$i" \
      > /dev/null 2>&1
    # shellcheck disable=SC2046
    "$root/scripts/shipsim-launch" --scenario "$scenario" $(method_sets "$m") --out "$tmp/$m.onebus$i" \
      --lcm-url 'udpm://239.255.76.67:65535?ttl=0' > /dev/null 2>&1
    # shellcheck disable=SC2046
    "$bin/shipsim-run" --config "$scenario" $(method_sets "$m") --out "$tmp/$m.run$i" > /dev/null
    # The bare round trip at the force messages' size, interleaved with the runs, so that the
    # ratios compare figures taken under the same load (the table of sizes below is measured after).
    if [ -z "${force_size:-}" ]; then
      req=$(event_size "$tmp/$m.launch$i/force.lcmlog" SHIPSIM_FORCE_REQUEST)
      rep=$(event_size "$tmp/$m.launch$i/force.lcmlog" SHIPSIM_FORCE_REPLY)
      [ -n "$req" ] && [ -n "$rep" ] || { echo "transport_bench: no force messages in $tmp/$m.launch$i/force.lcmlog" >&2; exit 1; }
      force_size=$(( (req + rep + 1) / 2 ))
      [ "$force_size" -lt 8 ] && force_size=8
    fi
    "$bin/shipsim-lcm-rtt" --size "$force_size" --count 2000 --json > "$tmp/rtt.json"
    num median_us "$tmp/rtt.json" >> "$tmp/rtt_interleaved"
    for k in launch onebus run; do
      s="$tmp/$m.$k$i/summary.json"
      w=$(num wall_s "$s"); c=$(num force_round_trips "$s")
      t=$(grep -o '"final_state":{"t_s":[0-9.e+-]*' "$s" | cut -d: -f3)
      case $k in launch) col=net ;; onebus) col=one ;; *) col=run ;; esac
      awk -v w="$w" -v c="$c" 'BEGIN { print 1e6 * w / c }' >> "$tmp/$m.${col}_us"
      awk -v w="$w" -v t="$t" 'BEGIN { print t / w }' >> "$tmp/$m.${col}_rt"
      echo "$c" > "$tmp/$m.${col}_calls"
    done
  done
done

# The force messages' size, from a log of the network run: the round trip carries a request one way
# and a reply the other; the bare round trip is timed at their mean size.
# (req, rep and force_size: from the first two-bus run's force.lcmlog, above)

rtt_rows=""
for size in "$force_size" 200 2000 20000; do
  : > "$tmp/med"; : > "$tmp/p99"
  for _ in $(seq 1 "$repeats"); do
    "$bin/shipsim-lcm-rtt" --size "$size" --count 2000 --json > "$tmp/rtt.json"
    num median_us "$tmp/rtt.json" >> "$tmp/med"
    num p99_us "$tmp/rtt.json" >> "$tmp/p99"
  done
  label=$size
  [ "$size" = "$force_size" ] && label="$size (force messages)"
  rtt_rows+=$(awk -v s="$label" -v m="$(median < "$tmp/med")" -v p="$(median < "$tmp/p99")" \
    'BEGIN { printf "| %s | %.1f | %.1f |", s, m, p }')$'\n'
done

# Where a network round trip's time goes, per method: every stage the integrator and the hull time
# (count x mean, per force round trip of the run; medians over the repeats), and what is left of
# the integrator's wait for a reply once the hull's own stages are taken out: the wire (two LCM
# transfers with their wake-ups, what the bare round trip measures).
rtt_force=$(median < "$tmp/rtt_interleaved")  # the ratios' denominator
stage_per_rt() {  # stage_per_rt METHOD NODE STAGE: median over runs of count*mean/force round trips
  local i
  for i in $(seq 1 "$repeats"); do
    local f="$tmp/$1.stages$i/stages_$2.json" c
    c=$(num force_round_trips "$tmp/$1.launch$i/summary.json")
    [ -f "$f" ] || continue
    jq -r --arg s "$3" --argjson c "$c" '(.[$s] // {count: 0, mean_us: 0}) | .count * .mean_us / $c' "$f"
  done | median
}
stage_median() {  # stage_median METHOD NODE STAGE: median over runs of the stage's median
  local i
  for i in $(seq 1 "$repeats"); do
    local f="$tmp/$1.stages$i/stages_$2.json"
    [ -f "$f" ] && jq -r --arg s "$3" '(.[$s] // {median_us: 0}) | .median_us' "$f"
  done | median
}
stages=("integrator|integrator: between round trips" "integrator|integrator: wait for rudder command"
  "integrator|integrator: pack request" "integrator|integrator: encode and send request"
  "integrator|integrator: wait for reply" "hull_forces|decode SHIPSIM_FORCE_REQUEST"
  "hull_forces|hull: evaluate forces" "hull_forces|hull: encode and send reply"
  "integrator|decode SHIPSIM_FORCE_REPLY" "integrator|integrator: unpack reply")
stage_rows=""
for m in "${methods[@]}"; do
  for e in "${stages[@]}"; do
    node=${e%%|*}; st=${e#*|}
    stage_rows+=$(awk -v m="$m" -v s="$st" -v a="$(stage_median "$m" "$node" "$st")" \
      -v b="$(stage_per_rt "$m" "$node" "$st")" 'BEGIN { printf "| %s | %s | %.1f | %.1f |", m, s, a, b }')$'\n'
  done
  # The request's send and the wait together: the hull, woken by the send, may preempt the
  # integrator inside it. The hull's own send is part of the wire (its reply's transfer), as the
  # pong's is in the bare round trip.
  wait_rt=$(awk -v a="$(stage_per_rt "$m" integrator "integrator: wait for reply")" \
    -v b="$(stage_per_rt "$m" integrator "integrator: encode and send request")" 'BEGIN { print a + b }')
  hull_rt=0
  for st in "decode SHIPSIM_FORCE_REQUEST" "hull: evaluate forces"; do
    hull_rt=$(awk -v a="$hull_rt" -v b="$(stage_per_rt "$m" hull_forces "$st")" 'BEGIN { print a + b }')
  done
  dec_rt=$(stage_per_rt "$m" integrator "decode SHIPSIM_FORCE_REPLY")
  stage_rows+=$(awk -v m="$m" -v w="$wait_rt" -v h="$hull_rt" -v d="$dec_rt" -v n="$(median < "$tmp/$m.net_us")" \
    'BEGIN { printf "| %s | **the wire: send and wait - the hull'"'"'s decode and evaluation - the reply'"'"'s decode** | | **%.1f** |\n| %s | (wall time per round trip) | | %.1f |", m, w - h - d, m, n }')$'\n'
  wire[$m]=$(awk -v w="$wait_rt" -v h="$hull_rt" -v d="$dec_rt" 'BEGIN { print w - h - d }')
  eval_rt[$m]=$hull_rt
done

out="$root/docs/results/transport.md"
mkdir -p "$(dirname "$out")"
{
  echo "# Transport: LCM round trip and the capsize scenario"
  echo
  echo "Generated by \`bench/transport_bench.sh $repeats\` on $(date -u +%Y-%m-%d) in a private network namespace"
  echo "(loopback), from $provenance."
  echo "Every figure is the median of $repeats runs made in the same session; the machine is shared, so"
  echo "compare the columns of one table, not tables of different days."
  echo
  echo "## Bare LCM round trip (\`shipsim-lcm-rtt --count 2000\`, ping and pong processes)"
  echo
  echo "The force messages are $req B (request) and $rep B (reply); the first row is timed at their mean."
  echo
  echo "| message size [B] | median [µs] | p99 [µs] |"
  echo "|---|---|---|"
  printf '%s' "$rtt_rows"
  echo
  echo "## Capsize scenario (\`scenarios/capsize.ini\`), per force round trip"
  echo
  echo "The ratios divide by the bare round trip at the force messages' size measured between the runs"
  echo "(one after every repeat of every method, $(wc -l < "$tmp/rtt_interleaved") in all): median $(printf %.1f "$rtt_force") µs."
  echo
  echo "Wall time of the integration (first state to last) divided by the run's force round trips"
  echo "(batched calls); merson at h = 0.01 s, the others at the scenario's h."
  echo
  echo "| method | force round trips (network / one process) | network, two buses [µs] | / bare round trip | network, one bus (before) [µs] | / bare round trip | one process [µs] | two buses / one process | real-time factor: two buses, one bus, one process |"
  echo "|---|---|---|---|---|---|---|---|---|"
  for m in "${methods[@]}"; do
    awk -v m="$m" -v cn="$(cat "$tmp/$m.net_calls")" -v cr="$(cat "$tmp/$m.run_calls")" \
      -v n="$(median < "$tmp/$m.net_us")" -v o="$(median < "$tmp/$m.one_us")" \
      -v r="$(median < "$tmp/$m.run_us")" -v b="$rtt_force" -v rn="$(median < "$tmp/$m.net_rt")" \
      -v ro="$(median < "$tmp/$m.one_rt")" -v rr="$(median < "$tmp/$m.run_rt")" 'BEGIN {
      printf "| %s | %d / %d | %.1f | %.2f | %.1f | %.2f | %.2f | %.1f | %.1f, %.1f, %.1f |\n",
        m, cn, cr, n, n / b, o, o / b, r, n / r, rn, ro, rr }'
  done
  echo
  echo "Goals (issue 14): network / bare round trip <= 1.2; one process >= 500x real time for merson."
  echo
  echo "## Where a network round trip's time goes (two buses)"
  echo
  echo "Stage timing (\`SHIPSIM_STAGE_TIMES\`, common/lcm/stage_times.hpp) of the two-bus runs: each"
  echo "stage's median duration, and its total over the run divided by the run's force round trips"
  echo "(medians over the $repeats runs), so the integrator's stages add up to the wall time per round"
  echo "trip. The hull's decode and evaluation and the reply's decode happen while the integrator sends"
  echo "(the woken hull may preempt it there) or waits; the rest of that time is the wire: two LCM"
  echo "transfers (both sends included) with the wake-ups of both ends, which is what the bare round trip"
  echo "measures ($(printf %.1f "$rtt_force") µs here). The integrator's stages between round trips include its waits for"
  echo "the autopilot's rudder command (one per output state, shown apart)."
  echo
  echo "| method | stage | median [µs] | per force round trip [µs] |"
  echo "|---|---|---|---|"
  printf '%s' "$stage_rows"
  echo
  for m in "${methods[@]}"; do
    awk -v m="$m" -v w="${wire[$m]}" -v b="$rtt_force" -v e="${eval_rt[$m]}" -v n="$(median < "$tmp/$m.net_us")" 'BEGIN {
      printf "%s: the wire %.1f µs per round trip = %.2f x the bare round trip; the floor (the bare round trip\n", m, w, w / b
      printf "plus the hull'"'"'s decode and evaluation, %.1f µs) is %.1f µs, and the run takes %.2f x that.\n", e, b + e, n / (b + e) }'
    echo
  done
  echo "Why that is the floor: a round trip is two LCM 1.3.1 udpm transfers. Each send delivers the"
  echo "datagram to every socket on the bus's port (the sender's own too: multicast loopback), and each"
  echo "receiving process has LCM's receive thread woken, which hands the message to the handling thread"
  echo "through a pipe: two wake-ups per message at each end, about 4 per round trip, on 2 shared cores."
  echo "The bare round trip pays exactly these. The recorders add none (shipsim-record's tap is drained"
  echo "every 5 ms, logger/udpm_tap.hpp); what is left above the floor is the run's other processes and"
  echo "the machine's load at the moment (compare the bare round trip's p99)."
} > "$out"
cat "$out"
