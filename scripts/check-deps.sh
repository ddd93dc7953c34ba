#!/usr/bin/env bash
# The guard against "works on my machine": every file the build uses from the system (each
# library it links, each system include folder, each CMake package config it loaded) must belong
# to a Debian package that scripts/install-deps.sh installs, directly or as a dependency that
# apt would pull in for it. A package present only by accident (as libopengl-dev was) fails this
# check on the machine that has it, long before a fresh machine fails to configure.
#   usage: scripts/check-deps.sh BUILD_DIR
set -euo pipefail
build=${1:?usage: check-deps.sh BUILD_DIR}
here=$(cd "$(dirname "$0")" && pwd)
command -v dpkg-query >/dev/null || { echo "check-deps: skipped: not a Debian system (no dpkg-query)"; exit 77; }
[ -f "$build/CMakeCache.txt" ] && [ -f "$build/build.ninja" ] || { echo "check-deps: $build is not a configured Ninja build"; exit 2; }

# What the build uses: /usr paths in the link and compile lines, and the package configs.
used=$( {
  grep -oE '/usr/[^ ";:]+\.(so(\.[0-9.]+)?|a)\b' "$build/build.ninja" || true
  grep -oE '(-isystem|-I) ?/usr/[^ ";]+' "$build/build.ninja" | sed -E 's/^(-isystem|-I) ?//' || true
  grep -E '^[A-Za-z0-9_]+_DIR:PATH=/usr/' "$build/CMakeCache.txt" | cut -d= -f2- || true
  # Libraries find modules resolved (a REQUIRED component that is found but never linked, as
  # FindOpenGL's libOpenGL, still fails configure where it is missing). FindOpenGL also looks
  # for GLU, which nothing here needs or requires.
  grep -E '^[A-Za-z0-9_]+_LIBRARY:FILEPATH=/usr/' "$build/CMakeCache.txt" | grep -v '^OPENGL_glu_LIBRARY:' | cut -d= -f2- || true
} | sort -u)

# Package -> the packages apt installs for it. For a dependency "a | b", apt takes an alternative
# already being installed (one install-deps.sh lists) and otherwise the first; virtual names map
# to their installed provider.
closure=$(dpkg-query -W -f='${Package}\t${db:Status-Status}\t${Depends}, ${Pre-Depends}\t${Provides}\n' | awk -F'\t' -v roots="$(bash "$here/install-deps.sh" --list | tr '\n' ' ')" '
  function name(s) { sub(/\(.*/, "", s); sub(/:[a-z0-9]+/, "", s); gsub(/ /, "", s); return s }
  $2 == "installed" {
    pkg = $1; installed[pkg] = 1; deps[pkg] = $3
    n = split($4, pv, ","); for (i = 1; i <= n; i++) { v = name(pv[i]); if (v != "" && !(v in provider)) provider[v] = pkg }
  }
  END {
    n = split(roots, q, " "); head = 1
    for (i = 1; i <= n; i++) listed[q[i]] = 1
    while (head <= n) {
      p = q[head++]; if (p == "" || (p in seen)) continue
      if (!(p in installed) && (p in provider)) p = provider[p]
      if (p in seen) continue
      seen[p] = 1
      m = split(deps[p], ds, ",")
      for (i = 1; i <= m; i++) {
        k = split(ds[i], alt, "|"); d = name(alt[1])
        for (j = 1; j <= k; j++) { a = name(alt[j]); if ((a in listed) || (a in seen)) { d = a; break } }
        if (d != "" && !(d in seen)) q[++n] = d
      }
    }
    for (p in seen) print p
  }')

missing=0; checked=0
while IFS= read -r f; do
  [ -e "$f" ] || continue
  if [ -d "$f" ]; then
    # A folder (an include directory) may belong to many packages, listed in no set order
    # (/usr/include: base-files first on a fresh root, a -dev package here): it is there when
    # any of them is installed.
    owners=$(dpkg-query -S "$f" 2>/dev/null | grep -F ": $f" | head -1 | sed -E 's/: [^:]*$//' | tr ',' '\n' |
      sed -E 's/^ +//; s/:.*$//') || true
    if [ -n "$owners" ]; then
      checked=$((checked+1))
      if ! grep -qxF -f <(printf '%s\n' $owners) <<<"$closure"; then
        echo "check-deps: the build uses $f, from the Debian package '$(head -1 <<<"$owners")', which scripts/install-deps.sh does not install"
        missing=$((missing+1))
      fi
      continue
    fi
  fi
  owner=$(dpkg-query -S "$f" 2>/dev/null | head -1 | cut -d: -f1 | cut -d, -f1) || true
  [ -n "$owner" ] || owner=$(dpkg-query -S "$(readlink -f "$f")" 2>/dev/null | head -1 | cut -d: -f1 | cut -d, -f1) || true
  [ -n "$owner" ] || continue   # a folder many packages share (/usr/include), or not from a package
  checked=$((checked+1))
  if ! grep -qxF "$owner" <<<"$closure"; then
    echo "check-deps: the build uses $f, from the Debian package '$owner', which scripts/install-deps.sh does not install"
    missing=$((missing+1))
  fi
done <<<"$used"

if [ "$missing" -gt 0 ]; then
  echo "check-deps: $missing of $checked system files the build uses need packages a fresh machine would lack: add them to scripts/install-deps.sh"
  exit 1
fi
echo "check-deps: all $checked system files the build uses come from packages that install-deps.sh installs ($(wc -l <<<"$closure") with their dependencies)"
