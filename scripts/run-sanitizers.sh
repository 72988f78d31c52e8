#!/usr/bin/env bash
# The whole CTest suite again, built with clang under AddressSanitizer (with LeakSanitizer) and
# UndefinedBehaviorSanitizer (RelWithDebInfo, -fno-sanitize-recover=all) in its own build directory (build-asan),
# with the libFuzzer targets of fuzz/ beside it. Any sanitizer report fails it, also one from a program a test runs
# (the reports go to files, whatever the program's exit code). Tests labelled "slow" run their short seed lists
# (FRTREE_SHORT_SEEDS=1); those labelled "timed" (tests/Labels.cmake: their expected end needs more speed than
# this build has within their time limits), the doxygen check (label "docs", not compiled code) and the package
# test and the ROS simulator test (label "package": they install the library, which this build does not link; the
# ROS nodes are not configured here) are left out.
# Usage: scripts/run-sanitizers.sh [extra ctest arguments, e.g. -R Scenario]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
dir=${FRTREE_SANITIZER_BUILD_DIR:-build-asan}
start=$(date +%s)

flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS="$flags" \
    -DFRTREE_BUILD_FUZZERS=ON -DOMPL_FRTREE_WITH_ROS=OFF
# Only what the tests run (test_*, the programs they call) and the fuzz targets: not the Google Benchmark programs,
# the demo or frtree_soak.
mapfile -t targets < <(cmake --build "$dir" --target help | sed -nE 's/^\.\.\. ((test|fuzz)_[A-Za-z_]+)$/\1/p')
targets+=(frtree_benchmark frtree_navigate frtree_generate frtree_scenario_info frtree_import_world)
cmake --build "$dir" -j"$(nproc)" --target "${targets[@]}"
built=$(date +%s)

reports=$(mktemp -d "${TMPDIR:-/tmp}/frtree_sanitizer_reports.XXXXXX")
export ASAN_OPTIONS="detect_leaks=1:strict_init_order=1:check_initialization_order=1:log_path=$reports/asan"
[ -x /usr/lib/llvm-14/bin/llvm-symbolizer ] && export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:log_path=$reports/ubsan"
# Leaks inside system libraries (fontconfig) are not ours: scripts/lsan-suppressions.txt.
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan-suppressions.txt:print_suppressions=0"
export FRTREE_SHORT_SEEDS=1
status=0
ctest --test-dir "$dir" --output-on-failure -j"$(nproc)" -LE "docs|package|timed" "$@" || status=$?
end=$(date +%s)

if compgen -G "$reports/*" > /dev/null; then
    echo "run-sanitizers: sanitizer reports:"
    for f in "$reports"/*; do
        echo "=== $f"
        cat "$f"
    done
    status=1
fi
rm -rf "$reports"
echo "run-sanitizers: build $((built - start)) s, tests $((end - built)) s, status $status"
exit $status
