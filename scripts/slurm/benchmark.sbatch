#!/usr/bin/env bash
#SBATCH --job-name=frtree-submit
#SBATCH --cpus-per-task=1
#SBATCH --time=00:05:00
# frtree_benchmark on a Slurm cluster: a job array with one task per shard (frtree_benchmark --shard K/N), then a
# merge job (frtree_benchmark --merge) that starts only once every shard has succeeded (--dependency=afterok).
#
# Submit from the repository, with the output directory on a file system every node sees:
#   FRTREE_CONFIG=benchmarks/configs/full.cfg FRTREE_SHARDS=8 FRTREE_OUTPUT=/shared/frtree/full \
#       bash scripts/slurm/benchmark.sbatch
# ("sbatch scripts/slurm/benchmark.sbatch" with the same variables submits both from a small job instead.)
#
#   FRTREE_CONFIG       configuration file(s), separated by spaces (required)
#   FRTREE_OUTPUT       output directory (required): shard K writes FRTREE_OUTPUT/shard-K, the merge FRTREE_OUTPUT
#                       (database, summary, plots, logs/, references/), Slurm's job output FRTREE_OUTPUT/slurm/
#   FRTREE_SHARDS       number of shards N, array tasks 0..N-1 (default 4)
#   FRTREE_CPUS         CPUs per shard, passed on as --jobs (default 1; planning times are wall-clock bound)
#   FRTREE_BENCHMARK    the frtree_benchmark program (default: build/bin/frtree_benchmark of this repository)
#   FRTREE_ARGS         more frtree_benchmark options for every shard and the merge, e.g. "--log-level info"
#   FRTREE_SBATCH_ARGS  more sbatch options for both jobs, e.g. "--partition=short --time=01:00:00"
# Inside the jobs FRTREE_STAGE (shard or merge) says which part runs; it is set by the submission.
set -euo pipefail

die()
{
    echo "benchmark.sbatch: $*" >&2
    exit 2
}

shard_dir()
{
    echo "$FRTREE_OUTPUT/shard-$1"
}

run_shard()
{
    local k=${SLURM_ARRAY_TASK_ID:?the shard stage runs as a task of the job array}
    local configs=()
    for c in $FRTREE_CONFIG; do configs+=(--config "$c"); done
    # shellcheck disable=SC2086  # FRTREE_ARGS is a list of options
    exec "$FRTREE_BENCHMARK" "${configs[@]}" --shard "$k/$FRTREE_SHARDS" --output-dir "$(shard_dir "$k")" \
        --jobs "${SLURM_CPUS_PER_TASK:-1}" $FRTREE_ARGS
}

run_merge()
{
    local dirs=()
    for ((k = 0; k < FRTREE_SHARDS; ++k)); do dirs+=("$(shard_dir "$k")"); done
    # shellcheck disable=SC2086
    exec "$FRTREE_BENCHMARK" --merge "${dirs[@]}" --output-dir "$FRTREE_OUTPUT" $FRTREE_ARGS
}

submit()
{
    command -v sbatch > /dev/null || die "sbatch not found (is this a Slurm login node?)"
    [ -n "${FRTREE_CONFIG:-}" ] || die "set FRTREE_CONFIG to the configuration file(s)"
    [ -n "${FRTREE_OUTPUT:-}" ] || die "set FRTREE_OUTPUT to an output directory on a shared file system"
    FRTREE_SHARDS=${FRTREE_SHARDS:-4}
    [[ $FRTREE_SHARDS =~ ^[1-9][0-9]*$ ]] || die "FRTREE_SHARDS must be a positive integer, got '$FRTREE_SHARDS'"
    [[ ${FRTREE_CPUS:=1} =~ ^[1-9][0-9]*$ ]] || die "FRTREE_CPUS must be a positive integer, got '$FRTREE_CPUS'"
    # Inside a submitting job this script is Slurm's copy: the repository is where sbatch was run.
    local repo
    repo=${SLURM_SUBMIT_DIR:-$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)}
    FRTREE_BENCHMARK=${FRTREE_BENCHMARK:-$repo/build/bin/frtree_benchmark}
    [ -x "$FRTREE_BENCHMARK" ] || die "$FRTREE_BENCHMARK is not an executable (build it, or set FRTREE_BENCHMARK)"
    # The jobs may start elsewhere: every path becomes absolute.
    local configs=() c
    for c in $FRTREE_CONFIG; do
        [ -f "$c" ] || die "FRTREE_CONFIG: no file $c"
        configs+=("$(realpath "$c")")
    done
    FRTREE_BENCHMARK=$(realpath "$FRTREE_BENCHMARK")
    mkdir -p "$FRTREE_OUTPUT/slurm"
    FRTREE_OUTPUT=$(realpath "$FRTREE_OUTPUT")
    export FRTREE_CONFIG="${configs[*]}" FRTREE_OUTPUT FRTREE_SHARDS FRTREE_BENCHMARK FRTREE_ARGS="${FRTREE_ARGS:-}"

    local script array merge
    script=$(realpath "${BASH_SOURCE[0]}")
    # shellcheck disable=SC2086  # FRTREE_SBATCH_ARGS is a list of options
    array=$(FRTREE_STAGE=shard sbatch --parsable --export=ALL --job-name=frtree-shard \
        --array=0-$((FRTREE_SHARDS - 1)) --cpus-per-task="$FRTREE_CPUS" \
        --output="$FRTREE_OUTPUT/slurm/shard-%a.out" ${FRTREE_SBATCH_ARGS:-} "$script")
    array=${array%%;*}  # "jobid;cluster" on multi-cluster sites
    # shellcheck disable=SC2086
    merge=$(FRTREE_STAGE=merge sbatch --parsable --export=ALL --job-name=frtree-merge \
        --dependency=afterok:"$array" --kill-on-invalid-dep=yes --cpus-per-task=1 \
        --output="$FRTREE_OUTPUT/slurm/merge.out" ${FRTREE_SBATCH_ARGS:-} "$script")
    merge=${merge%%;*}
    echo "benchmark.sbatch: array job $array: $FRTREE_SHARDS shards of $FRTREE_CONFIG into $FRTREE_OUTPUT/shard-K"
    echo "benchmark.sbatch: merge job $merge (after every shard succeeded) into $FRTREE_OUTPUT"
}

case "${FRTREE_STAGE:-submit}" in
    shard) run_shard ;;
    merge) run_merge ;;
    submit) submit ;;
    *) die "unknown FRTREE_STAGE '$FRTREE_STAGE' (shard, merge, or unset to submit)" ;;
esac
