#!/usr/bin/env bats
# The studies on a real Slurm: Debian's slurm-wlm and munge (installed here
# when missing), one node of this machine's CPUs on localhost, every daemon
# (munged, slurmctld, slurmd) started by this file with its configuration,
# state, spool, logs and pid files in the file's temporary directory, and
# stopped by their pid files at the end, also when a test fails. No cgroups
# (proctrack/linuxproc, task/none). Accounting is off (sacct would need
# slurmdbd): the steps are counted in slurmd's log (SlurmdDebug=verbose logs
# each step's launch and each task's exit code), the jobs' end states in the
# job completion file (jobcomp/filetxt). Daemons that do not start fail the
# tests, with their logs; they are never skipped.
load helpers

SLURM_DIR="$BATS_FILE_TMPDIR/slurm"
export SLURM_CONF="$SLURM_DIR/slurm.conf"

# A TCP port nobody listens on.
free_port() {
  local p
  for _ in $(seq 50); do
    p=$((20000 + RANDOM % 30000))
    [ -z "$(ss -Htln "sport = :$p" 2> /dev/null)" ] && { echo "$p"; return 0; }
  done
  return 1
}

daemon_logs() {
  local f
  for f in munged.log slurmctld.log slurmd.log; do
    [ -e "$SLURM_DIR/$f" ] && { echo "--- $f (last 40 lines)"; tail -40 "$SLURM_DIR/$f"; }
  done
}

# Process $1 is a daemon this file started (its command line names this
# directory): no other process is ever signalled.
ours() {
  [ -n "$1" ] && grep -qF "$SLURM_DIR" "/proc/$1/cmdline" 2> /dev/null
}

# Process $1 has ended: no such process, or one killed and not reaped (the
# first process here never reaps).
ended() {
  [ ! -e "/proc/$1" ] || [ "$(awk '{ print $3 }' "/proc/$1/stat" 2> /dev/null)" = Z ]
}

# Each daemon's name and pid, read from its pid file once it has started, in
# $SLURM_DIR/started (the daemons remove their pid files as they stop).
note_started() {
  local i
  for i in $(seq 20); do [ -s "$SLURM_DIR/$1.pid" ] && break; sleep 0.5; done
  echo "$1 $(cat "$SLURM_DIR/$1.pid" 2> /dev/null)" >> "$SLURM_DIR/started"
}

stop_daemons() {
  local pid i
  [ -e "$SLURM_DIR/started" ] || return 0
  # the jobs a failed test left, first
  if ours "$(awk '$1 == "slurmctld" { print $2 }' "$SLURM_DIR/started")" && [ -n "$(squeue -h -o %i 2> /dev/null)" ]; then
    scancel $(squeue -h -o %i) 2> /dev/null
    for i in $(seq 60); do [ -z "$(squeue -h -o %i 2> /dev/null)" ] && break; sleep 1; done
  fi
  # slurmd, slurmctld, munged: the reverse order of their start
  for pid in $(tac "$SLURM_DIR/started" | awk '{ print $2 }'); do
    ours "$pid" && ! ended "$pid" || continue
    kill -TERM "$pid"
    for i in $(seq 40); do ended "$pid" && break; sleep 0.5; done
    ended "$pid" || kill -KILL "$pid"
  done
  rm -f "$SLURM_DIR/started"
}

