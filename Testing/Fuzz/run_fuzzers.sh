#!/usr/bin/env bash
# Runs every libFuzzer target of a build for a while and says what each found:
#   run_fuzzers.sh BUILD_DIR SECONDS_PER_TARGET [CORPUS_ROOT]
# BUILD_DIR is configured with SVX_ENABLE_FUZZING=ON; its targets are bin/svxFuzz*. Each grows its
# corpus in CORPUS_ROOT/<target> (default BUILD_DIR/fuzz-corpus), starting from the seeds that
# bin/svxMakeFuzzSeeds writes afresh into BUILD_DIR/fuzz-seeds/<target>; its log and findings
# (crash-*, leak-*, timeout-*, oom-*) go to CORPUS_ROOT/<target>.log and CORPUS_ROOT/<target>-findings/.
# Fails when any target finds anything.
set -euo pipefail

if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: $0 BUILD_DIR SECONDS_PER_TARGET [CORPUS_ROOT]" >&2
  exit 2
fi
build="$(cd "$1" && pwd)"
seconds="$2"
corpus_root="${3:-${build}/fuzz-corpus}"
seeds="${build}/fuzz-seeds"

rm -rf "${seeds}"
"${build}/bin/svxMakeFuzzSeeds" "${seeds}"

fuzzers=("${build}"/bin/svxFuzz*)
if [ ! -x "${fuzzers[0]}" ]; then
  echo "run_fuzzers.sh: no fuzz targets (bin/svxFuzz*) in ${build}" >&2
  exit 2
fi

failed=()
for fuzzer in "${fuzzers[@]}"; do
  name="$(basename "${fuzzer}")"
  corpus="${corpus_root}/${name}"
  findings="${corpus_root}/${name}-findings"
  log="${corpus_root}/${name}.log"
  mkdir -p "${corpus}" "${findings}"
  # libFuzzer writes new inputs into the first folder only: the seeds stay as they are made.
  inputs=("${corpus}")
  if [ -d "${seeds}/${name}" ]; then
    inputs+=("${seeds}/${name}")
  fi
  # A scratch TMPDIR of its own, for whatever files a target writes (and leaves when it crashes).
  scratch="${corpus_root}/${name}-tmp"
  mkdir -p "${scratch}"
  status=0
  TMPDIR="${scratch}" "${fuzzer}" -max_total_time="${seconds}" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="${findings}/" "${inputs[@]}" > "${log}" 2>&1 || status=$?
  rm -rf "${scratch}"
  executions="$(sed -n 's/^stat::number_of_executed_units: *//p' "${log}" | tail -n 1)"
  if [ "${status}" -eq 0 ]; then
    echo "run_fuzzers.sh: ${name}: ${executions:-?} executions in ${seconds} s, nothing found"
  else
    echo "run_fuzzers.sh: ${name}: FOUND something after ${executions:-?} executions (exit ${status}); log ${log}:"
    tail -n 60 "${log}"
    # libFuzzer names the input it kept: "... Test unit written to <path>".
    sed -n "s/^.*Test unit written to /run_fuzzers.sh: ${name}: the input is /p" "${log}" | sort -u
    failed+=("${name}")
  fi
done

if [ ${#failed[@]} -gt 0 ]; then
  echo "run_fuzzers.sh: findings in ${failed[*]}" >&2
  exit 1
fi
