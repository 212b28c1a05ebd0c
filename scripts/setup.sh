#!/usr/bin/env bash
# Installs everything the workspace needs that cargo does not fetch itself.
# Idempotent: a second run only checks. Run as root on a fresh machine.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
if [ -x "$here/setup-mujoco.sh" ]; then
  bash "$here/setup-mujoco.sh"
fi
rustup component list --installed 2>/dev/null | grep '^rustfmt' >/dev/null || rustup component add rustfmt 2>/dev/null || true
rustup component list --installed 2>/dev/null | grep '^clippy' >/dev/null || rustup component add clippy 2>/dev/null || true
# Headless Chromium (Debian package) for the animation's browser check
# (scripts/check_animation.sh, comparisons/tests/animation_browser.rs).
if ! command -v chromium >/dev/null 2>&1 && command -v apt-get >/dev/null 2>&1; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends chromium >/dev/null \
    || { apt-get update >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends chromium >/dev/null; }
fi
