# Sourced by the bench writers: where and from what a result file came, in one line, so every file
# in docs/results/ says the commit (with "+changes" when the tree differed from it) and the machine
# it was generated on.
#   provenance ROOT   ->  commit 1a2b3c4 (+changes), 2 CPUs (Intel(R) Xeon(R) ...), Linux 6.1.0
provenance_commit() {
  local root=$1 c
  c=$(git -C "$root" rev-parse --short=12 HEAD 2>/dev/null) || { echo unknown; return; }
  # (build outputs are ignored; a change to any tracked file but the generated docs/ marks the
  # result: a regeneration pass writes docs/ as it goes, and those outputs are not its inputs)
  if ! git -C "$root" diff --quiet HEAD -- . ':(exclude)docs' 2>/dev/null; then c="$c (+changes)"; fi
  echo "$c"
}
provenance_machine() {
  echo "$(nproc) CPUs ($(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')), Linux $(uname -r)"
}
provenance() {
  echo "commit $(provenance_commit "$1"), $(provenance_machine)"
}
