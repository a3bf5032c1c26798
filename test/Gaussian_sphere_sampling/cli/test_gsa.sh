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
ok "$gsa" approximate in.off out.off --quiet --measure --stats stats.json --patches patches.ply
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
# its progress: a line after the last orientation at least, none when quiet
if "$gsa" persistence in.off persistence.ply --rotations 10 2>&1 >/dev/null | grep -q '^orientation 10 of 10, '; then pass
else fail "gsa persistence prints no progress line"; fi
if [ -z "$("$gsa" persistence in.off persistence.ply --rotations 10 --quiet 2>&1 >/dev/null)" ]; then pass
else fail "gsa persistence --quiet prints on stderr"; fi
ok "$gsa" distance in.off out.off
ok "$gsa" --help
# the version of the project, from the build
if [[ "$("$gsa" --version)" =~ ^gsa\ [0-9]+\.[0-9]+\.[0-9]+$ ]]; then pass; else fail "gsa --version -> '$("$gsa" --version 2>&1)'"; fi
for c in approximate features persistence distance; do ok "$gsa" "$c" --help; done
# progress: one line per iteration on stderr
if [ "$("$gsa" approximate in.off prog.off 2>&1 >/dev/null | grep -c '^iteration ')" -ge 1 ]; then pass; else fail "no progress lines"; fi

# progress while reading, unless --quiet
err=$("$gsa" approximate in.off prog.off 2>&1 >/dev/null)
if grep -q '^reading in.off' <<<"$err" && grep -qE '^read 6475 vertices, 12946 faces in [0-9.]+ s' <<<"$err"; then pass
else fail "no reading progress: '$err'"; fi
err=$("$gsa" approximate in.off prog.off --quiet 2>&1 >/dev/null)
[ -z "$err" ] && pass || fail "--quiet still says '$err'"

# measuring is opt-in; the times of --stats add up
out=$("$gsa" approximate in.off m.off --quiet --stats plain.json)
if grep -q 'Hausdorff' <<<"$out" || grep -q 'hausdorff\|measure_seconds' plain.json; then fail "measured without --measure"; else pass; fi
out=$("$gsa" approximate in.off m.off --quiet --measure --stats measured.json)
grep -qE '^Hausdorff: +[0-9.e-]+ % ' <<<"$out" && pass || fail "--measure prints no distance: '$out'"
# seconds NAME FILE: the value of "NAME_seconds" in FILE
seconds() { sed -n "s/.*\"$1_seconds\": \([0-9.e+-]*\).*/\1/p" "$2"; }
for f in plain.json measured.json; do
  r=$(seconds read $f); a=$(seconds algorithm $f); w=$(seconds write $f); t=$(seconds total $f)
  m=$(seconds measure $f); [ -z "$m" ] && m=0
  if [ -n "$r" ] && [ -n "$a" ] && [ -n "$w" ] && [ -n "$t" ] &&
     awk -v r="$r" -v a="$a" -v w="$w" -v m="$m" -v t="$t" \
       'BEGIN { s = r + a + w + m; exit !(r > 0 && a > 0 && s <= t * 1.0001 + 1e-6 && t - s <= 0.05 * t + 0.01) }'; then pass
  else fail "$f: read $r + algorithm $a + write $w + measure $m do not add up to total $t"; fi
done
[ -n "$(seconds measure measured.json)" ] && pass || fail "no measure_seconds with --measure"
grep -qE '"hausdorff_precision_percent_of_diagonal": [0-9.e-]+' measured.json && pass ||
  fail "no hausdorff_precision_percent_of_diagonal with --measure"

# a flat output over a flat input measures as zero (CGAL's bounded-error
# Hausdorff distance took 47 s on this grid of 20,000 faces, 12.9 GB and 50
# minutes at 1M faces); distance says the same
awk -v n=100 'BEGIN {
  printf "OFF\n%d %d 0\n", (n + 1) * (n + 1), 2 * n * n
  for(j = 0; j <= n; ++j) for(i = 0; i <= n; ++i) printf "%d %d 0\n", i, j
  for(j = 0; j < n; ++j) for(i = 0; i < n; ++i) {
    a = j * (n + 1) + i
    printf "3 %d %d %d\n3 %d %d %d\n", a, a + 1, a + n + 2, a, a + n + 2, a + n + 1 } }' > flat.off
out=$("$gsa" approximate flat.off flat_out.off --vertices 300 --quiet --measure)
grep -qE '^Hausdorff: +0 % of the diagonal \(mean 0 %\)$' <<<"$out" && pass || fail "flat grid: '$out'"
out=$("$gsa" distance flat.off flat_out.off --quiet)
grep -qE '^Hausdorff: 0 % of the diagonal of flat.off$' <<<"$out" && pass || fail "flat grid distance: '$out'"

# without --iterations, the library's default cap: the same iterations as the
# library's own example (fandisk at level 4 needs more than 32)
example="$(dirname "$gsa")/approximate_surface_mesh"
lib=$("$example" "$data/fandisk.off" 4 0 | sed -n 's/^iterations: \([0-9]*\).*/\1/p')
ours=$("$gsa" approximate in.off it.off --level 4 --quiet | sed -n 's/^iterations: \([0-9]*\)$/\1/p')
[ -n "$lib" ] && [ "$lib" = "$ours" ] && pass || fail "gsa did $ours iterations, the library $lib"
# the examples refuse a negative level or seed (std::stoul took -1 for the
# largest number: "level 18446744073709551615 exceeds 8")
expect 1 "level and seed must be non-negative integers" - -- "$example" "$data/fandisk.off" -1
expect 1 "level and seed must be non-negative integers" - -- "$example" "$data/fandisk.off" 2 -3

# --- orientation: one reversed face does not turn the output inside out
# volume FILE: signed volume of an OFF triangle mesh
volume() {
  awk '/^[ \t]*#/ || NF == 0 { next }
       s == 0 { s = 1; if ($1 ~ /OFF$/ && NF > 1) { n = $2; m = $3; s = 2 }; next }
       s == 1 { n = $1; m = $2; s = 2; next }
       s == 2 && i < n { x[i] = $1; y[i] = $2; z[i] = $3; i++; next }
       s == 2 && j < m { a = $2; b = $3; c = $4; j++
         v += x[a] * (y[b] * z[c] - z[b] * y[c]) - y[a] * (x[b] * z[c] - z[b] * x[c]) + z[a] * (x[b] * y[c] - y[b] * x[c]) }
       END { printf "%.9g\n", v / 6 }' "$1"
}
# reverse_first FILE: FILE (an OFF file) with its first face reversed
reverse_first() {
  awk '/^[ \t]*#/ || NF == 0 { print; next }
       s == 0 { print; s = 1; if ($1 ~ /OFF$/ && NF > 1) { n = $2; s = 2 }; next }
       s == 1 { print; n = $1; s = 2; next }
       s == 2 && i < n { print; i++; next }
       s == 2 && !done { print $1, $4, $3, $2; done = 1; next }
       { print }' "$1"
}
reverse_first in.off > reversed.off
err=$("$gsa" approximate reversed.off reversed_out.off --quiet 2>&1 >/dev/null)
v=$(volume reversed_out.off)
awk -v v="$v" 'BEGIN { exit !(v > 0) }' && pass || fail "one reversed face: output volume $v, not positive"
grep -qE 'reoriented 1 of 12946 faces' <<<"$err" && pass || fail "one reversed face: no notice ('$err')"
err=$("$gsa" approximate in.off consistent.off --quiet 2>&1 >/dev/null)
grep -q 'reoriented' <<<"$err" && fail "a consistent input said '$err'" || pass
# every face reversed: a closed surface is turned outward
awk '/^[ \t]*#/ || NF == 0 { next } { k++ } k > 2 + n && NF >= 4 { print $1, $4, $3, $2; next } k == 2 { n = $1 } { print }' \
  in.off > inside_out.off
