# Shared steps of setup.sh and test.sh: install what is missing, extract CGAL's
# meshes, configure and build in Release into build/. Each step does nothing
# when its work is already done, so that a second run neither reinstalls nor
# rebuilds from scratch.

GSS_PACKAGES="cmake make g++ ccache patch libcgal-dev libeigen3-dev libboost-dev catch2 libtbb-dev doxygen libmeshoptimizer-dev libopenmesh-dev gnuplot-nox python3"
GSS_DATA_ARCHIVE=/usr/share/doc/libcgal-dev/data.tar.gz

gss_missing_packages() {
  local missing=""
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
  done
  echo "$missing"
}

gss_install_packages() {
  local missing demo
  missing=$(gss_missing_packages $GSS_PACKAGES)
  demo=$(gss_missing_packages libcgal-demo)
  [ -z "$missing$demo" ] && return 0
  if [ "$(id -u)" -ne 0 ]; then
    echo "error: missing Debian packages:$missing$demo; run this script as root to install them" >&2
    exit 2
  fi
  echo "Installing:$missing$demo"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  [ -n "$missing" ] && apt-get install -y -qq --no-install-recommends $missing
  # CGAL's data archive with the paper's meshes (fandisk, triceratops, ...).
  [ -n "$demo" ] && apt-get install -y -qq --no-install-recommends libcgal-demo
  return 0
}

gss_extract_data() {
  [ -f data/meshes/fandisk.off ] && return 0
  if [ ! -f "$GSS_DATA_ARCHIVE" ]; then
    echo "error: $GSS_DATA_ARCHIVE not found (Debian package libcgal-demo)" >&2
    exit 2
  fi
  mkdir -p data
  tar xzf "$GSS_DATA_ARCHIVE" -C data --strip-components=1 data/meshes
}

gss_build() {
  if [ ! -f build/CMakeCache.txt ]; then
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
  fi
  cmake --build build -j "$(nproc)"
}

# Everything both quick-start commands need before they run anything.
gss_prepare() {
  gss_install_packages
  gss_extract_data
  gss_build
}
