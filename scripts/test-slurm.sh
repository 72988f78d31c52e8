#!/usr/bin/env bash
# A real Slurm cluster on this one machine (Debian's slurm-wlm and munge) runs scripts/slurm/benchmark.sbatch: the
# quick configuration as a job array of 3 shards plus the dependent merge job. Every task must complete, each shard
# must hold its share of the worlds, and the merged database every world and run.
#
# munged, slurmctld and slurmd run from a generated configuration in a private state directory, on free ports. Every
# process the test starts carries FRTREE_SLURM_TEST=<state directory> in its environment (the jobs too, through
# sbatch --export=ALL); at exit, also after a failure or an interruption, those processes and no others are stopped,
# and so are the leftovers of an earlier run that was killed. A lock keeps two runs from overlapping. Every wait is
# bounded and ends with an error saying what did not happen.
#
# Usage: bash scripts/test-slurm.sh [BUILD_DIR]   (as root: slurmd starts the jobs; BUILD_DIR default: build)
#   FRTREE_SLURM_STATE    state directory (default /tmp/frtree-slurm-test; wiped at the start)
#   FRTREE_SLURM_TIMEOUT  seconds the jobs may take (default 240)
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath -m "${1:-build}")
state=${FRTREE_SLURM_STATE:-/tmp/frtree-slurm-test}
timeout=${FRTREE_SLURM_TIMEOUT:-240}
marker="FRTREE_SLURM_TEST=$state"
stamp="$state/.frtree-slurm-test"  # marks a directory this test may wipe
conf="$state/slurm.conf"
socket="$state/munge/munge.socket"
node=frtree
start_time=$SECONDS

say()
{
    echo "test-slurm: $*"
}

fail()
{
    echo "test-slurm: FAILED: $*" >&2
    exit 1
}

# Waits until "$@" succeeds, at most $1 seconds (checked every half second); then fails with message $2.
wait_for()
{
    local seconds=$1 message=$2
    shift 2
    local deadline=$((SECONDS + seconds))
    until "$@" > /dev/null 2>&1; do
        [ $SECONDS -lt $deadline ] || fail "$message (waited $seconds s)"
        sleep 0.5
    done
}