err=$("$gsa" approximate inside_out.off inside_out_out.off --quiet 2>&1 >/dev/null)
v=$(volume inside_out_out.off)
awk -v v="$v" 'BEGIN { exit !(v > 0) }' && grep -q 'reoriented 12946 of 12946' <<<"$err" && pass ||
  fail "inside-out input: volume $v, '$err'"
# a cavity stays inward: a tetrahedron inside another, the inner one reversed
printf 'OFF\n8 8 0\n0 0 0\n9 0 0\n0 9 0\n0 0 9\n1 1 1\n2 1 1\n1 2 1\n1 1 2\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 4 5 6\n3 4 7 5\n3 4 6 7\n3 5 7 6\n' > cavity.off
err=$("$gsa" approximate cavity.off cavity_out.off --level 1 --quiet 2>&1 >/dev/null)
v=$(volume cavity_out.off)
awk -v v="$v" 'BEGIN { exit !(v > 121 && v < 121.5) }' && ! grep -q 'reoriented' <<<"$err" && pass ||
  fail "cavity: volume $v (expected 243/2 - 1/6), '$err'"
# an open surface: a flat 10 x 10 grid whose first face is reversed follows its other faces
awk 'BEGIN { n = 10; print "OFF"; print (n + 1) * (n + 1), 2 * n * n, 0
             for (j = 0; j <= n; j++) for (i = 0; i <= n; i++) print i, j, 0
             for (j = 0; j < n; j++) for (i = 0; i < n; i++) { a = j * (n + 1) + i; b = a + 1; c = a + n + 1; d = c + 1
               print 3, a, b, d; print 3, a, d, c } }' > grid.off
reverse_first grid.off > grid_reversed.off
err=$("$gsa" approximate grid_reversed.off grid_out.off --quiet 2>&1 >/dev/null)
# the grid's z = 0 plane has no volume: the sign of the xy area tells the orientation
area=$(awk 'NF == 0 { next } { k++ } k == 2 { n = $1; next } k > 2 && k <= n + 2 { x[k - 3] = $1; y[k - 3] = $2; next }
            k > n + 2 { s += (x[$3] - x[$2]) * (y[$4] - y[$2]) - (x[$4] - x[$2]) * (y[$3] - y[$2]) }
            END { print s / 2 }' grid_out.off)
awk -v a="$area" 'BEGIN { exit !(a > 99.9 && a < 100.1) }' && grep -q 'reoriented 1 of 200' <<<"$err" && pass ||
  fail "flat grid: signed area $area, '$err'"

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
expect 2 "cannot parse|not a valid|declares" o.off -- "$gsa" approximate truncated.off o.off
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
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -5\n' > negative.ply
expect 2 "vertex -5," o.off -- "$gsa" approximate negative.ply o.off
# a PLY without z (read as flat), and one that declares more vertices than
# it holds (read misaligned, "repaired" down to one triangle): both exit 0
printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n0 0\n1 0\n0 1\n0 0\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n' > noz.ply
expect 2 "its vertices have no property z" o.off -- "$gsa" approximate noz.ply o.off
printf 'ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n' > short.ply
expect 2 "the line of vertex 4 holds more values than the header.s properties of vertex \(the header declares 5 vertices and 4 faces\)" o.off -- "$gsa" approximate short.ply o.off
# NaN and infinity in the binary formats, whose readers take them
ply_header='ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 2\nproperty list uchar int vertex_indices\nend_header\n'
one='\000\000\200\077'; zero='\000\000\000\000'; nan='\000\000\300\177'; inf='\000\000\200\177'
face() { printf '\003'; for i in "$@"; do printf "\\$(printf %03o "$i")\\000\\000\\000"; done; }
{ printf "$ply_header$zero$zero$zero$one$zero$zero$nan$one$zero$zero$zero$one"; face 0 1 2; face 0 2 3; } > nan.ply
expect 2 "vertex 2 has x = NaN" o.off -- "$gsa" approximate nan.ply o.off
# binary STL: 80 bytes of header, 2 triangles (normal, 3 corners, 2 bytes)
{ head -c 80 /dev/zero; printf '\002\000\000\000'
  printf "$zero$zero$one$zero$zero$zero$one$zero$zero$inf$one$zero\000\000"
  printf "$zero$zero$one$zero$zero$zero$inf$one$zero$zero$zero$one\000\000"; } > inf.stl
expect 2 "facet 0 has a vertex with x = infinity" o.off -- "$gsa" approximate inf.stl o.off
# a NaN there: CGAL's reader merged it with another vertex (a NaN compares
# equal to every point) and the facet went as degenerate, without a word
{ head -c 80 /dev/zero; printf '\002\000\000\000'
  printf "$zero$zero$one$zero$zero$zero$one$zero$zero$zero$one$zero\000\000"
  printf "$zero$zero$one$one$zero$zero$one$nan$zero$zero$one$zero\000\000"; } > nan.stl
expect 2 "facet 1 has a vertex with y = NaN" o.off -- "$gsa" approximate nan.stl o.off
# and in ASCII STL, which CGAL's reader said it could not parse
stl_facet() { printf 'facet normal 0 0 1\n outer loop\n  vertex %s\n  vertex %s\n  vertex %s\n endloop\nendfacet\n' "$@"; }
{ echo 'solid t'; stl_facet '0 0 0' '1 0 0' '0 1 0'; stl_facet '1 0 0' '1 1 nan' '0 1 0'; echo 'endsolid t'; } > nan_ascii.stl
expect 2 "facet 1 has a vertex with z = NaN" o.off -- "$gsa" approximate nan_ascii.stl o.off
{ echo 'solid t'; stl_facet '0 0 0' '1 0 0' '0 1 0'; stl_facet '1 0 0' '-INF 1 0' '0 1 0'; echo 'endsolid t'; } > inf_ascii.stl
expect 2 "facet 1 has a vertex with x = -infinity" o.off -- "$gsa" approximate inf_ascii.stl o.off
{ echo 'solid t'; stl_facet '0 0 0' '1 0 0' '0 1 0'; stl_facet '1 0 0' '1 1 0' '0 1 0'; echo 'endsolid t'; } > ascii.stl
ok "$gsa" approximate ascii.stl ascii_out.off --quiet
# a binary STL whose header counts 2 facets fewer than it holds: said (it was
# read short without a word)
facets=$(od -An -tu4 -j80 -N4 round.stl | tr -d ' ')
{ head -c 80 round.stl; printf "\\$(printf %03o $(( (facets - 2) & 255 )))\\$(printf %03o $(( ((facets - 2) >> 8) & 255 )))\\000\\000"; tail -c +85 round.stl; } > short_count.stl
repaired "ignored 2 facets after the ones the header declares" short_count_out.off -- "$gsa" approximate short_count.stl short_count_out.off --quiet
# binary OFF (big-endian): a tetrahedron reads, a NaN in it is refused
ONE='\077\200\000\000'; NAN='\177\300\000\000'
off_face() { printf '\000\000\000\003'; for i in "$@"; do printf "\\000\\000\\000\\$(printf %03o "$i")"; done; printf '\000\000\000\000'; }
binary_off() {  # the fourth vertex's x
  printf 'OFF BINARY\n\000\000\000\004\000\000\000\004\000\000\000\000'
  printf "$zero$zero$zero$ONE$zero$zero$zero$ONE$zero$1$zero$ONE"
  off_face 0 2 1; off_face 0 1 3; off_face 0 3 2; off_face 1 2 3
}
binary_off "$zero" > binary.off
ok "$gsa" approximate binary.off binary_out.off --level 1 --quiet
binary_off "$NAN" > binary_nan.off
expect 2 "vertex 3 has x = NaN" o.off -- "$gsa" approximate binary_nan.off o.off
# counts of 2^32 + 1 (32 bits of them are 1), and a face of 2 * 10^9
# vertices in a few bytes: refused at once
printf 'OFF\n4294967297 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > wrapped_header.off
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n2000000000 1 2 3\n' > huge_face.off
expect 2 "declares 4294967297 vertices" o.off -- bash -c 'ulimit -v 2000000 && exec timeout 10 "$0" approximate "$1" o.off' "$gsa" wrapped_header.off
expect 2 "face 1 declares 2000000000 vertices" o.off -- bash -c 'ulimit -v 2000000 && exec timeout 10 "$0" approximate "$1" o.off' "$gsa" huge_face.off
# meshes of sizes 2^300 apart: refused, not a crash
awk '/^[ \t]*$/ { print; next } { k++ } k == 2 { n = $1 }
     k > 2 && k <= n + 2 { printf "%.17g %.17g %.17g\n", $1 * 2^300, $2 * 2^300, $3 * 2^300; next } { print }' in.off > huge_in.off
expect 2 "differ in size by a factor of about 2\\^300" - -- timeout 60 "$gsa" distance in.off huge_in.off
awk '/^[ \t]*$/ { print; next } { k++ } k == 2 { n = $1 }
     k > 2 && k <= n + 2 { printf "%.17g %.17g %.17g\n", $1 + 1e16, $2, $3; next } { print }' in.off > away_in.off
expect 2 "farther apart than 2\\^30 times their size" - -- timeout 60 "$gsa" distance in.off away_in.off
# a target that the error bound holds back: the notice names the bound
err=$("$gsa" approximate in.off bound.off --quiet --vertices 50 --max-error 0.01 2>&1 >/dev/null)
grep -q "not the 50 asked for: --max-error" <<<"$err" && pass || fail "notice without the error bound: '$err'"
err=$("$gsa" approximate in.off all.off --quiet --vertices 100000 2>&1 >/dev/null)
grep -q "not below the input's 6475 vertices" <<<"$err" && pass || fail "no notice for a target above the input: '$err'"
# meshes far from the origin are measured as precisely as near it
far() {
  awk -v d=1e8 '/^[ \t]*$/ { print; next } { k++ } k == 2 { n = $1 }
       k > 2 && k <= n + 2 { printf "%.17g %.17g %.17g\n", $1 + d, $2 + d, $3 + d; next } { print }' "$1"
}
far in.off > far_in.off; far out.off > far_out.off
near_line=$("$gsa" distance in.off out.off --quiet | head -1)
far_line=$("$gsa" distance far_in.off far_out.off --quiet | head -1)
hausdorff() { sed -n 's/^Hausdorff: *\([0-9.e+-]*\) %.*/\1/p' <<<"$1"; }
if ! grep -q "to within" <<<"$far_line" &&
   awk -v a="$(hausdorff "$near_line")" -v b="$(hausdorff "$far_line")" 'BEGIN { d = a - b; exit !(a > 0 && (d < 0 ? -d : d) <= 1e-3 * a) }'; then pass
else fail "far from the origin: '$far_line' against '$near_line'"; fi
# a file that cannot be opened is said so (as root, through another user)
mkdir -p locked && cp in.off locked/in.off && chmod 000 locked/in.off && chmod 777 locked
if [ "$(id -u)" -eq 0 ]; then
  expect 2 "cannot open the file \(Permission denied\)" - -- setpriv --reuid=65534 --regid=65534 --clear-groups "$gsa" approximate locked/in.off locked/o.off
else
  expect 2 "cannot open the file \(Permission denied\)" - -- "$gsa" approximate locked/in.off locked/o.off
fi
chmod 644 locked/in.off
# a grid of faces a million times longer than wide: no collapse is valid, and
# gsa says so (a square grid loses all but its corners)
awk 'BEGIN { n = 10; print "OFF"; print (n + 1) * (n + 1), 2 * n * n, 0
  for(j = 0; j <= n; ++j) for(i = 0; i <= n; ++i) printf "%.17g %.17g 0\n", i * 1e5, j * 0.01
  for(j = 0; j < n; ++j) for(i = 0; i < n; ++i) { a = j * (n + 1) + i; printf "3 %d %d %d\n3 %d %d %d\n", a, a + 1, a + n + 2, a, a + n + 2, a + n + 1 } }' > thin.off