start_daemons() {
  local node cpus d=$SLURM_DIR
  node=$(hostname -s)
  cpus=$(nproc)
  mkdir -p "$d/state" "$d/spool" "$d/munge"
  # munged wants its socket's directory, and those above it, open to all.
  chmod 755 "$d/munge" "$d" "$BATS_FILE_TMPDIR" "$BATS_RUN_TMPDIR" "$(dirname "$BATS_FILE_TMPDIR")" 2> /dev/null
  mungekey --create --keyfile="$d/munge/munge.key" || return 1
  munged --key-file="$d/munge/munge.key" --socket="$d/munge/munge.socket" --pid-file="$d/munged.pid" \
    --log-file="$d/munged.log" --seed-file="$d/munge/munged.seed" 3>&- || return 1
  note_started munged
  : > "$d/plugstack.conf"
  cat > "$SLURM_CONF" << EOF
ClusterName=grtest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$d/munge/munge.socket
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/slurmctld.log
SlurmdLogFile=$d/slurmd.log
SlurmctldDebug=info
SlurmdDebug=verbose
PlugStackConfig=$d/plugstack.conf
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$d/jobcomp.txt
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
MpiDefault=none
ReturnToService=2
KillWait=30
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=gr Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
  slurmctld -f "$SLURM_CONF" 3>&- || return 1
  note_started slurmctld
  slurmd -f "$SLURM_CONF" -N "$node" 3>&- || return 1
  note_started slurmd
  local i
  for i in $(seq 60); do
    [ "$(sinfo -h -N -o %T 2> /dev/null)" = idle ] && return 0
    sleep 1
  done
  echo "the node did not become idle in 60 s: $(sinfo -N 2>&1)"
  return 1
}

setup_file() {
  # the tests skip in the sanitized pass (plain_pass_only): no daemons then
  [ -z "${GR_MAKEFLAGS:-}" ] || return 0
  if ! command -v slurmctld > /dev/null || ! command -v slurmd > /dev/null || ! command -v sbatch > /dev/null ||
    ! command -v munged > /dev/null || ! command -v mungekey > /dev/null; then
    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge > /dev/null; } 2>&1 ||
      { echo "could not install slurm-wlm and munge (as root, with apt-get)"; return 1; }
  fi
  mkdir -p "$SLURM_DIR"
  if ! start_daemons > "$SLURM_DIR/start.log" 2>&1; then
    cat "$SLURM_DIR/start.log"
    daemon_logs
    stop_daemons
    return 1
  fi
}

teardown_file() {
  stop_daemons
}

teardown() {
  # the local reference run (make and its recipes) of a test that failed
  # before waiting for it
  local pid
  pid=$(cat "$BATS_TEST_TMPDIR/local.pid" 2> /dev/null) || return 0
  pkill -TERM -P "$pid"
  kill -TERM "$pid" 2> /dev/null
  return 0
}

# slurmd's log of job $1: the number of steps launched, and of tasks that
# exited with code $2.
steps_launched() { grep -c "launch task StepId=$1\.[0-9]* " "$SLURM_DIR/slurmd.log"; }
steps_exited() { grep -c "\[$1\.[0-9]*\] task 0 ([0-9]*) exited with exit code $2\.$" "$SLURM_DIR/slurmd.log"; }
# The end state of job $1 (COMPLETED, TIMEOUT, ...) from the completion file.
job_state() { grep -o "^JobId=$1 .* JobState=[A-Z_]*" "$SLURM_DIR/jobcomp.txt" | sed 's/.*JobState=//'; }
# The seconds job $1 ran, from its start and end in the completion file.
job_seconds() {
  local start end
  start=$(grep -o "^JobId=$1 .* StartTime=[^ ]*" "$SLURM_DIR/jobcomp.txt" | sed 's/.*StartTime=//')
  end=$(grep -o "^JobId=$1 .* EndTime=[^ ]*" "$SLURM_DIR/jobcomp.txt" | sed 's/.*EndTime=//')
  echo $(($(date -d "$end" +%s) - $(date -d "$start" +%s)))
}
# Waits (up to $2 seconds) for job $1 to end; prints its end state.
wait_job() {
  local i
  for i in $(seq "$2"); do
    [ -n "$(job_state "$1")" ] && { job_state "$1"; return 0; }
    sleep 1
  done
  echo "job $1 has not ended after $2 s: $(squeue 2>&1)" >&2
  return 1
}

# The simulations of the plan of make ARGS (as if nothing were made).
simulations() {
  make -n -B -C "$ROOT" "$@" | grep -c -E '^bin/gr-(pack|load|drive) '
}

