#!/bin/bash
# On the build machine: gathers what Benchmarks/gpu/run.sh needs on a GPU machine that has no
# VTK, no CUDA toolkit and no network into build/gpu (bin: the CUDA tests and svx-gpu-bench;
# lib: the libraries they load, but the C library's own). The CUDA runtime is linked statically
# into libsvxcuda.so: the GPU machine needs only its driver. Carry build/gpu there.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
bundle=$build/gpu
for binary in svx-gpu-bench svxCudaTests; do
  [ -x "$build/bin/$binary" ] || { echo "bundle.sh: $build/bin/$binary is missing (a build with nvcc makes it)" >&2; exit 1; }
done
rm -rf "$bundle"
mkdir -p "$bundle/bin" "$bundle/lib"
cp "$build/bin/svx-gpu-bench" "$build/bin/svxCudaTests" "$bundle/bin/"
ldd "$build/bin/svx-gpu-bench" "$build/bin/svxCudaTests" | awk '$2 == "=>" && $3 ~ /^\// { print $3 }' | sort -u |
  while read -r library; do
    case $(basename "$library") in
      libc.so*|libm.so*|libpthread.so*|libdl.so*|librt.so*|ld-linux*) ;;
      *) cp -L "$library" "$bundle/lib/" ;;
    esac
  done
du -sh "$bundle"
