#!/usr/bin/env bash
# Tests of the gsa command-line tool: every subcommand on a real mesh, every
# format, and each case of bad input (exit code, a message naming the
# problem, no output file left, the input unchanged).
# Usage: test_gsa.sh GSA DATA_DIR WORK_DIR
set -u
gsa=$1; data=$2; work=$3
rm -rf "$work"; mkdir -p "$work"; cd "$work" || exit 1
passed=0; failed=0
pass() { passed=$((passed + 1)); }
fail() { failed=$((failed + 1)); echo "FAILED: $*"; }

# expect CODE PATTERN OUTPUT -- command...: exit code, stderr matching PATTERN,
# OUTPUT (if not "-") not created.
expect() {
  local code=$1 pattern=$2 output=$3; shift 4
  local err rc
  err=$("$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -ne "$code" ]; then fail "$* -> exit $rc, expected $code ($err)"; return; fi
  if ! grep -qiE -- "$pattern" <<<"$err"; then fail "$* -> message '$err' lacks /$pattern/"; return; fi
  if [ "$output" != "-" ] && [ -e "$output" ]; then fail "$* -> left $output"; return; fi
  if ls -a | grep -q "gsa-partial"; then fail "$* -> left a partial file"; return; fi
  pass
}
ok() { if "$@" >/dev/null 2>&1; then pass; else fail "$* -> exit $?"; fi; }
# repaired PATTERN OUTPUT -- command...: succeeds, says PATTERN, writes OUTPUT.
repaired() {
  local pattern=$1 output=$2; shift 3
  local err rc
  err=$("$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -ne 0 ]; then fail "$* -> exit $rc ($err)"; return; fi
  if ! grep -qiE -- "$pattern" <<<"$err"; then fail "$* -> message '$err' lacks /$pattern/"; return; fi
  if [ ! -s "$output" ]; then fail "$* -> no $output"; return; fi
  pass
}

cp "$data/fandisk.off" in.off
sum_before=$(md5sum in.off | cut -d' ' -f1)

# --- the subcommands on a real mesh, in every format
ok "$gsa" approximate in.off out.off --quiet --stats stats.json --patches patches.ply
ok grep -q '"hausdorff_percent_of_diagonal"' stats.json
ok grep -q 'element face' patches.ply
for ext in obj ply stl off; do
  ok "$gsa" approximate in.off "round.$ext" --quiet --level 1
  ok "$gsa" approximate "round.$ext" "again.$ext" --quiet --level 1
done
ok "$gsa" features in.off features.ply --level 2
ok test -s features.polylines.txt
ok "$gsa" persistence in.off persistence.ply --rotations 10
ok grep -qa 'property double persistence' persistence.ply
ok "$gsa" distance in.off out.off
ok "$gsa" --help
for c in approximate features persistence distance; do ok "$gsa" "$c" --help; done
# progress: one line per iteration on stderr
if [ "$("$gsa" approximate in.off prog.off 2>&1 >/dev/null | grep -c '^iteration ')" -ge 1 ]; then pass; else fail "no progress lines"; fi

# every output vertex is an input vertex with identical coordinates (awk
# parses both texts into doubles)
awk 'FNR==1 && NR==1 {next} NR==FNR { if (FNR==2) {n=$1; next} if (FNR<=n+2) seen[$1+0 " " $2+0 " " $3+0]=1; next }
     FNR==2 {m=$1; next} FNR>2 && FNR<=m+2 { if (!(($1+0 " " $2+0 " " $3+0) in seen)) bad++ }
     END { exit bad > 0 }' in.off out.off && pass || fail "output vertices are not input vertices"

# --- bad input
mkdir folder
expect 1 "usage" - -- "$gsa"
expect 1 "unknown command" - -- "$gsa" frobnicate
expect 2 "no such file" o.off -- "$gsa" approximate missing.off o.off
mkdir -p dir.off
expect 2 "not a regular file" o.off -- "$gsa" approximate dir.off o.off
: > empty.off
expect 2 "empty file" o.off -- "$gsa" approximate empty.off o.off
head -c 4096 /dev/urandom > random.off
expect 2 "cannot parse|no faces|not a valid" o.off -- "$gsa" approximate random.off o.off
head -c 2000 in.off > truncated.off
expect 2 "cannot parse|not a valid" o.off -- "$gsa" approximate truncated.off o.off
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n' > out_of_range.off
expect 2 "cannot parse|uses vertex" o.off -- "$gsa" approximate out_of_range.off o.off
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\nnan 1 0\n0 0 1\n3 0 1 2\n3 0 2 3\n' > nan.off
expect 2 "finite|cannot parse" o.off -- "$gsa" approximate nan.off o.off
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\ninf 1 0\n0 0 1\n3 0 1 2\n3 0 2 3\n' > inf.off
expect 2 "finite|cannot parse" o.off -- "$gsa" approximate inf.off o.off
printf 'OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n' > points.off
expect 2 "no faces" o.off -- "$gsa" approximate points.off o.off
printf 'OFF\n4 4 0\n1e300 0 0\n0 1e300 0\n0 0 1e300\n0 0 0\n3 0 1 2\n3 0 3 1\n3 1 3 2\n3 2 3 0\n' > huge.off
expect 2 "1e150" o.off -- "$gsa" approximate huge.off o.off
expect 1 "input file" - -- "$gsa" approximate in.off in.off
expect 1 "input file" - -- "$gsa" approximate in.off ./in.off
expect 3 "does not exist" nowhere/o.off -- "$gsa" approximate in.off nowhere/o.off
# a folder nobody may write to, root included
expect 3 "cannot write" /proc/gsa-o.off -- "$gsa" approximate in.off /proc/gsa-o.off
expect 1 "extension" o.xyz -- "$gsa" approximate in.off o.xyz
expect 1 "extension" o.off -- "$gsa" approximate in.xyz o.off
expect 1 "--level" o.off -- "$gsa" approximate in.off o.off --level -1
expect 1 "--level" o.off -- "$gsa" approximate in.off o.off --level 99
expect 1 "--iterations" o.off -- "$gsa" approximate in.off o.off --iterations 0
expect 1 "--seed" o.off -- "$gsa" approximate in.off o.off --seed abc
expect 1 "--max-angle" o.off -- "$gsa" approximate in.off o.off --max-angle 0
expect 1 "unknown option" o.off -- "$gsa" approximate in.off o.off --frobnicate
expect 1 "needs a value" o.off -- "$gsa" approximate in.off o.off --level

# --- inputs that are repaired, and said so
printf 'OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n' > quad.off
repaired "triangulated" q.off -- "$gsa" approximate quad.off q.off --level 1
printf 'OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n1 0 0\n0 0 1\n3 0 1 2\n3 0 4 3\n' > duplicated.off
repaired "repaired" d.off -- "$gsa" approximate duplicated.off d.off --level 1
# three triangles on one edge: a non-manifold edge, split by the repair
printf 'OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n' > nonmanifold.off
repaired "repaired" nm.off -- "$gsa" approximate nonmanifold.off nm.off --level 1
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n3 0 1 2\n3 0 2 3\n' > zero_area.off
ok "$gsa" approximate zero_area.off z.off --level 1 --quiet
printf 'OFF\n5 1 0\n0 0 0\n1 0 0\n0 1 0\n5 5 5\n6 6 6\n3 0 1 2\n' > isolated.off
ok "$gsa" approximate isolated.off iso.off --level 1 --quiet
# several connected components: two copies of a tetrahedron, apart
printf 'OFF\n8 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 0 0\n6 0 0\n5 1 0\n5 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n' > two.off
ok "$gsa" approximate two.off two_out.off --quiet
ok grep -q '^8 8' two_out.off

# the input is never modified
[ "$(md5sum in.off | cut -d' ' -f1)" = "$sum_before" ] && pass || fail "the input was modified"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
