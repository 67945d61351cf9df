#!/usr/bin/env bash
# Builds the libFuzzer targets (Clang, OPSPACE_FUZZ, incremental) and runs each for a bounded
# time on a copy of its committed corpus (tests/fuzz/corpus/<target>/, never written to).
# Fails on any finding (crash, sanitizer report, uncaught exception, timeout, leak, OOM), naming
# the reproducer; exits 77 when Clang or libFuzzer is missing.
#   run_fuzz.sh [--build-dir DIR] [--seconds N] [--target robot_description|scenario|urdf]
# OPSPACE_FUZZ_SECONDS overrides the default time per target (25 s).
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
src="$(cd "$here/../.." && pwd)"
build="$src/build/fuzz"
seconds="${OPSPACE_FUZZ_SECONDS:-25}"
targets=(robot_description scenario urdf)
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build="$2"; shift 2 ;;
    --seconds) seconds="$2"; shift 2 ;;
    --target) targets=("$2"); shift 2 ;;
    *) echo "run_fuzz.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done

cxx=""
for c in "${OPSPACE_FUZZ_CXX:-}" clang++-14 clang++; do
  if [[ -n "$c" ]] && command -v "$c" >/dev/null; then cxx="$(command -v "$c")"; break; fi
done
if [[ -z "$cxx" ]]; then
  echo "SKIP: no clang++ (libFuzzer needs Clang): install clang-14 and libclang-rt-14-dev" \
       "(scripts/deps --fuzz)"
  exit 77
fi
mkdir -p "$build"
probe="$build/libfuzzer_probe"
if ! echo 'extern "C" int LLVMFuzzerTestOneInput(const char*, unsigned long) { return 0; }' |
    "$cxx" -fsanitize=fuzzer,address,undefined -x c++ - -o "$probe" 2>"$probe.log"; then
  echo "SKIP: $cxx cannot link -fsanitize=fuzzer,address,undefined: install libclang-rt-14-dev" \
       "(scripts/deps --fuzz)"
  sed 's/^/  /' "$probe.log"
  exit 77
fi

# One configure and build at a time (two ctest runs may start this together); the fuzzing
# itself runs in a folder of its own per run.
exec 9>"$build/.build.lock"
flock 9
if [[ ! -f "$build/CMakeCache.txt" ]]; then
  echo "== configuring $build with $cxx (the first build of core takes a few minutes)"
  # -O2 with line tables only (-g1): a finding's stack trace keeps its functions, files and lines
  # (inlined frames too); the full -g only added variables, and an eighth to the build's time.
  cmake -S "$src" -B "$build" -DOPSPACE_FUZZ=ON -DCMAKE_CXX_COMPILER="$cxx" \
        -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1" \
        >"$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
else  # a tree from an older checkout: re-read the CMake files (a new target, a new package)
  cmake "$build" >"$build/configure.log" 2>&1 || { cat "$build/configure.log"; exit 1; }
fi
start=$SECONDS
cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/fuzz_}" >"$build/build.log" 2>&1 ||
  { tail -n 60 "$build/build.log"; echo "FAIL: building the fuzz targets ($build/build.log)"; exit 1; }
flock -u 9
echo "== built in $((SECONDS - start)) s"

# Findings stop at the first; a leak or a sanitizer report counts as a crash.
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
failed=0
for t in "${targets[@]}"; do
  mkdir -p "$build/run"
  work="$(mktemp -d "$build/run/$t.XXXXXX")"
  mkdir -p "$work/corpus" "$work/artifacts"
  cp "$here/corpus/$t/"* "$work/corpus/"
  log="$work/fuzz.log"
  echo "== fuzz_$t: ${seconds} s on a copy of tests/fuzz/corpus/$t ($(ls "$work/corpus" | wc -l) inputs)"
  rc=0
  "$build/fuzz_$t" -max_total_time="$seconds" -timeout=5 -rss_limit_mb=2048 \
      -dict="$here/$t.dict" -artifact_prefix="$work/artifacts/" -print_final_stats=1 \
      -error_exitcode=1 -timeout_exitcode=1 \
      "$work/corpus" >"$log" 2>&1 || rc=$?
  grep -aE '^#[0-9]+[[:space:]]+(INITED|DONE)|^stat::(number_of_executed_units|peak_rss)' "$log" |
    sed 's/^/  /' || true
  artifacts=("$work/artifacts/"*)
  if [[ $rc -ne 0 || -e "${artifacts[0]}" ]]; then
    failed=1
    grep -aE -m 20 'ERROR|finding|runtime error|SUMMARY|Test unit written' "$log" | sed 's/^/  /' || true
    for a in "${artifacts[@]}"; do
      [[ -e "$a" ]] || continue
      echo "FAIL: fuzz_$t (exit $rc): reproducer $a"
      echo "  reproduce: $build/fuzz_$t $a"
      echo "  keep it:   cp $a $here/corpus/$t/ (after the fix)"
    done
    [[ -e "${artifacts[0]}" ]] || echo "FAIL: fuzz_$t exited $rc without a reproducer; log: $log"
    echo "  full log: $log"
  else
    rm -rf "$work"  # kept only with a finding
  fi
done
exit $failed