err=$("$gsa" approximate thin.off thin_out.off --quiet 2>&1 >/dev/null)
grep -q "no vertex was removed" <<<"$err" && pass || fail "no notice on a mesh left as it is: '$err'"
err=$("$gsa" approximate in.off fandisk_out.off --quiet 2>&1 >/dev/null)
grep -q "no vertex was removed" <<<"$err" && fail "notice on fandisk: '$err'" || pass
# indices that are not integers, or beyond 2^64: refused, not rounded or wrapped
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1.5 3\n3 1 2 3\n3 0 3 2\n' > float_index.off
expect 2 "face 1 uses vertex 1.5, not an integer" o.off -- "$gsa" approximate float_index.off o.off
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 0x2\n' > hex_index.off
expect 2 "face 3 uses vertex 0x2, not an integer" o.off -- "$gsa" approximate hex_index.off o.off
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 18446744073709551618 3\n3 0 3 2\n' > wrapped_index.off
expect 2 "face 2 uses vertex 18446744073709551618, beyond any vertex" o.off -- "$gsa" approximate wrapped_index.off o.off
# more faces than the header declares: dropped as OFF readers drop them
# (CGAL's prim.off has one), and said
printf 'OFF\n4 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n' > extra_face.off
repaired "ignored 1 face after the ones the header declares" extra.off -- "$gsa" approximate extra_face.off extra.off --quiet
# coordinates that STL's floats cannot hold: refused, not written as infinities
awk '/^[ \t]*$/ { print; next } { k++ } k == 2 { n = $1 }
     k > 2 && k <= n + 2 { printf "%.17g %.17g %.17g\n", $1 * 1e100, $2 * 1e100, $3 * 1e100; next } { print }' in.off > far.off
expect 3 "beyond the floats of STL" far.stl -- "$gsa" approximate far.off far.stl --quiet --level 1
ok "$gsa" approximate far.off far.ply --quiet --level 1
# points that coincide on a closed surface stay distinct vertices: its
# topology is kept (diplodocus has two such pairs)
"$gsa" approximate "$data/diplodocus.off" diplodocus.off --quiet --level 3 2> diplodocus.err > /dev/null
if [ $? -eq 0 ] && ! grep -q "merged\|duplicated" diplodocus.err &&
   awk 'NR == 2 { v = $1; f = $2 } END { exit !(v - 3 * f / 2 + f == 2) }' diplodocus.off; then pass
else fail "diplodocus: $(cat diplodocus.err), $(sed -n 2p diplodocus.off)"; fi
# a header declaring 10^9 vertices and faces in a few bytes: refused at once,
# without allocating them (ASCII and binary OFF)
printf 'OFF\n1000000000 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > huge_header.off
printf 'OFF BINARY\n\073\232\312\000\073\232\312\000\000\000\000\000' > huge_header_binary.off
head -c 60 /dev/zero >> huge_header_binary.off
for f in huge_header.off huge_header_binary.off; do
  expect 2 "declares 1000000000 vertices" o.off -- bash -c 'ulimit -v 2000000 && exec timeout 10 "$0" approximate "$1" o.off' "$gsa" "$f"
