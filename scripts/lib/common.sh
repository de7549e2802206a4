# Shared by scripts/*: package installation and small helpers. Source it, do not run it.

# ensure_apt_packages PKG...: install the Debian packages that are missing.
# Idempotent: when everything is present it neither updates the index nor installs.
ensure_apt_packages() {
  local missing=() pkg
  for pkg in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q 'install ok installed'; then
      missing+=("$pkg")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "==> installing missing packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  # Wait for another apt/dpkg (e.g. a parallel install) instead of failing at once.
  local lock=(-o DPkg::Lock::Timeout=300)
  $sudo apt-get "${lock[@]}" update -qq || { echo "error: apt-get update failed" >&2; return 1; }
  $sudo apt-get "${lock[@]}" install -y -qq --no-install-recommends "${missing[@]}" >/dev/null ||
    { echo "error: apt-get install ${missing[*]} failed" >&2; return 1; }
}

# Packages every host build needs.
# python3-canmatrix: an independent DBC decoder that checks docs/auv.dbc against the codec;
# python3-cryptography: an independent AES-CMAC for its check of the seals' tags.
# gnuplot-nox: the plots of mission and campaign reports (the campaign tests check them).
AUV_HOST_PACKAGES=(cmake ninja-build g++ pkg-config libeigen3-dev libcli11-dev
  libtomlplusplus-dev nlohmann-json3-dev libcpputest-dev libbenchmark-dev python3-canmatrix
  python3-cryptography gnuplot-nox libssl-dev)

# Packages the demo needs on top (plots).
AUV_DEMO_PACKAGES=(gnuplot-nox)

# Packages for campaigns on Slurm (scripts/campaign-slurm, tests/slurm/run): the client
# commands (sbatch, squeue, scontrol), the two daemons of the one-node test cluster, and
# munge, Slurm's authentication (the test runs its own munged with its own key and socket).
AUV_SLURM_PACKAGES=(slurm-client slurmctld slurmd munge)

# repo_root: the directory holding this checkout.
repo_root() { cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd; }

# configure_and_build PRESET: configure (once) and build one CMake preset.
configure_and_build() {
  local preset=$1
  echo "==> configure + build: $preset"
  cmake --preset "$preset" >/dev/null || { echo "error: configure $preset failed" >&2; return 1; }
  cmake --build --preset "$preset" || { echo "error: build $preset failed" >&2; return 1; }
}
