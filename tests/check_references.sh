#!/usr/bin/env bash
# Every citation in the repository resolves inside the repository (issue 27 item 4): a user of the
# project has only the repository, so
#  1. nothing may cite the engineers' reference folder beside the checkout (its name is built in the loop below, so this file cites nothing);
#  2. every `docs/references/<file>.md` exists, and every section it is cited with
#     (`docs/references/<file>.md §N`, also `§N and §M`) is a heading of that file;
#  3. the reference topics are cited by their path, not by a bare file name;
#  4. every other *.md path a file names exists (relative to the repository, to the citing file's
#     folder or to docs/), except the names of files that tools write (listed below).
# Usage: check_references.sh [SOURCE_DIR]
set -u
src=${1:-$(cd "$(dirname "$0")/.." && pwd)}
cd "$src" || exit 2

if git -C "$src" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files | grep -v '^viewer/third_party/')
else
  mapfile -t files < <(find . -path ./build -prune -o -path ./.git -prune -o \
    -path ./viewer/third_party -prune -o -type f -print | sed 's|^\./||')
fi
# Text files only.
mapfile -t files < <(printf '%s\n' "${files[@]}" | while read -r f; do [ -f "$f" ] && echo "$f"; done |
  xargs -d '\n' grep -lI '')

fail=0
bad() { echo "check_references: $*" >&2; fail=1; }

# 1. The folder beside the checkout (spelled in two pieces so that this file does not match).
up='\.\./'
for pat in "${up}shared" "shared/reference" "shared/DESIGN"; do
  while IFS= read -r hit; do bad "cites a file outside the repository: $hit"; done \
    < <(grep -nE "$pat" "${files[@]}" /dev/null | grep -v '^tests/check_references.sh:')
done

# 2. docs/references/<file>.md and its sections.
has_section() {  # file section
  grep -qE "^#+ $2([. ]|\$)" "$1" || grep -qE "^#+ .*\(paper §$2\)" "$1"
}
while IFS= read -r hit; do
  where=${hit%%:*}; rest=${hit#*:}; rest=${rest#*:}
  doc=$(printf '%s' "$rest" | grep -oE 'docs/references/[A-Za-z0-9_-]+\.md' | head -1)
  if [ ! -f "$doc" ]; then bad "$where cites $doc, which does not exist"; continue; fi
  for sec in $(printf '%s' "$rest" | grep -oE '§[0-9]+(\.[0-9]+)*' | tr -d '§'); do
    has_section "$doc" "$sec" || bad "$where cites $doc §$sec, which has no such section"
  done
done < <(grep -noE 'docs/references/[A-Za-z0-9_-]+\.md`?( §[0-9]+(\.[0-9]+)*((, | and | / )§[0-9]+(\.[0-9]+)*)*)?' \
           "${files[@]}" /dev/null)

# 3. Bare names of the reference topics (inside docs/references/ a relative name is a link).
topics='(ship_physics|capsize_physics|integrators|lcm|paper|architecture|DESIGN|yeak-maimun[A-Za-z-]*)\.md'
while IFS= read -r hit; do
  case "$hit" in docs/references/*) continue ;; esac
  bad "cites a reference by a bare name (write docs/references/<file>.md §N): $hit"
done < <(grep -nE "(^|[^A-Za-z0-9_./-])$topics" "${files[@]}" /dev/null)

# 4. Every other *.md path. Names that tools write, not citations:
outputs=' sweep.md study.md OUT.md stiffness.md report.md table.md '
while IFS= read -r hit; do
  where=${hit%%:*}; token=${hit#*:}; token=${token#*:}
  case "${token:0:1}" in [A-Za-z0-9_./-]) ;; *) token=${token:1} ;; esac  # drop the character before it
  case "$token" in /*) continue ;; esac   # absolute, URL or "${dir}/x.md": not a citation
  case "$outputs" in *" ${token##*/} "*) continue ;; esac
  dir=${where%/*}; [ "$dir" = "$where" ] && dir=.
  [ -f "$token" ] || [ -f "$dir/$token" ] || [ -f "docs/$token" ] ||
    bad "$where cites $token, which does not exist in the repository"
done < <(grep -noE '(^|[^$A-Za-z0-9_./{}-])[A-Za-z0-9_./-]*[A-Za-z0-9_-]\.md' "${files[@]}" /dev/null |
           grep -v '^tests/check_references.sh:')

if [ "$fail" = 0 ]; then echo "check_references: every citation resolves (${#files[@]} files)"; fi
exit "$fail"