done
# PLY files that declare more than they hold: a face list of two billion
# vertices (CGAL's reader took 60 s and 7.8 GB to refuse it) and a vertex
# count of a billion, in ASCII and binary; refused at once, in little memory
ply_head='ply\nformat %s 1.0\nelement vertex %s\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uint int vertex_indices\nend_header\n'
printf "$ply_head" ascii 3 > list.ply; printf '0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n' >> list.ply
printf "$ply_head" ascii 1000000000 > count.ply; printf '0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >> count.ply
printf "$ply_head" binary_little_endian 3 > list_binary.ply
head -c 36 /dev/zero >> list_binary.ply; printf '\000\224\065\167' >> list_binary.ply; head -c 12 /dev/zero >> list_binary.ply
for f in list.ply list_binary.ply; do
  expect 2 "face 0 declares 2000000000 vertices" o.off -- bash -c 'ulimit -v 2000000 && exec timeout 10 "$0" approximate "$1" o.off' "$gsa" "$f"
done
expect 2 "declares 1000000000 vertices" o.off -- bash -c 'ulimit -v 2000000 && exec timeout 10 "$0" approximate "$1" o.off' "$gsa" count.ply
# the same file with a list of three reads
printf "$ply_head" ascii 3 > three.ply; printf '0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >> three.ply
ok "$gsa" approximate three.ply three.off --quiet
# OBJ numbers its vertices from 1: index 0 names none (CGAL's reader took it
# for the vertex after the last), and the faces and vertices are said in
# that numbering; a texture index 0 is not a vertex index
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n' > zero.obj
expect 2 "face 1 uses vertex 0, but OBJ numbers its vertices from 1" o.off -- "$gsa" approximate zero.obj o.off
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n' > four.obj
expect 2 "face 1 uses vertex 4, but the vertices are numbered 1 to 3" o.off -- "$gsa" approximate four.obj o.off
# indices that are no whole number within the vertices (CGAL's reader read
# 3.5 and 3abc as 3, and dropped the face of an index beyond its integers)
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 %s\n' 3.5 > float.obj
expect 2 "face 4 uses vertex 3.5, not an integer" o.off -- "$gsa" approximate float.obj o.off
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 %s\n' 3abc > junk.obj
expect 2 "face 4 uses vertex 3abc, not an integer" o.off -- "$gsa" approximate junk.obj o.off
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 %s\n' 4294967299 > wrap.obj
expect 2 "face 4 uses vertex 4294967299, but the vertices are numbered 1 to 4" o.off -- "$gsa" approximate wrap.obj o.off
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 %s\n' 99999999999999999999999 > huge.obj
expect 2 "face 4 uses vertex 99999999999999999999999, beyond any vertex" o.off -- "$gsa" approximate huge.obj o.off
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2 # a comment\nf 1 2 4\nf 2 3 4\nf 1 4 3\n' > comment.obj
ok "$gsa" approximate comment.obj comment.off --quiet
printf 'v 0 0 0\nv 1 0 0\nf -1 -2 -3\nv 0 1 0\n' > back.obj
expect 2 "face 1 uses vertex -3, but only 2 vertices come before it" o.off -- "$gsa" approximate back.obj o.off
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/0 2/1 3/1\n' > texture.obj
ok "$gsa" approximate texture.obj texture.off --quiet
# an OBJ's other elements (points, lines) and keywords of other programs:
# ignored and said (CGAL's reader could not parse a file with a line element
# or an unknown keyword)
tet_obj='v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n'
printf "${tet_obj}l 1 2\np 3\nfoo bar\n  l 2 3\nvn 0 0 1\n" > elements.obj
repaired "ignored 2 'l' lines, 1 'p' line and 1 'foo' line" elements.off -- "$gsa" approximate elements.obj elements.off
ok grep -qx "4 4 0" elements.off
# the forms of vertices and faces that the plain reader reads (a weight,
# tabs, texture and normal indices, indices back from the last vertex,
# comments) give the same mesh as the simplest form
printf "$tet_obj" > plain.obj
printf 'v 0 0 0 1\nv\t1 0 0\n  v 0 1 0 # c\nv 0 0 1\nvt 0 0\nf 1/1 3/1 2/1\nf 1//1 2//1 4//1\nf\t-3/1/1\t-2/1/1\t-1/1/1\nf 1 4 3 # c\n' > forms.obj
ok "$gsa" approximate plain.obj plain.off --quiet
ok "$gsa" approximate forms.obj forms.off --quiet
ok cmp plain.off forms.off
# bytes of the file that a message shows, printable (an unknown keyword's
# terminal escapes reached the terminal)
printf "${tet_obj}\033]0;title\007\033[2J\n" > escape.obj
repaired "ignored 1 '.x1b]0;title.x07.x1b\[2J' line" escape.off -- "$gsa" approximate escape.obj escape.off
# many unknown keywords: the first four named, the others counted (a file of
# random bytes gave a note of thousands)
printf "${tet_obj}a 1\nb 1\nc 1\nd 1\ne 1\nf1 1\nf1 2\n" > keywords.obj
repaired "ignored 1 'a' line, 1 'b' line, 1 'c' line, 1 'd' line and 3 lines of 2 other keywords:" keywords.off -- "$gsa" approximate keywords.obj keywords.off
# a line that ends with a backslash goes on in the next one (a face was
# refused, its backslash read as a vertex index)
printf 'v 0 0 0\nv 1 0 \\\n 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 \\  \r\n 3\n' > continued.obj
ok "$gsa" approximate continued.obj continued.off --quiet
ok cmp plain.off continued.off
# a UTF-8 byte order mark at the start of a text file, as some editors
# write: skipped (CGAL's readers could not parse the file)
printf "\xef\xbb\xbf${tet_obj}" > bom.obj
ok "$gsa" approximate bom.obj bom_obj.off --quiet
ok grep -qx "4 4 0" bom_obj.off
printf '\xef\xbb\xbfOFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n' > bom.off
ok "$gsa" approximate bom.off bom_off.off --quiet
ok grep -qx "4 4 0" bom_off.off
printf '\xef\xbb\xbfCOFF\n4 4 0\n0 0 0 1 0 0 1\n1 0 0 1 0 0 1\n0 1 0 1 0 0 1\n0 0 1 1 0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n' > bom_coff.off
ok "$gsa" approximate bom_coff.off bom_coff_out.off --quiet
# a coordinate beyond double precision's range, said as one beyond 1e150
# (CGAL's readers said they could not parse the file)
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1e400\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n' > overflow.off
expect 2 "vertex 3 has a coordinate exceeding 1e150" o.off -- "$gsa" approximate overflow.off o.off
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 -1e400\nf 1 3 2\nf 1 2 4\nf 2 3 4\nf 1 4 3\n' > overflow.obj
expect 2 "vertex 4 has a coordinate exceeding 1e150" o.off -- "$gsa" approximate overflow.obj o.off
# coordinates that are no finite numbers in OBJ and ASCII PLY, said as in
# OFF (CGAL's readers said they could not parse the file)
printf 'v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n' > nan.obj
expect 2 "vertex 2 has x = NaN" o.off -- "$gsa" approximate nan.obj o.off
printf "$ply_head" ascii 3 > inf.ply; printf '0 0 0\n1 0 0\n0 1 -inf\n3 0 1 2\n' >> inf.ply
expect 2 "vertex 2 has z = -infinity" o.off -- "$gsa" approximate inf.ply o.off
# text after an OFF file's faces that is no face: ignored, as OFF readers do,
# and said with its line (it was dropped without a word)
{ cat "$data/prim.off"; printf 'hello world\n'; } > trailing.off
repaired "ignored the text from line [0-9]+ on, after the faces" trailing.o.off -- "$gsa" approximate trailing.off trailing.o.off --quiet
# a face so thin that twice its area, squared, is no normal double: its
# distances are not measured, said (the measures crashed, SIGFPE, and left
# the staged output); one of height 1e-100 is measured
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0.5 1e-200 0\n3 0 1 2\n' > sliver.off
expect 2 "sliver.off has a face too thin for distances to be measured" - -- "$gsa" distance sliver.off sliver.off
expect 2 "too thin for distances to be measured.*run without --measure" sliver_out.off -- "$gsa" approximate sliver.off sliver_out.off --measure
ok "$gsa" approximate sliver.off sliver_out.off --quiet
sed 's/1e-200/1e-100/' sliver.off > thin.off
ok "$gsa" distance thin.off thin.off --quiet
# binary OFF as its specification has it (and CGAL writes it): each face
# ends with its number of colour components; CGAL's reader of soups read none,
# and a tetrahedron came out as 2 faces, exit 0. Without the counts, as that
# reader read: the same tetrahedron.
be32() { for x in "$@"; do for shift in 24 16 8 0; do printf "\\$(printf %03o $((x >> shift & 255)))"; done; done; }
one=1065353216  # 1.0 as a float's bits
tet_points="0 0 0 $one 0 0 0 $one 0 0 0 $one"
{ printf 'OFF BINARY\n'; be32 4 4 0 $tet_points 3 0 2 1 0 3 0 1 3 0 3 1 2 3 0 3 0 3 2 0; } > binary.off
{ printf 'OFF BINARY\n'; be32 4 4 0 $tet_points 3 0 2 1 3 0 1 3 3 1 2 3 3 0 3 2; } > binary_nocounts.off
ok "$gsa" approximate binary.off binary_out.off --quiet
ok grep -qx "4 4 0" binary_out.off
ok "$gsa" approximate binary_nocounts.off binary_nocounts_out.off --quiet
ok cmp binary_out.off binary_nocounts_out.off
# binary OFF whose vertices carry a normal (NOFF), a colour (COFF: four
# floats by the specification, three as CGAL writes it), both (CNOFF) or
# texture coordinates (STOFF): the same tetrahedron (NOFF came out as 2
# faces, exit 0; COFF and CNOFF could not be parsed)
half=1056964608  # 0.5
tet_with() {  # the floats after each vertex's coordinates
  local extra=$*; set -- $tet_points
  while [ $# -gt 0 ]; do be32 $1 $2 $3 $extra; shift 3; done
}
tet_faces() { be32 3 0 2 1 0 3 0 1 3 0 3 1 2 3 0 3 0 3 2 0; }
{ printf 'NOFF BINARY\n'; be32 4 4 0; tet_with 0 0 $one; tet_faces; } > binary_noff.off
{ printf 'COFF BINARY\n'; be32 4 4 0; tet_with $half $half $half $one; tet_faces; } > binary_coff.off
{ printf 'COFF BINARY\n'; be32 4 4 0; tet_with $half $half $half; tet_faces; } > binary_coff3.off
{ printf 'CNOFF BINARY\n'; be32 4 4 0; tet_with 0 0 $one $half $half $half $one; tet_faces; } > binary_cnoff.off
{ printf 'STOFF BINARY\n'; be32 4 4 0; tet_with $half $half; tet_faces; } > binary_stoff.off
for f in noff coff coff3 cnoff stoff; do
  ok "$gsa" approximate binary_$f.off binary_${f}_out.off --quiet
  ok cmp binary_out.off binary_${f}_out.off
done
# an output that is a symbolic link is written where it leads (the link was
# replaced by a file), and an output that exists keeps its mode (600 came
# back 644)
echo old > linked_target.off; ln -sf linked_target.off link.off
ok "$gsa" approximate in.off link.off --quiet
[ -L link.off ] && grep -qx OFF linked_target.off && pass || fail "the output link was replaced ($(ls -l link.off))"
echo old > private.off; chmod 600 private.off
ok "$gsa" approximate in.off private.off --quiet
[ "$(stat -c %a private.off)" = 600 ] && pass || fail "the output's mode became $(stat -c %a private.off)"
# OFF that ends before the faces its header declares, and a negative index:
# said (both were "cannot parse it")
printf 'OFF\n4 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n' > fewer_faces.off
expect 2 "the file ends within face 4 of the 5 that the header declares" o.off -- "$gsa" approximate fewer_faces.off o.off
printf 'OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 -1\n' > negative_index.off
expect 2 "face 3 uses vertex -1, a negative index" o.off -- "$gsa" approximate negative_index.off o.off
# PLY of integer coordinates, on which CGAL's reader crashed (SIGSEGV), and of
# faces' indices narrower than 32 bits, which it could not parse: refused,
# with the type said; mixed float and double coordinates read
tet_ply() {  # the type of the coordinates, of the indices
  printf 'ply\nformat ascii 1.0\nelement vertex 4\nproperty %s x\nproperty %s y\nproperty %s z\n' $1 $1 $1
  printf 'element face 4\nproperty list uchar %s vertex_indices\nend_header\n' $2
  printf '0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n'
}
tet_ply int int > int_coordinates.ply; tet_ply uchar int > uchar_coordinates.ply; tet_ply float ushort > short_indices.ply
expect 2 "x is of type int: gsa reads PLY coordinates of type float or double only" o.off -- "$gsa" approximate int_coordinates.ply o.off
expect 2 "x is of type uchar" o.off -- "$gsa" approximate uchar_coordinates.ply o.off
expect 2 "indices are of type ushort: gsa reads PLY vertex indices of 32 bits only" o.off -- "$gsa" approximate short_indices.ply o.off
expect 2 "x is of type int" - -- "$gsa" distance int_coordinates.ply in.off
tet_ply double uint > double_coordinates.ply
ok "$gsa" approximate double_coordinates.ply double_out.off --quiet
ok cmp double_out.off binary_out.off
# the error-driven mode without --level reports the skeleton's level, chosen
# from the target (coarser than 2: fandisk's level-2 skeleton has more than
# 50 / 4 vertices), in its output and its --stats (gsa said 2, the default);
# and --iterations, --min-removed and --merge-single-faces act on the
# skeleton (they were dropped: the same output)
out=$("$gsa" approximate "$data/fandisk.off" ed50.off --vertices 50 --stats ed50.json --quiet)
level=$(sed -n 's/^level: *\([0-9]*\) .*of the skeleton$/\1/p' <<<"$out")
[ -n "$level" ] && [ "$level" -lt 2 ] && grep -q "\"level\": $level," ed50.json && pass || fail "error-driven level: '$out'"
grep -qE "^iterations: [1-9][0-9]* \(of the paper.s mode, for the skeleton, over levels 2 to $level, at most 8 each\)" <<<"$out" && pass || fail "error-driven iterations: '$out'"
# a mesh without crease has no skeleton, and says so
out=$("$gsa" approximate "$data/bunny00.off" ed_bunny.off --vertices 100 --quiet)
grep -q '^iterations: 0 (the input has no crease: no skeleton)' <<<"$out" && grep -q 'no skeleton (no crease)$' <<<"$out" &&
  pass || fail "error-driven without a skeleton: '$out'"
for option in "--iterations 1" "--min-removed 0.5" "--merge-single-faces"; do
  ok "$gsa" approximate "$data/fandisk.off" ed50_option.off --vertices 50 $option --quiet
  cmp -s ed50.off ed50_option.off && fail "--vertices 50 $option: the same output as without it" || pass
done
# a flat fan of 2000 triangles around one vertex, to 3 vertices: the centre,
# which no collapse may remove while it has more than 128 faces, was refused
# each of its targets after each collapse near it (cubic: 12.9 s at 1000
# faces, more than 2 minutes at 5000); now it waits for its faces to be few
awk 'BEGIN { n = 2000; pi = atan2(0, -1); print "OFF"; print n + 1, n, 0; print 0, 0, 0
  for(i = 0; i < n; ++i) print cos(2 * pi * i / n), sin(2 * pi * i / n), 0
  for(i = 0; i < n; ++i) print 3, 0, i + 1, (i + 1) % n + 1 }' > fan.off