# same_tables A B: the same tables under both study directories, each with the
# same header and rows (the history lines name the directory and differ).
same_tables() {
  local f n=0
  [ "$(cd "$1" && find . -name '*.tsv' | sort)" = "$(cd "$2" && find . -name '*.tsv' | sort)" ] ||
    { echo "the tables differ: $(diff <(cd "$1" && find . -name '*.tsv' | sort) <(cd "$2" && find . -name '*.tsv' | sort))" >&2; return 1; }
  for f in $(cd "$1" && find . -name '*.tsv' | sort); do
    cmp -s <(data_of "$1/$f") <(data_of "$2/$f") || { echo "$f differs:" >&2; diff <(data_of "$1/$f") <(data_of "$2/$f") >&2; return 1; }
    n=$((n + 1))
  done
  [ "$n" -gt 0 ] || { echo "no tables in $1" >&2; return 1; }
  echo "$n"
}

@test "inside an allocation, make -j2 figure2 PRESET=tiny RUN=\"srun -n1 -c1 --exact --mem=0\": each simulation a Slurm step, the tables of a local run" {
  plain_pass_only "a study on a Slurm cluster this file starts: its tools are tested sanitized elsewhere"
  local n
  n=$(simulations figure2 PRESET=tiny STUDY=out/plan)
  [ "$n" -ge 10 ]
  local t0=$SECONDS
  make -s -C "$ROOT" -j2 figure2 PRESET=tiny STUDY="$BATS_TEST_TMPDIR/local" > local.log 2>&1 || { cat local.log; false; }
  local t_local=$((SECONDS - t0))
  t0=$SECONDS
  # memory asked per node, as many users do: steps that asked for none
  # would each take all of it, one at a time
  salloc -n2 --mem=500 -J gr-srun bash -c 'echo "$SLURM_JOB_ID" > job; exec make -s -C "$0" -j2 figure2 PRESET=tiny STUDY="$1" RUN="srun -n1 -c1 --exact --mem=0"' \
    "$ROOT" "$BATS_TEST_TMPDIR/slurm" > slurm.log 2>&1 || { cat slurm.log; daemon_logs; false; }
  local t_slurm=$((SECONDS - t0)) job
  job=$(cat job)
  [ "$(wait_job "$job" 30)" = COMPLETED ]
  # every simulation, and nothing else, ran as a step of the job, and succeeded
  [ "$(steps_launched "$job")" -eq "$n" ] || { echo "$(steps_launched "$job") steps for $n simulations" >&2; grep "StepId=$job\." "$SLURM_DIR/slurmd.log" >&2; false; }
  [ "$(steps_exited "$job" 0)" -eq "$n" ]
  # two at a time: a step launched while another ran
  [ "$(grep -c 'step creation temporarily disabled' slurm.log)" -eq 0 ] || { cat slurm.log; false; }
  local overlaps
  overlaps=$(grep -E "launch task StepId=$job\.|\[$job\.[0-9]+\] task 0 .* exited" "$SLURM_DIR/slurmd.log" | awk '
    /launch task/ { if (running > 0) n++; running++ }
    /exited/ { running-- }
    END { print n + 0 }')
  [ "$overlaps" -ge 1 ]
  local tables
  tables=$(same_tables local slurm)
  echo "# srun: job $job ran $n simulations as $(steps_launched "$job") Slurm steps (each exit 0; $overlaps launched while another ran); $tables tables identical to a local run" >&3
  echo "# wall time of make -j2 figure2 PRESET=tiny: ${t_local} s locally, ${t_slurm} s through salloc and srun ($(srun --version))" >&3
}

@test "slurm-study: a batch job cut off at its time limit leaves checkpoints and no partial file; resubmitted, the chain finishes the study" {
  plain_pass_only "a study on a Slurm cluster this file starts: its tools are tested sanitized elsewhere"
  # One sweep that outlasts the first job's minute: Slurm ends a job past its
  # limit within 30 s more, so the cut falls inside the sweep. Its 30
  # frequencies get a transient long enough for 150 s of CPU time on this
  # machine (timed at a transient of 2000 cycles): well over 90 s of wall
  # time also on idle cores (the CPU times of busy ones, which the timing
  # may see, ran a fifth longer), the first frequency long before the cut.
  local count=30 plan grid transient cpu
  plan=$(make -n -B -C "$ROOT" figure7 PRESET=tiny figure7_A=0.010 OMEGA_COUNT=$count STUDY=out/plan | grep '^bin/gr-drive ')
  grid=$(echo "$plan" | sed -n 's/.*--omega \([^ ]*\) .*/\1/p')
  gr-pack -q -n 40 --seed 1 | gr-load -q -p 0.005 -o timing.h5
  /usr/bin/time -o timing.txt -f '%U %S' gr-drive -q --transient 2000 -A 0.010 --omega "$grid" timing.h5 -o timing-sweep.h5
  cpu=$(awk '{ print $1 + $2 }' timing.txt)
  transient=$(awk -v c="$cpu" 'BEGIN { print int(2050 * 150 / c - 50) }')
  local study=(-C "$ROOT" figure7 PRESET=tiny figure7_A=0.010 OMEGA_COUNT=$count DRIVE_FLAGS=--transient=$transient)
  local n
  n=$(simulations "${study[@]:2}" STUDY=out/plan)
  [ "$n" -eq 3 ]
  # the local reference, on the core the job leaves free
  make -s -j1 "${study[@]}" STUDY="$BATS_TEST_TMPDIR/local" > local.log 2>&1 3>&- &
  local reference=$!
  echo "$reference" > local.pid
  run "$ROOT/pipelines/slurm-study" --time=1 -n1 -- "${study[@]}" STUDY="$BATS_TEST_TMPDIR/slurm"
  [ "$status" -eq 0 ] || { echo "$output"; false; }
  local first
  first=$(echo "$output" | sed -n 's/^slurm-study: submitted job \([0-9]*\) .*/\1/p')
  [ -n "$first" ]
  # The same command again while the first runs, twice, held: it waits for
  # the first (afterany), the third for the second.
  run "$ROOT/pipelines/slurm-study" --chain 2 --hold --time=15 -n1 -- "${study[@]}" STUDY="$BATS_TEST_TMPDIR/slurm"
  [ "$status" -eq 0 ] || { echo "$output"; false; }
  local later
  later=($(echo "$output" | sed -n 's/^slurm-study: submitted job \([0-9]*\) .*/\1/p'))
  [ "${#later[@]}" -eq 2 ]
  scontrol show job "${later[0]}" | grep -q "Dependency=afterany:$first"
  scontrol show job "${later[1]}" | grep -q "Dependency=afterany:${later[0]}"

  [ "$(wait_job "$first" 240)" = TIMEOUT ] || { cat "slurm-study-$first.log"; false; }
  local log="slurm-study-$first.log"
  grep -q "^gr-drive: interrupted by SIGTERM: .* frequencies finished and kept in .*\.partial" "$log" || { cat "$log"; false; }
  grep -q "^slurm-study: stopped by SIGTERM after .*1 checkpoints kept" "$log" || { cat "$log"; false; }
  # the sweep's step stopped on the SIGTERM (143), no step was killed
  [ "$(steps_exited "$first" 143)" -eq 1 ]
  [ "$(steps_exited "$first" 0)" -eq $(($(steps_launched "$first") - 1)) ]
  [ "$(grep -c "\[$first\.[0-9]*\] task 0 .*[Kk]illed" "$SLURM_DIR/slurmd.log")" -eq 0 ]

  # Under its final names the cut-off study holds only complete files, the
  # same as the local run's; the sweep's finished frequencies are in its
  # checkpoint, the first rows of the local sweep's eta table.
  wait "$reference" || { cat local.log; false; }
  rm local.pid
  local f finals=0
  [ -z "$(find slurm -name '.*.gr-tmp-*')" ]
  for f in $(cd slurm && find . -type f ! -name '.*' ! -path '*/.params/*' ! -name '*.partial' ! -name '*.part'); do
    case $f in
      *.tsv) cmp <(data_of "slurm/$f") <(data_of "local/$f") ;;
      *.sweep.h5) cmp <(gr-spectrum -q "slurm/$f" | data_of /dev/stdin) <(gr-spectrum -q "local/$f" | data_of /dev/stdin) ;;
      *.h5) cmp <(gr-contacts -q "slurm/$f" | data_of /dev/stdin) <(gr-contacts -q "local/$f" | data_of /dev/stdin) ;;
      *) echo "unexpected file $f" >&2; false ;;
    esac
    finals=$((finals + 1))
  done
  [ "$finals" -ge 2 ]
  local checkpoint sweep k
  checkpoint=$(cd slurm && find . -name '*.sweep.h5.partial')
  [ "$(echo "$checkpoint" | wc -w)" -eq 1 ]
  sweep=${checkpoint%.partial}
  [ ! -e "slurm/$sweep" ]
  gr-spectrum -q --allow-incomplete "slurm/$checkpoint" > kept.tsv
  k=$(rows kept.tsv)
  [ "$k" -ge 1 ]
  [ "$k" -lt "$count" ]
  gr-spectrum -q "local/$sweep" > full.tsv
  cmp <(data_of kept.tsv) <(data_of full.tsv | head -$((k + 1)))

  scontrol release "${later[0]}" "${later[1]}"
  [ "$(wait_job "${later[0]}" 900)" = COMPLETED ] || { cat "slurm-study-${later[0]}.log"; false; }
  [ "$(wait_job "${later[1]}" 60)" = COMPLETED ] || { cat "slurm-study-${later[1]}.log"; false; }
  log="slurm-study-${later[0]}.log"
  grep -q "^slurm-study: job ${later[0]} on .*, 1 CPUs: make -j1 " "$log"
  grep -qF -- "-f $ROOT/Makefile -C $ROOT figure7" "$log"
  grep -q "^slurm-study: 1 simulations to run as job steps, 1 of them sweeps that go on from their checkpoints" "$log" || { cat "$log"; false; }
  grep -q "^slurm-study: the study is complete" "$log"
  # the resumed sweep began at the first frequency the checkpoint lacked
  local resumed
  resumed=$(sed -n 's/^gr-drive: omega \([0-9.e-]*\): .*/\1/p' "$log" | head -1)
  close_to "$resumed" "$(col full.tsv omega $((k + 1)))" 1e-4
  grep -q "^slurm-study: 0 simulations to run as job steps" "slurm-study-${later[1]}.log"
  [ "$(steps_launched "${later[1]}")" -eq 0 ]
  [ ! -e "slurm/$checkpoint" ]
  # each simulation completed once, as a step; the tables are the local run's
  local done_steps=$(($(steps_exited "$first" 0) + $(steps_exited "${later[0]}" 0)))
  [ "$done_steps" -eq "$n" ]
  local tables
  tables=$(same_tables local slurm)
  echo "# sbatch: a sweep of $count frequencies, a transient of $transient cycles each (2000 took $cpu s of CPU); job $first (--time=1) TIMEOUT after $(job_seconds "$first") s, its sweep stopped by SIGTERM (exit 143) with $k of $count frequencies in its checkpoint; $finals files under final names, each the local run's" >&3
  echo "# resubmitted: job ${later[0]} resumed the sweep at frequency $((k + 1)) and COMPLETED in $(job_seconds "${later[0]}") s; job ${later[1]} found nothing to do; $n simulations, $done_steps completed Slurm steps; $tables tables identical to a local run" >&3
}

@test "slurm-study: bad usage, or no Slurm, exits 2 with one line naming slurm-study; --help prints its manual" {
  local s="$ROOT/pipelines/slurm-study"
  fails 2 '^slurm-study: usage: slurm-study \[--chain K\]' "$s"
  fails 2 '^slurm-study: the make arguments go after --: usage:' "$s" --time=1 figure2
  fails 2 '^slurm-study: --chain: 0 is not a number of jobs' "$s" --chain 0 -- figure2
  fails 2 '^slurm-study: --chain needs a number: usage:' "$s" --chain
  fails 2 '^slurm-study: --in-allocation: not inside a Slurm allocation' env -u SLURM_JOB_ID "$s" --in-allocation figure2
  mkdir empty
  fails 2 '^slurm-study: sbatch and squeue are not on PATH' env PATH="$PWD/empty" /bin/bash "$s" -- figure2
  run "$s" --help
  [ "$status" -eq 0 ]
  [[ "${lines[0]}" == "slurm-study: a study of the Makefile"* ]]
  [[ "$output" == *"--in-allocation"* ]]
}
