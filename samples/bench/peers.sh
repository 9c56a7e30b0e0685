#!/usr/bin/env bash
# sandwater beside Taichi on the peers' reference scenes (shared/peers): Taichi (shared/peers/run.sh),
# then sandwater (sandwater_peers), then Taichi again, one after the other on this machine, and the
# ratio of sandwater's particle-steps/s to the mean of Taichi's two runs (the machine is shared:
# absolute figures move by up to 50% between runs, the ratio far less).
#   samples/bench/peers.sh [SIZE]        SIZE 16k or 64k (default 64k); make bench-peers SIZE=16k
# Needs build/release/samples/sandwater_peers (make build) and shared/peers beside the repository
# (or PEERS_DIR); run.sh makes its own Taichi venv on first use (PyPI).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
size=${1:-64k}
peers=${PEERS_DIR:-$root/../shared/peers}
bin=${SANDWATER_PEERS:-$root/build/release/samples/sandwater_peers}
[ -x "$peers/run.sh" ] || { echo "error: no $peers/run.sh (set PEERS_DIR)" >&2; exit 2; }
[ -x "$bin" ] || { echo "error: no $bin (make build first)" >&2; exit 2; }
log=$(mktemp)
trap 'rm -f "$log"' EXIT
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
echo "== Taichi (before)"; "$peers/run.sh" "$size" | tee -a "$log"
echo "== sandwater";       "$bin" --sizes "$size" --threads 2 --steps 100 | tee -a "$log"
echo "== Taichi (after)";  "$peers/run.sh" "$size" | tee -a "$log"
python3 - "$log" "$size" <<'EOF'
import re, sys
rate = {}
for line in open(sys.argv[1]):
    m = re.match(r"RESULT (\S+) (\S+) (\S+): .*particle-steps/s=([0-9.e+-]+)", line)
    if m:
        peer = "taichi" if m.group(1).startswith("taichi") else m.group(1)
        rate.setdefault((peer, m.group(2)), []).append(float(m.group(4)))
print(f"\n{'scene':<12} {'sandwater':>12} {'Taichi (mean of 2)':>19} {'ratio':>7}   ({sys.argv[2]}, particle-steps/s)")
for scene, peer_scene in (("sph", "sph"), ("dem", "dem"), ("dem-static", "dem")):
    ours, theirs = rate.get(("sandwater", scene)), rate.get(("taichi", peer_scene))
    if not ours or not theirs:
        continue
    t = sum(theirs) / len(theirs)
    label = scene if scene != "dem" else "dem-paper"
    print(f"{label:<12} {ours[0]:12.3e} {t:19.3e} {ours[0] / t:7.2f}")
EOF