ok timeout 30 "$gsa" approximate fan.off fan_out.off --vertices 3 --quiet
# an output that exists and is no regular file (a FIFO here, as a device)
# is written into, directly or through a link; the rename replaced it by a
# file (as root, a link to /dev/full replaced the system's /dev/full). A link
# that leads nowhere, or round in a loop, is refused (it was replaced).
rm -f out_fifo.off link_fifo.off got_fifo; mkfifo out_fifo.off; ln -s out_fifo.off link_fifo.off
for o in out_fifo.off link_fifo.off; do
  timeout 30 cat out_fifo.off > got_fifo & reader=$!
  ok timeout 60 "$gsa" approximate in.off $o --quiet
  wait $reader
  [ -p out_fifo.off ] && grep -qx OFF got_fifo && pass || fail "$o: the FIFO was replaced or not written ($(ls -l out_fifo.off))"
done
# with --threads 2, TBB's workers hold the signals from outside back, so that
# those reach the main thread alone, which holds them while it makes and
# renames its files (a worker ran the handler meanwhile: 3 of 500 runs killed
# at random times left a temporary file). Seen while gsa waits to write into
# a FIFO, its approximation done: every thread but the main one blocks SIGTERM.
# (bunny00, whose 70,000 faces give the worker work; on one CPU, TBB makes no
# worker and there is nothing to check)
rm -f threads_fifo.off; mkfifo threads_fifo.off
"$gsa" approximate "$data/bunny00.off" threads_fifo.off --quiet --threads 2 2>/dev/null & pid=$!
for _ in $(seq 1 600); do [ "$(cat /proc/$pid/wchan 2>/dev/null)" = wait_for_partner ] && break; sleep 0.05; done
unheld=""; workers=0
for task in /proc/$pid/task/*; do
  [ "${task##*/}" = "$pid" ] && continue
  workers=$((workers + 1))
  mask=$(sed -n 's/^SigBlk:[[:space:]]*//p' "$task/status")
  [ $((0x$mask & 0x4000)) -ne 0 ] || unheld="$unheld ${task##*/} (SigBlk $mask)"
