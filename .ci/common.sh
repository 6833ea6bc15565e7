# Shared by ./run and ./test: install the Debian packages that are missing, then
# configure and build into build/. Sourced, not run.

# Everything the current tree builds with. Only missing ones are installed.
RECONSIM_PACKAGES=(
  cmake g++ make ccache pkg-config
  libeigen3-dev nlohmann-json3-dev libcli11-dev liblua5.4-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libvtk9-dev xvfb xauth
  libpugixml-dev  # OpenSim's .osim models are XML
  poppler-utils  # pdftotext: the plot tests read the labels back from the PDF
  qtbase5-dev libqt5svg5-dev libvtk9-qt-dev
)

reconsim_install_missing_packages() {
  local missing=()
  local package
  for package in "${RECONSIM_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$package")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "Installing missing packages: ${missing[*]}"
  local sudo=()
  [ "$(id -u)" -ne 0 ] && sudo=(sudo)
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}"
}

# ccache keyed on paths relative to the checkout, so a fresh clone elsewhere (CI)
# reuses the cache of this one.
reconsim_use_ccache() {
  export CCACHE_BASEDIR="$PWD"
  export CCACHE_NOHASHDIR=1
  export CCACHE_SLOPPINESS="${CCACHE_SLOPPINESS:-pch_defines,time_macros,include_file_mtime,include_file_ctime}"
  export CCACHE_MAXSIZE="${CCACHE_MAXSIZE:-5G}"
}

reconsim_jobs() { nproc 2>/dev/null || echo 2; }

# reconsim_build DIR [cmake options...]
reconsim_build() {
  local dir="$1"
  shift
  cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache "$@" >/dev/null
  cmake --build "$dir" -j "$(reconsim_jobs)"
}