# Whether process /proc/N ($1) works in the state directory or has a file in it open.
uses_state()
{
    local link
    for link in "$1"/cwd "$1"/fd/*; do
        [[ $(readlink "$link" 2> /dev/null) == "$state"/* ]] && return 0
    done
    return 1
}

# The processes of this test: those whose environment holds the marker, the slurmstepd processes using the state
# directory (slurmd gives them an empty environment), and the daemons named in its pid files (if their command line
# names the state directory).
ours()
{
    local dir p f
    for dir in /proc/[0-9]*; do
        p=${dir#/proc/}
        if tr '\0' '\n' 2> /dev/null < "$dir/environ" | grep -qxF "$marker"; then
            echo "$p"
        fi
    done
    steps
    for f in "$state"/run/*.pid; do
        [ -f "$f" ] || continue
        p=$(cat "$f")
        if [[ $p =~ ^[0-9]+$ ]] && tr '\0' ' ' 2> /dev/null < "/proc/$p/cmdline" | grep -qF "$state/"; then
            echo "$p"
        fi
    done
}

running()
{
    # A zombie (state Z) has ended; it only waits for its parent.
    local stat
    stat=$(cat "/proc/$1/stat" 2> /dev/null) || return 1
    stat=${stat##*) }
    [ "${stat:0:1}" != Z ]
}

# Stops the processes of this test: TERM, then KILL whatever is left after 10 s.
stop_ours()
{
    local pids alive p i
    mapfile -t pids < <(ours | sort -un)
    [ ${#pids[@]} -gt 0 ] || return 0
    say "stopping ${#pids[@]} processes of this test: $(for p in "${pids[@]}"; do
        printf '%s ' "$p ($(cat "/proc/$p/comm" 2> /dev/null))"
    done)"
    kill -TERM "${pids[@]}" 2> /dev/null || true
    for ((i = 0; i < 100; ++i)); do
        alive=()
        for p in "${pids[@]}"; do if running "$p"; then alive+=("$p"); fi; done
        [ ${#alive[@]} -gt 0 ] || return 0
        sleep 0.1
    done
    say "killing ${alive[*]} (still running 10 s after TERM): $(ps -o pid=,stat=,args= -p "${alive[*]// /,}")"
    kill -KILL "${alive[@]}" 2> /dev/null || true
}

# The slurmstepd processes of this test (each job's step runs in one; it ends soon after its job).
steps()
{
    local dir
    for dir in /proc/[0-9]*; do
        if [ "$(cat "$dir/comm" 2> /dev/null)" = slurmstepd ] && uses_state "$dir"; then echo "${dir#/proc/}"; fi
    done
}

cleanup()
{
    if [ -f "$conf" ] && [ -n "$(ours)" ]; then
        # Cancel the jobs and let their steps end while slurmd runs; bounded, in case slurmctld is gone.
        SLURM_CONF=$conf timeout 10 scancel --quiet --user="$(id -un)" 2> /dev/null || true
        local deadline=$((SECONDS + 15))
        while [ $SECONDS -lt $deadline ] && { [ -n "$(SLURM_CONF=$conf timeout 5 squeue -h -o %i 2> /dev/null)" ] ||
            [ -n "$(steps)" ]; }; do sleep 0.5; done
    fi
    stop_ours
    wait 2> /dev/null || true  # reap the daemons this shell started
}

diagnostics()
{
    local f
    for f in "$state"/log/* "$state"/out/slurm/*.out; do
        [ -s "$f" ] || continue
        echo "----- $f (last 25 lines)" >&2
        tail -n 25 "$f" >&2
    done
    if [ -f "$conf" ]; then
        echo "----- squeue" >&2
        SLURM_CONF=$conf timeout 5 squeue >&2 2> /dev/null || true
    fi
}

on_exit()
{
    local status=$?
    trap - EXIT
    [ $status -eq 0 ] || diagnostics
    cleanup
    [ $status -ne 0 ] || say "passed in $((SECONDS - start_time)) s"
    exit $status
}

free_port()
{
    python3 -c 'import socket; s = socket.socket(); s.bind(("", 0)); print(s.getsockname()[1])'
}

write_config()
{
    local ctld_port slurmd_port host
    ctld_port=$(free_port)
    slurmd_port=$(free_port)
    while [ "$slurmd_port" = "$ctld_port" ]; do slurmd_port=$(free_port); done
    host=$(hostname -s)
    cat > "$conf" << EOF
# Generated by scripts/test-slurm.sh: one node, this machine; no cgroups, no accounting.
ClusterName=frtreetest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/run/slurmctld.pid
SlurmdPidFile=$state/run/slurmd.pid
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
MinJobAge=600
KillWait=5
MessageTimeout=10
NodeName=$node NodeHostname=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
    say "slurmctld on port $ctld_port, slurmd on port $slurmd_port ($(nproc) CPUs)"
}

munge_works()
{
    munge -n --socket="$socket" | unmunge --socket="$socket"
}

node_idle()
{
    [ "$(SLURM_CONF=$conf timeout 5 sinfo -h -n "$node" -o %T)" = idle ]
}

start_cluster()
{
    mkdir -p "$state"/{munge,munge-key,ctld,spool,run,log,out}
    chmod 755 "$state" "$state/munge"
    chmod 700 "$state/munge-key"
    mungekey --create --keyfile="$state/munge-key/munge.key"
    # In the foreground, as children of this shell, which reaps them; without the lock (fd 9), which a killed run's
    # leftovers would otherwise hold.
    env "$marker" munged --foreground --socket="$socket" --key-file="$state/munge-key/munge.key" \
        --pid-file="$state/run/munged.pid" --log-file="$state/log/munged.log" \
        --seed-file="$state/munge-key/munged.seed" > "$state/log/munged.out" 2>&1 9>&- &
    wait_for 10 "munged does not answer on $socket" munge_works
    write_config
    env "$marker" slurmctld -D -f "$conf" > "$state/log/slurmctld.out" 2>&1 9>&- &
    env "$marker" slurmd -D -f "$conf" -N "$node" > "$state/log/slurmd.out" 2>&1 9>&- &
    wait_for 30 "node $node is not idle in slurmctld" node_idle
}

# Submits the benchmark; sets array_job and merge_job.
submit()
{
    local out
    out=$(env "$marker" SLURM_CONF="$conf" FRTREE_CONFIG=benchmarks/configs/quick.cfg FRTREE_SHARDS=3 \
        FRTREE_OUTPUT="$state/out" FRTREE_BENCHMARK="$build/bin/frtree_benchmark" \
        bash scripts/slurm/benchmark.sbatch)
    echo "$out"
    array_job=$(sed -n 's/^benchmark.sbatch: array job \([0-9]*\):.*/\1/p' <<< "$out")
    merge_job=$(sed -n 's/^benchmark.sbatch: merge job \([0-9]*\) .*/\1/p' <<< "$out")
    if [ -z "$array_job" ] || [ -z "$merge_job" ]; then fail "benchmark.sbatch did not report its two jobs"; fi
}