done
timeout 60 cat threads_fifo.off > /dev/null; wait $pid
if [ "$(nproc)" -lt 2 ]; then
  echo "not checked: one CPU, no worker thread"
elif [ "$workers" -eq 0 ]; then
  fail "--threads 2 on $(nproc) CPUs: no worker thread to check"
else
  [ -z "$unheld" ] && pass || fail "--threads 2: threads that do not hold SIGTERM back:$unheld"
fi
# --stats and the polylines of features, links to the input or to another
# output, are refused as the mesh outputs are (they replaced the input's
# contents by the JSON or the polylines)
cp in.off alias_in.off; ln -sf alias_in.off alias_stats.json; ln -sf alias_in.off alias_f.polylines.txt
expect 1 "is the input file" alias_o.off -- "$gsa" approximate alias_in.off alias_o.off --stats alias_stats.json --quiet
expect 1 "the polylines file .* is the input file" alias_f.ply -- "$gsa" features alias_in.off alias_f.ply
cmp -s alias_in.off in.off && pass || fail "an output written through a link replaced the input"
# (to outputs that exist: a link to a missing file is refused with exit 3)
cp in.off alias_o.off; cp in.off alias_p.ply; ln -sf alias_o.off alias_to_out.json; ln -sf alias_p.ply alias_to_patches.json
expect 1 "same file as OUTPUT" - -- "$gsa" approximate alias_in.off alias_o.off --stats alias_to_out.json --quiet
expect 1 "same file as --patches" - -- "$gsa" approximate alias_in.off alias_o.off --patches alias_p.ply --stats alias_to_patches.json --quiet
cmp -s alias_o.off in.off && cmp -s alias_p.ply in.off && pass || fail "--stats written through a link replaced another output"
# an output named ".ply" has no name (it was said to be no .ply file)
expect 1 "no name before .ply" - -- "$gsa" features in.off .ply
ln -sf missing/nothing.off dangling.off; ln -sf loop.off loop.off
for o in dangling.off loop.off; do
  expect 3 "symbolic link to a missing file, or a loop" - -- "$gsa" approximate in.off $o --quiet
  [ -L $o ] && pass || fail "$o was replaced"
done
# OFF without the count of edges, and with lines ended by a carriage return
# alone: read (neither could be parsed)
printf 'OFF\n4 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n' > no_edges.off
ok "$gsa" approximate no_edges.off no_edges_out.off --quiet
ok cmp no_edges_out.off binary_out.off
tr '\n' '\r' < no_edges.off > carriage.off
ok "$gsa" approximate carriage.off carriage_out.off --quiet
ok cmp carriage_out.off binary_out.off
# a whole OFF file on one line, as its specification allows: read (it could
# not be parsed)
tr '\n' ' ' < no_edges.off | sed 's/^OFF 4 4 /OFF 4 4 0 /' > one_line.off
ok "$gsa" approximate one_line.off one_line_out.off --quiet
ok cmp one_line_out.off binary_out.off
# a Moebius strip, manifold but not orientable: cut open to orient it, and
# said so (the note said that vertices were duplicated to make it manifold)
awk 'BEGIN { n = 8; pi = atan2(0, -1); print "OFF"; print 2 * n, 2 * n, 0
  for(i = 0; i < n; ++i) { t = 2 * pi * i / n
    for(s = 1; s >= -1; s -= 2) { w = 0.3 * s; print (1 + w * cos(t / 2)) * cos(t), (1 + w * cos(t / 2)) * sin(t), w * sin(t / 2) } }
  for(i = 0; i < n; ++i) { a = 2 * i; b = i + 1 < n ? 2 * i + 2 : 1; c = i + 1 < n ? 2 * i + 3 : 0; d = 2 * i + 1
    print 3, a, b, c; print 3, a, c, d } }' > mobius.off
