# The README's tour "From your hull to a campaign" (issue 26, item 7) as a new user types it: each
# command of that section, taken from README.md itself, runs from a directory laid out like the
# repository (build/bin, scenarios, hulls), exits 0, and prints or writes what its comment says
# ("# prints: TEXT", "# writes: FILE ...").
. "$(dirname "$0")/lib.sh"
T="$TMP/tour"
mkdir -p "$T/build"
ln -s "$BIN" "$T/build/bin"
ln -s "$ROOT/scenarios" "$T/scenarios"
ln -s "$ROOT/hulls" "$T/hulls"
awk '/^## From your hull to a campaign/ { on = 1; next } /^## / { on = 0 } on && /^build\/bin\//' \
  "$ROOT/README.md" > "$TMP/commands"
check "the README's tour has its 5 commands ($(wc -l < "$TMP/commands"))" [ "$(wc -l < "$TMP/commands")" = 5 ]
for tool in shipsim-hydrostatics shipsim-rao shipsim-run shipsim-view shipsim-campaign; do
  check "the tour runs $tool" grep -q "^build/bin/$tool " "$TMP/commands"
done
n=0
while IFS= read -r line; do
  n=$((n + 1))
  cmd=${line%%   # *}
  note=${line#*   # }
  [ "$note" != "$line" ] || note=""
  (cd "$T" && bash -c "$cmd" < /dev/null) > "$TMP/tour$n.out" 2> "$TMP/tour$n.err"
  rc=$?
  check "tour $n: '$cmd' exits 0 (was $rc: $(tail -c 300 "$TMP/tour$n.err"))" [ "$rc" = 0 ]
  check "tour $n: says what it prints or writes" [ -n "$note" ]
  case $note in
    prints:*)
      text=${note#prints: }
      check "tour $n prints '$text'" grep -qF -- "$text" "$TMP/tour$n.out" ;;
    writes:*)
      for f in ${note#writes: }; do
        check "tour $n writes $f" [ -s "$T/$f" ]
      done ;;
    *) check "tour $n: a comment 'prints: ...' or 'writes: ...' ($note)" false ;;
  esac
done < "$TMP/commands"
# The page the tour opens in the browser is the run of step 3.
check "the tour's view.html has the run's data" grep -q 'modified_wigley_stl' "$T/out/wigley/view.html"
finish
