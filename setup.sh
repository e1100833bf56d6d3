#!/usr/bin/env bash
# Set-up, build and run on Debian 12, as root (or a user with sudo), with nothing prepared:
#   ./setup.sh demo   install the Debian packages, configure, build, run the main job
#   ./setup.sh test   the same, then run every test; then the core's tests under ASan and UBSan
#                     and a short run of every fuzz target, in a second build folder
#   ./setup.sh build  install and build only
#   ./setup.sh package  install, build, make the Debian package (build/splitvoxel_*.deb)
#   ./setup.sh bench  install, build, run the benchmarks (docs/benchmarks/)
#   ./setup.sh fuzz [SECONDS]  install, build the sanitizer build only, run every fuzz target for
#                     SECONDS each (default 600) on its corpus in that build's fuzz-corpus/
#   ./setup.sh docs   install Doxygen only and make the class reference (docs/Doxyfile) in
#                     build/docs/html/ (index.html); no build, optional, not run by CI
# Idempotent: packages already installed are not fetched again, and the build is incremental.
# SVX_BUILD_DIR chooses the build folder (default: build, beside this script); the sanitizer build
# is beside it, with -sanitize appended.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
build="${SVX_BUILD_DIR:-${here}/build}"
sanitize_build="${build}-sanitize"
action="${1:-demo}"

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config
  # ParaView 5.11 and its VTK 9.2, with what their CMake configuration asks for
  paraview-dev python3-paraview python3-dev libopenmpi-dev openmpi-bin
  qtbase5-dev qttools5-dev qttools5-dev-tools libqt5svg5-dev libqt5x11extras5-dev qtxmlpatterns5-dev-tools
  libdouble-conversion-dev libutfcpp-dev liblz4-dev liblzma-dev libexpat1-dev libfreetype-dev
  libgl2ps-dev libglew-dev libjpeg-dev libpng-dev libtiff-dev libxml2-dev zlib1g-dev libgl-dev
  libx11-dev libxt-dev libeigen3-dev libtheora-dev
  # the project's own libraries
  libglm-dev libtbb-dev libsqlite3-dev sqlite3 libzstd-dev nlohmann-json3-dev libcli11-dev
  libopenvdb-dev libopenimageio-dev
  # tests
  libgtest-dev xvfb xauth python3-pytest python3-numpy python3-pil python3-matplotlib
  # the sanitizer build: clang, its sanitizer and libFuzzer runtimes, llvm-symbolizer for the stacks
  clang libclang-rt-14-dev llvm
)

as_root() {
  if [ "$(id -u)" -eq 0 ]; then
    "$@"
  elif command -v sudo > /dev/null; then
    sudo "$@"
  else
    echo "setup.sh: installing packages needs root (or sudo)" >&2
    exit 1
  fi
}

# Installs the packages named, or without any, the packages above.
install_packages() {
  local wanted=("$@")
  if [ ${#wanted[@]} -eq 0 ]; then
    wanted=("${packages[@]}")
  fi
  local missing=()
  for p in "${wanted[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2> /dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    if [ ${#wanted[@]} -eq 1 ]; then
      echo "setup.sh: ${wanted[0]} is installed"
    else
      echo "setup.sh: all ${#wanted[@]} Debian packages are installed"
    fi
    return
  fi
  echo "setup.sh: installing ${missing[*]}"
  as_root env DEBIAN_FRONTEND=noninteractive apt-get update -q
  as_root env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}

configure_and_build() {
  # The CUDA toolkit's usual home, when nvcc is not on PATH already (its absence is fine).
  if ! command -v nvcc > /dev/null && [ -x /usr/local/cuda/bin/nvcc ]; then
    export PATH="/usr/local/cuda/bin:${PATH}"
  fi
  # Debian's /usr/bin/python3 is the one that sees python3-paraview's VTK.
  cmake -S "${here}" -B "${build}" -G Ninja -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3
  cmake --build "${build}" --parallel "$(nproc)"
}

# The core alone, with ASan and UBSan, and the fuzz targets (Testing/Fuzz).
configure_and_build_sanitized() {
  cmake -S "${here}" -B "${sanitize_build}" -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSVX_ENABLE_VTK=OFF -DSVX_ENABLE_PARAVIEW=OFF -DSVX_ENABLE_CUDA=OFF \
    -DSVX_ENABLE_SANITIZERS=ON -DSVX_ENABLE_FUZZING=ON
  cmake --build "${sanitize_build}" --parallel "$(nproc)"
}

# Any sanitizer report (a leak included) fails the program that makes it; options the caller set
# come after these, so they win.
make_sanitizer_reports_fatal() {
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1${ASAN_OPTIONS:+:${ASAN_OPTIONS}}"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:${UBSAN_OPTIONS}}"
}

case "${action}" in
  demo)
    install_packages
    configure_and_build
    "${build}/bin/svx" demo --output-dir "${build}/demo"
    ;;
  test)
    install_packages
    configure_and_build
    ctest --test-dir "${build}" --output-on-failure --parallel "$(nproc)"
    configure_and_build_sanitized
    make_sanitizer_reports_fatal
    ctest --test-dir "${sanitize_build}" --output-on-failure --parallel "$(nproc)"
    "${here}/Testing/Fuzz/run_fuzzers.sh" "${sanitize_build}" 20
    ;;
  build)
    install_packages
    configure_and_build
    ;;
  package)
    install_packages
    configure_and_build
    (cd "${build}" && cpack -G DEB)
    ;;
  bench)
    install_packages
    configure_and_build
    # shellcheck source=/dev/null
    . "${build}/env.sh"
    /usr/bin/python3 "${here}/Benchmarks/convert_benchmark.py"
    /usr/bin/python3 "${here}/Benchmarks/crash_safety.py"
    xvfb-run -a -s "-ac -screen 0 1280x1024x24" /usr/bin/python3 "${here}/Benchmarks/render_benchmark.py"
    xvfb-run -a -s "-ac -screen 0 1280x1024x24" /usr/bin/python3 "${here}/Benchmarks/render_speed.py"
    xvfb-run -a -s "-ac -screen 0 1280x1024x24" env LD_PRELOAD="${build}/lib/libsvxexpatfix.so" \
      /usr/bin/python3 "${here}/Benchmarks/conformance_benchmark.py"
    /usr/bin/python3 "${here}/Benchmarks/out_of_core.py"
    ;;
  fuzz)
    install_packages
    configure_and_build_sanitized
    make_sanitizer_reports_fatal
    "${here}/Testing/Fuzz/run_fuzzers.sh" "${sanitize_build}" "${2:-600}" "${sanitize_build}/fuzz-corpus"
    ;;
  docs)
    # Doxygen alone (no build): the HTML goes to ${build}/docs/html; warnings go to stderr.
    install_packages doxygen
    mkdir -p "${build}/docs"
    docs_output="$(cd "${build}/docs" && pwd)"
    (cd "${here}" && SVX_DOCS_OUTPUT="${docs_output}" doxygen docs/Doxyfile)
    echo "setup.sh: the class reference is ${docs_output}/html/index.html"
    ;;
  *)
    echo "usage: ./setup.sh [demo|test|build|package|bench|fuzz [SECONDS]|docs]" >&2
    exit 2
    ;;
esac