repaired "not orientable \\(as a Moebius strip\\).*which changes its topology" mobius_out.off -- "$gsa" approximate mobius.off mobius_out.off
# zero area everywhere: refused, not a hang (approximate wrote its output
# and then sampled the surface forever, as did distance)
# a polygon of zero area among other faces: split into triangles of zero
# area, kept as such triangles are (PMP's triangulation left it, and the
# whole file was refused)
awk 'NR == 2 { print $1 + 4, $2 + 1, $3; next } { print } NR == 6478 { print "2 2 2"; print "3 2 2"; print "4 2 2"; print "5 2 2" } END { print "4 6475 6476 6477 6478" }' in.off > flat_quad.off
repaired "split 1 faces of zero area" flat_quad_out.off -- "$gsa" approximate flat_quad.off flat_quad_out.off --quiet
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n' > collinear.off
expect 2 "zero area" o.off -- timeout 20 "$gsa" approximate collinear.off o.off
expect 2 "zero area" - -- timeout 20 "$gsa" distance collinear.off collinear.off
expect 2 "zero area" - -- timeout 20 "$gsa" distance in.off collinear.off
expect 1 "input file" - -- "$gsa" approximate in.off in.off
expect 1 "input file" - -- "$gsa" approximate in.off ./in.off
expect 3 "does not exist" nowhere/o.off -- "$gsa" approximate in.off nowhere/o.off
# a folder nobody may write to, root included
expect 3 "cannot write" /proc/gsa-o.off -- "$gsa" approximate in.off /proc/gsa-o.off
# gsa's message on a line of its own
expect 3 "^gsa: error: /proc/gsa-o.off" /proc/gsa-o.off -- "$gsa" approximate in.off /proc/gsa-o.off
expect 1 "same file as OUTPUT" o.ply -- "$gsa" approximate in.off o.ply --patches o.ply
expect 1 "same file as OUTPUT" o.ply -- "$gsa" approximate in.off o.ply --patches ./o.ply
expect 1 "same file as OUTPUT" o.ply -- "$gsa" approximate in.off o.ply --patches folder/../o.ply
# all outputs or none
expect 3 "cannot write" o.off -- "$gsa" approximate in.off o.off --quiet --stats /proc/gsa-s.json
expect 3 "does not exist" o.off -- "$gsa" approximate in.off o.off --quiet --stats nowhere/s.json
expect 3 "folder 'in.off' is not a folder" o.off -- "$gsa" approximate in.off o.off --quiet --stats in.off/s.json
expect 3 "cannot write" o.off -- "$gsa" approximate in.off o.off --quiet --patches /proc/gsa-p.ply
# a second output that is a folder: refused before any work, nothing written
mkdir -p s.json p.ply x.polylines.txt
expect 3 "s.json.*folder" o.off -- "$gsa" approximate in.off o.off --quiet --stats s.json
expect 3 "p.ply.*folder" o.off -- "$gsa" approximate in.off o.off --quiet --patches p.ply
expect 3 "x.polylines.txt.*folder" x.ply -- "$gsa" features in.off x.ply --quiet
mkdir -p d.off
expect 3 "d.off.*folder" - -- "$gsa" approximate in.off d.off --quiet
rmdir s.json p.ply x.polylines.txt d.off
expect 1 "--patches needs a .ply" o.off -- "$gsa" approximate in.off o.off --quiet --patches p.off
expect 1 "--level is given twice" o.off -- "$gsa" approximate in.off o.off --level 2 --level 3
# options checked before the input is read
expect 1 "--level" x.ply -- "$gsa" features in.off x.ply --level 9
expect 1 "--seed" x.ply -- "$gsa" persistence in.off x.ply --seed abc
# numbers too large for their type are said to be so
expect 1 "out of range" o.off -- "$gsa" approximate in.off o.off --vertices 99999999999999999999
expect 1 "not finite" o.off -- "$gsa" approximate in.off o.off --max-error 1e400
# a file size limit reached while writing: the signal's status, no file left
"$gsa" approximate in.off big.off --quiet --level 5 > /dev/null 2>&1 &
wait $!
[ -s big.off ] && pass || fail "no big.off to measure"
limit=$(( $(stat -c %s big.off) / 2048 ))
rm -f big.off
bash -c "ulimit -f $limit; exec \"\$0\" approximate in.off big.off --quiet --level 5" "$gsa" > /dev/null 2>&1; rc=$?
if [ "$rc" -eq 153 ] && [ ! -e big.off ] && ! ls -a | grep -q "gsa-partial"; then pass
else fail "file size limit: exit $rc, left $(ls -a | grep -E 'big.off|gsa-partial' | tr '\n' ' ')"; fi

# a write that fails (here a file size limit whose signal is ignored, as a
# full disk fails): exit 3 and no file, in every format (a PLY output was
# left short, with exit 0)
for ext in ply off stl; do
  bash -c "ulimit -f 4; trap '' XFSZ; exec \"\$0\" approximate in.off limited.$ext --quiet --level 5" "$gsa" > /dev/null 2> limited.err; rc=$?
  if [ "$rc" -eq 3 ] && [ ! -e "limited.$ext" ] && grep -q "File too large" limited.err && ! ls -a | grep -q "gsa-partial"; then pass
  else fail "a failed write to .$ext: exit $rc, $(cat limited.err), left $(ls -a | grep -E "limited.$ext|gsa-partial" | tr '\n' ' ')"; fi
done
# a link planted where an output's temporary file used to be named: gsa
# wrote through it, over the input
ln -s in.off .o.gsa-partial0.off
ln -s in.off .o.gsa-partial-0.off
ok "$gsa" approximate in.off o.off --quiet
[ "$(md5sum in.off | cut -d' ' -f1)" = "$sum_before" ] && [ -f o.off ] && [ ! -L o.off ] && pass || fail "an output written through a planted link"
rm -f .o.gsa-partial0.off .o.gsa-partial-0.off o.off
# an output name of 250 characters, within the file system's 255 (the
# temporary name was the output's and 14 more)
long=$(printf 'o%.0s' $(seq 1 246)).off
ok "$gsa" approximate in.off "$long" --quiet
[ -s "$long" ] && pass || fail "no output of a 250-character name"
rm -f "$long"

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
# two fans at one vertex (a bow tie of two triangles): the vertex is duplicated
printf 'OFF\n5 2 0\n0 0 0\n1 0 0\n0 1 0\n-1 0 0\n0 -1 0\n3 0 1 2\n3 0 3 4\n' > bowtie.off
repaired "duplicated to make the surface manifold" bt.off -- "$gsa" approximate bowtie.off bt.off --level 1
# a triangle twice, once each way, beside a tetrahedron: the copy is removed
printf 'OFF\n7 6 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 0 0\n6 0 0\n5 1 0\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 4 5 6\n3 4 6 5\n' > twice.off
repaired "1 degenerate or duplicated faces removed" tw.off -- "$gsa" approximate twice.off tw.off --level 1
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n3 0 1 2\n3 0 2 3\n' > zero_area.off
ok "$gsa" approximate zero_area.off z.off --level 1 --quiet
printf 'OFF\n5 1 0\n0 0 0\n1 0 0\n0 1 0\n5 5 5\n6 6 6\n3 0 1 2\n' > isolated.off
ok "$gsa" approximate isolated.off iso.off --level 1 --quiet
# several connected components: two copies of a tetrahedron, apart
printf 'OFF\n8 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n5 0 0\n6 0 0\n5 1 0\n5 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 4 6 5\n3 4 5 7\n3 4 7 6\n3 5 6 7\n' > two.off
ok "$gsa" approximate two.off two_out.off --quiet
ok grep -q '^8 8' two_out.off

# --- convergence: a notice when the cap stops the iterations, the state in --stats
"$gsa" approximate "$data/triceratops.off" cap.off --level 2 --iterations 2 --stats cap.json 2> cap.err
grep -q "stopped at the iteration cap (2)" cap.err && pass || fail "no notice when the cap stops the iterations"
grep -q '"converged": false' cap.json && pass || fail "--stats does not say the iterations did not converge"
"$gsa" approximate "$data/fandisk.off" conv.off --level 1 --stats conv.json 2> conv.err
grep -q "iteration cap" conv.err && fail "a notice although the vertex set converged" || pass
grep -q '"converged": true' conv.json && pass || fail "--stats does not say the vertex set converged"
expect 1 "--min-removed" o.off -- "$gsa" approximate in.off o.off --min-removed 1
expect 1 "--min-removed" o.off -- "$gsa" approximate in.off o.off --min-removed -0.5
# A flag's message says what it takes as the flag's own rule, in plain numbers.
expect 1 "^gsa: error: --min-removed takes a fraction from 0 to below 1, not 'abc'$" o.off -- "$gsa" approximate in.off o.off --min-removed abc
ok "$gsa" approximate in.off min0.off --level 2 --min-removed 0 --quiet
ok "$gsa" approximate "$data/triceratops.off" merged.off --level 1 --merge-single-faces --quiet
ok "$gsa" approximate "$data/triceratops.off" plain.off --level 1 --quiet
counts() { grep -v '^#' "$1" | sed -n 2p | cut -d' ' -f1; }
[ "$(counts merged.off)" -lt "$(counts plain.off)" ] && pass || fail "--merge-single-faces did not lower the count"

