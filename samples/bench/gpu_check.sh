#!/usr/bin/env bash
# The GPU check: on a machine with an NVIDIA GPU (headless, through EGL's device platform, which the
# gl backend tries first), the figures that cannot be measured on llvmpipe: the benchmark with cpu
# and gl side by side, the peers' scenes on gl, the main job (Fig. 6, default size) and Fig. 6 at
# the paper's scale (about 155k grains and a faucet of 100k fluid particles: the goal is 60 frames
# per second or more, twelve times the paper's 5). Prints everything, and writes it to
# $OUT/gpu_check.txt when OUT is set.
#   samples/bench/gpu_check.sh            uses build/release (make build), or builds it with the
#                                         release preset when it is missing (cmake, ninja, a compiler)
# Where the machine lacks the GL loaders, unpack Debian's (libegl1 libglvnd0 libopengl0 libgl1
# libglx0) into .gl/ first: every .gl/*.deb found is unpacked into / (the device tool's README).
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${SANDWATER_BUILD:-$root/build/release}
out=${OUT:-}
log=$(mktemp)
say() { echo "$@" | tee -a "$log"; }
run() { say "\$ $*"; "$@" 2>&1 | tee -a "$log"; say "(exit ${PIPESTATUS[0]})"; }

shopt -s nullglob
debs=("$root"/.gl/*.deb)
if [ ${#debs[@]} -gt 0 ]; then
  for f in "${debs[@]}"; do dpkg -x "$f" /; done
  ldconfig
fi
vendor=/usr/local/nvidia/share/glvnd/egl_vendor.d/10_nvidia.json
[ -f "$vendor" ] && export __EGL_VENDOR_LIBRARY_FILENAMES=${__EGL_VENDOR_LIBRARY_FILENAMES:-$vendor}

if [ ! -x "$build/samples/sandwater_benchmark" ]; then
  (cd "$root" && cmake --preset release >/dev/null && cmake --build --preset release) || { echo "error: no build"; exit 2; }
fi

say "== machine"
run nproc
command -v nvidia-smi >/dev/null && run nvidia-smi --query-gpu=name,driver_version,memory.total --format=csv
say "== benchmark, cpu and gl side by side (static model, then the paper's)"
run "$build/samples/sandwater_benchmark" --backend cpu,gl --sizes 64k,256k --steps 5
run "$build/samples/sandwater_benchmark" --backend gl --sizes 64k,256k,1M --steps 5 --model paper
say "== the peers' reference scenes on gl (Taichi's figures come from shared/peers/run.sh on a CPU)"
run "$build/samples/sandwater_peers" --backend gl --sizes 64k --steps 100
say "== the main job (Fig. 6, default size) on gl: ms/frame per frame"
run "$build/samples/faucet_on_sand" --backend gl --frames 240 --every 20
say "== Fig. 6 at the paper's scale on gl"
run "$build/samples/faucet_on_sand" --backend gl --full --frames 240 --every 20
if [ -n "$out" ]; then mkdir -p "$out" && cp "$log" "$out/gpu_check.txt"; fi
rm -f "$log"
