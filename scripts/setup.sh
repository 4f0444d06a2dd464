#!/usr/bin/env bash
# Installs what motionseg needs on a fresh Debian 12 machine (as root): Debian packages for the
# native and WASM builds (and GNU time, for the scale benchmark) and the browser tests, then the
# npm packages. Elsewhere it prints the exact packages to install and stops.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make libeigen3-dev nlohmann-json3-dev googletest libgtest-dev emscripten time)
# The end-to-end tests drive Debian's Chromium; `npm start` does not need it.
if [[ "${1:-}" == "--with-browser" ]]; then packages+=(chromium); fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if ((${#missing[@]})); then
  if [[ ! -f /etc/debian_version ]] || ! command -v apt-get >/dev/null; then
    echo "motionseg: this is not Debian. Install the equivalents of: ${missing[*]}" >&2
    echo "(Debian 12: apt-get install -y ${missing[*]}) and run again." >&2
    exit 1
  fi
  if [[ $(id -u) -ne 0 ]]; then
    echo "motionseg: missing Debian packages: ${missing[*]}" >&2
    echo "Run as root:  apt-get update && apt-get install -y ${missing[*]}" >&2
    exit 1
  fi
  echo "motionseg: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}"
fi

node_major=$(node -p 'process.versions.node.split(".")[0]')
if ((node_major < 20)); then
  echo "motionseg: Node.js >= 20 is required (found $(node --version))" >&2
  exit 1
fi

# npm ci when node_modules is absent or older than the lock file.
if [[ ! -f node_modules/.package-lock.json || package-lock.json -nt node_modules/.package-lock.json ]]; then
  npm ci --no-audit --no-fund
fi
