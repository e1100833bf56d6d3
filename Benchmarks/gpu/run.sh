#!/bin/bash
# On a GPU machine (issue 11): from build/gpu, which Benchmarks/gpu/bundle.sh made on the build
# machine, runs the CUDA tests and the GPU benchmark within 5 minutes and writes the results into
# the folder given: steps.txt (each step's exit status and seconds), the tests' output, and one
# svx-gpu-bench report (JSON) per volume. SVX_GPU_REHEARSE=1 tries the same steps without a GPU,
# smaller (the device's memory in host arrays, rays on the CPU).
set -u
out=${1:?usage: Benchmarks/gpu/run.sh OUTPUT_FOLDER}
root=$(cd "$(dirname "$0")/../.." && pwd)
bundle=${SVX_GPU_BUNDLE:-$root/build/gpu}
mkdir -p "$out"
export LD_LIBRARY_PATH=$bundle/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
: > "$out/steps.txt"

step() {
  local name=$1 limit=$2
  shift 2
  local start=$(date +%s%N)
  timeout "$limit" "$@" > "$out/$name.out" 2> "$out/$name.err"
  local rc=$?
  echo "$name rc=$rc $(( ($(date +%s%N) - start) / 1000000 )) ms" | tee -a "$out/steps.txt"
}

if command -v nvidia-smi > /dev/null; then
  nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv > "$out/device.txt" 2>&1
else
  echo "no nvidia-smi" > "$out/device.txt"
fi
if [ "${SVX_GPU_REHEARSE:-0}" = 1 ]; then
  step bench_phantom128 120 "$bundle/bin/svx-gpu-bench" --rehearse --generate phantom --size 128 --frames 3 \
    --parity-views 1 --sizes 320x240 640x360
  exit 0
fi
step cuda_tests 60 "$bundle/bin/svxCudaTests"
step bench_phantom512 60 "$bundle/bin/svx-gpu-bench" --generate phantom --size 512
step bench_phantom1024 100 "$bundle/bin/svx-gpu-bench" --generate phantom --size 1024 --parity-views 2
step bench_shapes1024 70 "$bundle/bin/svx-gpu-bench" --generate shapes --size 1024 --parity-views 2
