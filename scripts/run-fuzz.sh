#!/usr/bin/env bash
# Runs each libFuzzer target of fuzz/ for a fixed number of inputs (about a minute each on 2 cores) from its seed
# corpus: fuzz/corpus/<target>/ plus the shipped files (scenarios/*.yaml; scenarios/maps/*.yaml with their image;
# benchmarks/configs/*.cfg; scenarios/worlds/*.world). The targets are built by scripts/run-sanitizers.sh (build-asan, clang, ASan + UBSan).
# A finding fails it: a crash, a sanitizer report, an input taking over 10 s, an exception other than the reader's
# error, an error that does not name the file (and the field), a single allocation over 512 MB or 2 GB in all;
# the input is left in $FRTREE_FUZZ_ARTIFACTS (default build-asan/fuzz-artifacts).
# Usage: scripts/run-fuzz.sh [target...]   (FRTREE_FUZZ_RUNS=N overrides every target's count, FRTREE_FUZZ_SEED the seed)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${FRTREE_SANITIZER_BUILD_DIR:-build-asan}
artifacts=${FRTREE_FUZZ_ARTIFACTS:-$dir/fuzz-artifacts}
mkdir -p "$artifacts"
declare -A runs=([scenario]=12000 [map_server]=30000 [benchmark_config]=150000 [sdf_world]=20000)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(scenario map_server benchmark_config sdf_world)

# The shipped files each target reads, copied into its corpus (a map is its YAML, a NUL byte, then its image).
seed_shipped() {
    local target=$1 corpus=$2
    case $target in
        scenario) cp scenarios/*.yaml "$corpus/" ;;
        benchmark_config) cp benchmarks/configs/*.cfg "$corpus/" ;;
        sdf_world) cp scenarios/worlds/*.world "$corpus/" ;;
        map_server)
            for yaml in scenarios/maps/*.yaml; do
                image=$(sed -n 's/^image: *//p' "$yaml")
                { cat "$yaml"; printf '\0'; cat "$(dirname "$yaml")/$image"; } > "$corpus/$(basename "$yaml" .yaml)"
            done ;;
    esac
}

export ASAN_OPTIONS="detect_leaks=1:strict_init_order=1"
[ -x /usr/lib/llvm-14/bin/llvm-symbolizer ] && export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
for target in "${targets[@]}"; do
    corpus=$(mktemp -d "${TMPDIR:-/tmp}/frtree_fuzz_corpus.XXXXXX")
    cp fuzz/corpus/"$target"/* "$corpus/"
    seed_shipped "$target" "$corpus"
    log="$artifacts/$target.log"
    start=$(date +%s)
    rc=0
    "$dir/bin/fuzz_$target" -runs="${FRTREE_FUZZ_RUNS:-${runs[$target]}}" -seed="${FRTREE_FUZZ_SEED:-1}" \
        -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=512 -dict="fuzz/$target.dict" -print_final_stats=1 \
        -artifact_prefix="$artifacts/$target-" "$corpus" > "$log" 2>&1 || rc=$?
    executed=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
    echo "run-fuzz: $target: ${executed:-?} inputs in $(( $(date +%s) - start )) s, corpus $(ls "$corpus" | wc -l) files, exit $rc"
    if [ $rc -ne 0 ]; then
        grep -E -A3 "FUZZ FINDING|ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error|Test unit written" "$log" || tail -40 "$log"
        status=1
    fi
    rm -rf "$corpus"
done
exit $status