# --- the error-driven mode
ok "$gsa" approximate in.off v300.off --vertices 300 --quiet
[ "$(counts v300.off)" -eq 300 ] && pass || fail "--vertices 300 did not give 300 vertices"
ok "$gsa" approximate in.off v300_noflip.off --vertices 300 --no-flip --quiet
cmp -s v300.off v300_noflip.off && fail "--no-flip changed nothing" || pass
"$gsa" approximate "$data/triceratops.off" few.off --vertices 10 --level 2 2> few.err
grep -q "not the 10 asked for" few.err && pass || fail "no notice when the target is below the skeleton"
# without --level, the skeleton is released below what level 0 allows
"$gsa" approximate in.off v20.off --vertices 20 --stats v20.json 2> v20.err >/dev/null
grep -q "the skeleton was released" v20.err && pass || fail "no notice when the skeleton is released ('$(cat v20.err)')"
[ "$(counts v20.off)" -eq 20 ] && pass || fail "--vertices 20 gave $(counts v20.off) vertices"
grep -q '"skeleton_released": true' v20.json && pass || fail "--stats does not say the skeleton was released"
ok "$gsa" approximate in.off err.off --max-error 0.01 --quiet
# a target below what the collapses can reach without crossing faces: the
# notice says that the repairs kept vertices (it said that the surface allows
# no fewer, and --vertices 5 gave 5 where 4 gave 44); likewise an error bound
# that stops no collapse
"$gsa" approximate in.off v4.off --vertices 4 2> v4.err >/dev/null
grep -q "not the 4 asked for: the collapses toward it made faces cross" v4.err && ! grep -q "allow no fewer" v4.err &&
  pass || fail "--vertices 4: '$(cat v4.err)'"
"$gsa" approximate in.off e03.off --max-error 0.3 2> e03.err >/dev/null
grep -q "which --max-error did not stop, went on until faces crossed" e03.err && pass || fail "--max-error 0.3: '$(cat e03.err)'"
# an error bound that refuses nothing gives fewer vertices than the paper's
# mode (gsa passed its level, so that knot1 kept 989 vertices of its level-2
# skeleton, where the paper's mode gives 533)
"$gsa" approximate "$data/knot1.off" loose.off --max-error 1e9 --quiet 2>/dev/null
"$gsa" approximate "$data/knot1.off" paper2.off --level 2 --quiet 2>/dev/null
[ "$(counts loose.off)" -lt "$(counts paper2.off)" ] && pass ||
  fail "--max-error 1e9 gave $(counts loose.off) vertices, the paper's mode at level 2 $(counts paper2.off)"
expect 1 "--vertices" o.off -- "$gsa" approximate in.off o.off --vertices 2
# a blank before an integer is refused as one after it is (' 2' was 2); an
# argument after --version is refused (it was ignored)
expect 1 "^gsa: error: --level takes an integer from 0 to 8, not ' 2'$" o.off -- "$gsa" approximate in.off o.off --level ' 2'
expect 1 "^gsa: error: --version takes no argument, not 'extra'$" - -- "$gsa" --version extra
expect 1 "^gsa: error: --max-error takes a number greater than 0, not '-1'$" o.off -- "$gsa" approximate in.off o.off --max-error -1
expect 1 "^gsa: error: --max-angle takes a number greater than 0 and at most 90, not '100'$" o.off -- "$gsa" approximate in.off o.off --max-angle 100
expect 1 "^gsa: error: --vertices takes an integer of at least 3, not '0'$" o.off -- "$gsa" approximate in.off o.off --vertices 0
# the notice of a bound that released the skeleton names no target when
# there is none (it said "stopped above 0 vertices")
err=$("$gsa" approximate in.off loose2.off --max-error 1e308 --quiet 2>&1 >/dev/null)
grep -q "refused no collapse" <<<"$err" && ! grep -q "above 0 vertices" <<<"$err" && pass || fail "--max-error 1e308 notice: '$err'"
# numbers are decimal (0x10 was read as 16), options long (-q was a file)
expect 1 "^gsa: error: --max-angle takes a number greater than 0 and at most 90, not '0x10'$" o.off -- "$gsa" approximate in.off o.off --max-angle 0x10
expect 1 "unknown option -q" o.off -- "$gsa" approximate in.off o.off -q
# an angle finer than the finest level's epsilon: said, not silently level 8
# --max-angle 60 is level 1's epsilon, as the table gives it (measured
# 60.000000000000007, it chose level 2), and 90 level 0's
for angle_level in "60 1" "90 0" "59.999 2"; do
  set -- $angle_level
  out=$("$gsa" approximate in.off angle.off --max-angle $1 --quiet --iterations 1)
  grep -q "^level: *$2 " <<<"$out" && pass || fail "--max-angle $1: '$out', expected level $2"
done
err=$("$gsa" approximate in.off fine.off --max-angle 0.01 --quiet --iterations 1 2>&1 >/dev/null); rc=$?
[ "$rc" -eq 0 ] && grep -q "no level's epsilon is at most 0.01 degrees: level 8" <<<"$err" && pass || fail "--max-angle 0.01: exit $rc, '$err'"

# --- the unit does not matter: the mesh scaled by 2^270 and 2^-270 (about
# 1e81 and 1e-81; exact in doubles, as awk doubles 270 times) gives the same
# output vertices and the same Hausdorff distance. (The approximation came back
# unchanged at 1e81; --measure and distance crashed there, and the tiny one was
# refused as of zero area.)
scale_off() {  # scale_off FACTOR IN OUT
  awk -v f="$1" 'NR == 1 || NF == 0 { print; next } !counts { counts = 1; n = $1; print; next }
    seen < n { ++seen; printf "%.17g %.17g %.17g\n", $1 * f, $2 * f, $3 * f; next } { print }' "$2" > "$3"
}
big=$(awk 'BEGIN { s = 1; for(i = 0; i < 270; ++i) s *= 2; printf "%.17g", s }')
tiny=$(awk 'BEGIN { s = 1; for(i = 0; i < 270; ++i) s /= 2; printf "%.17g", s }')
"$gsa" approximate in.off unit.off --level 2 --quiet --measure > unit.txt 2>&1
for factor in "$big" "$tiny"; do
  scale_off "$factor" in.off scaled_in.off
  "$gsa" approximate scaled_in.off scaled_out.off --level 2 --quiet --measure > scaled.txt 2>&1; rc=$?
  scale_off "$factor" unit.off unit_scaled.off
  if [ "$rc" -eq 0 ] && cmp -s unit_scaled.off scaled_out.off &&
     [ "$(grep Hausdorff unit.txt | cut -d'(' -f1)" = "$(grep Hausdorff scaled.txt | cut -d'(' -f1)" ]; then pass
  else fail "scaled by $factor: exit $rc, $(grep -h Hausdorff unit.txt scaled.txt | tr '\n' ' ')"; fi
  ok "$gsa" distance scaled_in.off scaled_out.off --quiet
done

# --- an interrupted run leaves no file: a signal while --measure runs, after
# the output was staged (a temporary file exists); SIGQUIT and SIGUSR1 left
# the temporary file
# (a shell's background job ignores SIGQUIT unless the job resets it)
for signal in TERM:143 QUIT:131 USR1:138; do
  rm -f cut.off
  (trap - QUIT; exec "$gsa" approximate "$data/bunny00.off" cut.off --quiet --measure) & pid=$!
  for _ in $(seq 1 1200); do ls -a | grep -q "gsa-partial" && break; sleep 0.05; done
  if ls -a | grep -q "gsa-partial"; then
    kill -"${signal%:*}" "$pid"; wait "$pid"; rc=$?
    if [ "$rc" -eq "${signal#*:}" ] && [ ! -e cut.off ] && ! ls -a | grep -q "gsa-partial"; then pass
    else fail "run ended by SIG${signal%:*}: exit $rc, left $(ls -a | grep -E 'cut.off|gsa-partial' | tr '\n' ' ')"; fi
  else
    wait "$pid"; fail "no temporary output seen while measuring"
  fi
  rm -f core core.*
done
# the distances that cannot be written are an output not written (exit 0
# before, the result lost)
if [ -w /dev/full ]; then
  expect 3 "cannot write the distances to the standard output" - -- sh -c "'$gsa' distance in.off in.off > /dev/full"
fi

# the input is never modified
[ "$(md5sum in.off | cut -d' ' -f1)" = "$sum_before" ] && pass || fail "the input was modified"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
