#!/usr/bin/env bash
# What fuzzing (make fuzz) and sanitizer builds (make test-sanitize) need beyond
# scripts/install-deps.sh: clang with libFuzzer and the sanitizer runtimes (Debian 12: clang 14,
# libclang-rt-14-dev), and ccache. Idempotent: installs only what is missing.
set -euo pipefail
PKGS=(clang libclang-rt-14-dev ccache)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "installing: ${missing[*]}"
  SUDO=""; [[ $(id -u) -ne 0 ]] && SUDO=sudo
  $SUDO apt-get update -qq
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