jobs_done()
{
    [ -z "$(SLURM_CONF=$conf timeout 5 squeue -h -j "$array_job,$merge_job" -o %i)" ]
}

# Every task of job $1 ended COMPLETED with exit code 0; $2 tasks.
check_job()
{
    local info completed
    info=$(SLURM_CONF=$conf timeout 10 scontrol -o show job "$1")
    completed=$(grep -c 'JobState=COMPLETED .*ExitCode=0:0' <<< "$info" || true)
    [ "$completed" -eq "$2" ] || fail "job $1: $completed of $2 tasks COMPLETED with exit code 0:
$(grep -o 'JobId=[0-9]* .*JobState=[A-Z_]*\|ExitCode=[0-9:]*' <<< "$info")"
}

query()
{
    sqlite3 -batch -noheader "$state/out/quick.db" "$1"
}

expect()
{
    [ "$2" = "$3" ] || fail "$1: expected '$3', got '$2'"
}

check_results()
{
    check_job "$array_job" 3
    check_job "$merge_job" 1
    local k f
    for k in 0 1 2; do
        expect "logs of shard $k" "$(ls "$state/out/shard-$k/logs")" "quick_seed0$((k + 1)).log"
    done
    for f in quick.db quick.pdf quick_summary.md quick_summary.csv plots/quick_complete_rate.png manifest.json; do
        [ -s "$state/out/$f" ] || fail "the merge wrote no $state/out/$f"
    done
    grep -q "merged the logs of 3 worlds from 3 shards" "$state/out/slurm/merge.out" ||
        fail "the merge job's output does not report 3 worlds from 3 shards"
    expect "experiments" "$(query 'SELECT name FROM experiments ORDER BY id' | tr '\n' ' ')" \
        "quick_seed01 quick_seed02 quick_seed03 "
    expect "planners" "$(query 'SELECT COUNT(DISTINCT name) FROM plannerConfigs')" 5
    expect "runs per world" "$(query 'SELECT COUNT(*) FROM runs GROUP BY experimentid' | tr '\n' ' ')" "5 5 5 "
    expect "worlds with a reference" "$(query 'SELECT COUNT(*) FROM experiments WHERE optimallength > 0')" 3
}

[ "$(id -u)" -eq 0 ] || { echo "test-slurm: run it as root (slurmd starts the jobs): sudo bash $0" >&2; exit 2; }
[[ $state == /?* ]] || { echo "test-slurm: FRTREE_SLURM_STATE must be an absolute path, not /" >&2; exit 2; }
[[ $timeout =~ ^[1-9][0-9]*$ ]] || { echo "test-slurm: FRTREE_SLURM_TIMEOUT must be a number of seconds" >&2; exit 2; }
bash scripts/install-deps.sh slurm
[ -x "$build/bin/frtree_benchmark" ] || fail "no $build/bin/frtree_benchmark (build first: bash scripts/run-tests.sh)"
mkdir -p "$(dirname "$state")"
exec 9> "$state.lock"
if ! flock -n 9; then
    say "waiting for $state.lock (another run of this test holds it)"
    flock -w 300 9 || fail "$state.lock is still held by another run after 300 s"
fi
if [ -e "$state" ] && [ ! -e "$stamp" ] && [ -n "$(ls -A "$state")" ]; then
    fail "$state exists and was not made by this test: set FRTREE_SLURM_STATE to another directory"
fi
trap on_exit EXIT
trap 'exit 130' INT TERM
stop_ours  # leftovers of a run that was killed before its cleanup
rm -rf "$state"
mkdir -p "$state"
touch "$stamp"
start_cluster
submit
say "waiting for the jobs (at most $timeout s)"
wait_for "$timeout" "jobs $array_job (3 shards) and $merge_job (merge) have not finished" jobs_done
check_results
