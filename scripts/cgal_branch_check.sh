#!/usr/bin/env bash
# Lays the package out as it would sit in a CGAL branch and checks that it
# compiles there without the named-parameter overlay:
#   WORK_DIR/Gaussian_sphere_sampling/{include,examples,test,doc,package_info}
#     (include/ without internal/np_overlay/), and
#   WORK_DIR/cgal/include, a copy of CGAL's headers with
#     package_info/STL_Extension_parameters_interface.patch applied, which adds
#     the package's named parameters to CGAL's central list.
# Checks, in order: the patch applies and adds every parameter declared in
# include/CGAL/Gaussian_sphere_sampling/internal/parameters_interface.h (read
# from that file, so the check follows its changes); a lean translation unit
# fails with the package's "not registered" message against unpatched CGAL and
# compiles against the patched copy; a test translation unit and an example
# compile; package_info/Gaussian_sphere_sampling/dependencies lists the CGAL
# packages that the headers include.
#
# Usage: scripts/cgal_branch_check.sh WORK_DIR   runs the checks (the ctest test)
#        scripts/cgal_branch_check.sh --update   rewrites the patch (from the
#          parameters of parameters_interface.h) and the dependencies file
# Environment: CGAL_INCLUDE_DIR, the folder holding CGAL/ (default /usr/include);
# CXX (default c++).
# Exit codes: 0 success, 1 bad arguments, 2 missing input, 3 a check failed.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
cgal_include=${CGAL_INCLUDE_DIR:-/usr/include}
cxx=${CXX:-c++}
interface=$root/include/CGAL/Gaussian_sphere_sampling/internal/parameters_interface.h
central=CGAL/STL_Extension/internal/parameters_interface.h
patch_file=$root/package_info/STL_Extension_parameters_interface.patch
dependencies_file=$root/package_info/Gaussian_sphere_sampling/dependencies

fail() { echo "cgal_branch_check: $2" >&2; exit "$1"; }

case "${1:-}" in
  --update) update=1; work=$(mktemp -d); trap 'rm -rf "$work"' EXIT ;;
  ""|-*) fail 1 "usage: $0 WORK_DIR | --update" ;;
  *) update=0; work=$1 ;;
esac
[ -f "$cgal_include/$central" ] || fail 2 "no CGAL headers in $cgal_include (set CGAL_INCLUDE_DIR)"
[ -f "$interface" ] || fail 2 "$interface not found"
parameters=$(grep '^CGAL_add_named_parameter(' "$interface") || fail 2 "no named parameter in $interface"

if [ "$update" = 1 ]; then
  # The patch is against the CGAL found here; CGAL_INCLUDE_DIR picks another.
  { cat "$cgal_include/$central"; printf '\n// Gaussian_sphere_sampling\n%s\n' "$parameters"; } > "$work/new"
  diff -u --label "a/STL_Extension/include/$central" --label "b/STL_Extension/include/$central" \
    "$cgal_include/$central" "$work/new" > "$patch_file" && fail 3 "the patch is empty"
  [ $? -eq 1 ] || fail 3 "diff failed"
  echo "wrote $patch_file"
fi
[ -f "$patch_file" ] || fail 2 "$patch_file not found (run $0 --update)"

# --- the layout
package=$work/Gaussian_sphere_sampling
rm -rf "$package" "$work/cgal"
mkdir -p "$package/examples" "$package/test" "$package/doc" "$package/package_info" "$work/cgal/include"
cp -r "$root/include" "$package/include"
rm -rf "$package/include/CGAL/Gaussian_sphere_sampling/internal/np_overlay"
cp -r "$root/examples/Gaussian_sphere_sampling" "$package/examples/"
cp -r "$root/test/Gaussian_sphere_sampling" "$package/test/"
cp -r "$root/doc/Gaussian_sphere_sampling" "$package/doc/"
cp -r "$root/package_info/Gaussian_sphere_sampling" "$package/package_info/"
cp -r "$cgal_include/CGAL" "$work/cgal/include/"
patch -s -d "$work/cgal/include" -p3 < "$patch_file" || fail 3 "the patch does not apply to the CGAL in $cgal_include"

missing=$(grep -vxF -f "$work/cgal/include/$central" <<< "$parameters" || true)
[ -z "$missing" ] || fail 3 "the patch does not add (run $0 --update):
$missing"
extra=$(grep '^CGAL_add_named_parameter(' "$work/cgal/include/$central" | grep -vxF -f "$cgal_include/$central" \
        | grep -vxF -f <(echo "$parameters") || true)
[ -z "$extra" ] || echo "note: the patch also adds parameters that parameters_interface.h does not declare:
$extra"

# --- compilation, without the overlay
flags=(-std=c++17 -fsyntax-only -frounding-math -DCGAL_LINKED_WITH_TBB "-DGSS_DATA_DIR=\"unused\""
       -I "$package/include")
cat > "$work/registered.cpp" <<'EOF'
#include <CGAL/Gaussian_sphere_sampling/named_parameters.h>
int main() { (void)CGAL::parameters::gauss_sphere_level(1).random_seed(2); return 0; }
EOF
if "$cxx" "${flags[@]}" -I "$cgal_include" "$work/registered.cpp" 2> "$work/unpatched.log"; then
  fail 3 "a translation unit using the package's parameters compiles against unpatched CGAL without the overlay: the check cannot tell"
fi
grep -q "not registered with CGAL" "$work/unpatched.log" \
  || fail 3 "against unpatched CGAL, no 'not registered' message; the compiler said: $(head -c 2000 "$work/unpatched.log")"
flags+=(-I "$work/cgal/include")
for source in "$work/registered.cpp" \
              "$package/test/Gaussian_sphere_sampling/test_feature_detection.cpp" \
              "$package/examples/Gaussian_sphere_sampling/detect_features.cpp"; do
  "$cxx" "${flags[@]}" "$source" || fail 3 "$source does not compile in the CGAL branch layout"
  echo "compiles in the CGAL branch layout: ${source#"$work"/}"
done

# --- dependencies: the CGAL packages (from the $URL line of each CGAL header)
# that the package's headers include, and the package itself, as CGAL lists them
(cd "$package/include" && find CGAL -name '*.h' | LC_ALL=C sort | sed 's/.*/#include <&>/') > "$work/all_headers.cpp"
"$cxx" "${flags[@]/-fsyntax-only/-M}" "$work/all_headers.cpp" > "$work/all_headers.d" \
  || fail 3 "the package's headers do not preprocess together"
included=$(tr ' \\' '\n\n' < "$work/all_headers.d" | grep "^$work/cgal/include/CGAL/" | LC_ALL=C sort -u)
unknown=$(xargs grep -L '^// \$URL' <<< "$included" || true)
[ -z "$unknown" ] || fail 3 "no \$URL line, hence no package, in: $unknown"
found=$(xargs grep -h -m1 '^// \$URL' <<< "$included" | sed -n 's|.*/blob/[^/]*/\([^/]*\)/include/.*|\1|p'
        echo Gaussian_sphere_sampling)
found=$(LC_ALL=C sort -u <<< "$found")
if [ "$update" = 1 ]; then
  echo "$found" > "$dependencies_file"
  echo "wrote $dependencies_file"
elif ! diff <(echo "$found") "$dependencies_file" > "$work/dependencies.diff"; then
  fail 3 "$dependencies_file is stale (run $0 --update):
$(cat "$work/dependencies.diff")"
fi
echo "cgal_branch_check: passed"
