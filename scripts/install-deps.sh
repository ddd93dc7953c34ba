#!/usr/bin/env bash
# Installs everything stylefocus needs to build, test and run on Debian 12.
# Idempotent: packages already present are skipped, and apt is not touched at all when
# nothing is missing. Run as root (or with sudo available).
set -euo pipefail

PKGS=(
  build-essential cmake ninja-build pkg-config git
  libassimp-dev libglm-dev
  libepoxy-dev libegl-dev libgl-dev libopengl-dev libglfw3-dev libegl-mesa0 libgl1-mesa-dri
  libopencv-dev libopencv-contrib-dev
  nlohmann-json3-dev libcli11-dev libtbb-dev libxxhash-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libimgui-dev
  libavformat-dev libavcodec-dev libavutil-dev libswscale-dev ffmpeg
  xvfb xauth
  librsvg2-bin   # rsvg-convert: cli.LinesSvgMatchesLinesLayer renders the --lines-svg output
  parallel       # GNU parallel: cli.PullShardsChunksResumeAndSlurm runs the docs' render-farm recipe
  jq             # scripts/studio-bench.sh (make bench) reads the studio's --stats JSON
  fonts-dejavu-core  # stylefocus-studio's UI font (ImGui's built-in one otherwise)
)

# --list: print the package names, one a line (scripts/check-deps.sh reads them).
if [ "${1:-}" = "--list" ]; then printf '%s\n' "${PKGS[@]}"; exit 0; fi

missing=()
for p in "${PKGS[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PKGS[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "install-deps: missing packages (${missing[*]}) and not root; run as root" >&2
    exit 1
  fi
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# How much that is (apt's own estimate, with the dependencies): a first install is large.
size=$(LC_ALL=C $SUDO apt-get install --assume-no --no-install-recommends "${missing[@]}" 2>/dev/null \
         | grep -E '^(Need to get|After this operation)' | tr '\n' ' ' || true)
[ -z "$size" ] || echo "install-deps: $size"
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
