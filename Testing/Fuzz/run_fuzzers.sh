#!/usr/bin/env bash
# Build the libFuzzer targets (clang, ASan + UBSan) and fuzz each for a given time.
#   Testing/Fuzz/run_fuzzers.sh SECONDS_PER_TARGET [TARGET...]
# Environment: FUZZ_BUILD (default build-fuzz), DATA_DIR (default ../shared/data),
# JOBS (build jobs), FUZZ_NO_BUILD=1 (use the targets already built, e.g. to run several
# copies of this script side by side on other targets). The growing corpora stay in FUZZ_BUILD/corpus/TARGET, findings
# (crashes, leaks, timeouts, out-of-memory inputs) in FUZZ_BUILD/findings/TARGET; copy a
# finding into Testing/Fuzz/corpus/TARGET once it is fixed: ctest replays that folder.
set -euo pipefail
cd "$(dirname "$0")/../.."
ROOT=$(pwd)
SECONDS_PER_TARGET=${1:?seconds per target}
shift
TARGETS=("$@")
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(FuzzMeshReader FuzzGLTFScene FuzzSceneDocument FuzzPipeline)
FB=${FUZZ_BUILD:-build-fuzz}
DATA=${DATA_DIR:-../shared/data}
FLAGS="-O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined -fsanitize=fuzzer-no-link"
if [ "${FUZZ_NO_BUILD:-0}" != 1 ]; then
CC=clang CXX=clang++ cmake -S "$ROOT" -B "$FB" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS="$FLAGS" -DCMAKE_CXX_FLAGS="$FLAGS" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DBUILD_TESTING=ON -DILLUSTRATION_BUILD_FUZZERS=ON -DILLUSTRATION_WRAP_PYTHON=OFF \
  -DILLUSTRATION_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build "$FB" -j "${JOBS:-$(nproc)}" --target "${TARGETS[@]}"
python3 Testing/Fuzz/make_seeds.py "$FB/seeds" "$DATA" >/dev/null
fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
for t in "${TARGETS[@]}"; do
  mkdir -p "$FB/corpus/$t" "$FB/findings/$t"
  log="$FB/findings/$t/log.txt"
  set +e
  # One forked worker that goes on after a finding (each is saved in findings/).
  "$FB/bin/$t" -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
    -max_total_time="$SECONDS_PER_TARGET" -timeout=20 -rss_limit_mb=2560 \
    -max_len=65536 -artifact_prefix="$FB/findings/$t/" \
    "$FB/corpus/$t" "$FB/seeds/$t" "Testing/Fuzz/corpus/$t" >"$log" 2>&1
  rc=$?
  set -e
  runs=$(grep -o '^#[0-9]*' "$log" | tr -d '#' | tail -1)
  found=$(find "$FB/findings/$t" -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' | wc -l)
  echo "$t: ${runs:-?} executions in ${SECONDS_PER_TARGET} s, exit $rc, $found finding(s) in $FB/findings/$t"
done
