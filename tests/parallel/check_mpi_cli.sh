#!/usr/bin/env bash
# check_mpi_cli.sh MODE SHARD CASE_DIR WORK_DIR: `mpirun -np N shard run` as a user runs it.
#  matches_serial  3 ranks vs the serial run of the coarse glass-rod pair: history.csv, the
#                  probe CSVs and the checkpoints' particle data identical, summary.json equal
#                  but for wall time, rate, "ranks" and "parallel" (per-rank traffic); every frame (.pvtu) equal through
#                  postprocess/shard_run.py; the checkpoints (written collectively by the 3 ranks
#                  with parallel HDF5) equal the serial ones as whole files (every dataset and
#                  attribute but the case text, which names the run directory); then the
#                  3-rank checkpoint at 1 us restarted on 2 ranks (split by cost, --balance
#                  cost) and on 1 equals the serial restart (checkpoint, history) and the
#                  uninterrupted run.
#  bad_input       a bad case on 2 ranks: exit 2, one stderr line (rank 0's), nothing written.
#  one_rank_fails  a numerical failure on one rank of 2 (data/one_rank_fails.toml): exit 3 for
#                  the job, the serial run's one-line diagnosis, status "failed", the last good
#                  frame and checkpoint; within a time limit (a hang fails the test).
#  sigterm         SIGTERM to mpirun: every rank stops at one step and writes the final frame,
#                  a checkpoint and summary.json ("interrupted"); --resume on 2 ranks completes it.
set -u
mode=$1; shard=$2; cases=$3; work=$4
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive
here=$(cd "$(dirname "$0")" && pwd)
mpi=(timeout 240 mpirun --quiet --oversubscribe)
rm -rf "$work"; mkdir -p "$work"
fail=0
no() { echo "FAIL: $*"; fail=1; }

case $mode in
matches_serial)
  sets=(--quiet --set "scene.spacing=0.5 mm" --set "scene.end_time=2 us" --set "output.interval=1 us"
        --set "output.checkpoint_interval=1 us")
  "$shard" run "$cases/glass_rod_pair.toml" --out "$work/serial" "${sets[@]}" || no "serial run"
  "${mpi[@]}" -np 3 "$shard" run "$cases/glass_rod_pair.toml" --out "$work/np3" "${sets[@]}" || no "3-rank run"
  for f in history.csv probe_axis_2mm.csv probe_surface_10mm.csv probe_axis_40mm.csv; do
    cmp "$work/serial/$f" "$work/np3/$f" || no "$f differs"
  done
  for ck in t_000001.000000us.h5 t_000002.000000us.h5; do
    h5diff "$work/serial/checkpoints/$ck" "$work/np3/checkpoints/$ck" /particles /particles || no "checkpoint $ck differs"
    # Every dataset and attribute; /case_toml names the run's own directory, so it differs.
    h5diff --exclude-path /case_toml "$work/serial/checkpoints/$ck" "$work/np3/checkpoints/$ck" || no "checkpoint $ck: the files differ"
  done
  /usr/bin/python3 - "$work/serial/summary.json" "$work/np3/summary.json" <<'PY' || no "summary.json differs"
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for d in (a, b):  # what may differ: wall time, rate, the rank count and per-rank traffic
    for k in ("wall_seconds", "particle_steps_per_second", "ranks", "parallel"):
        d.pop(k, None)
assert a == b, [k for k in a if a.get(k) != b.get(k)]
PY
  grep -q '"ranks": 3' "$work/np3/summary.json" || no "summary.json does not say 3 ranks"
  [ "$(grep -c '"halo_bytes_per_step"' "$work/np3/summary.json")" -eq 3 ] || no "summary.json lacks the per-rank traffic"
  [ "$(grep -c '"cost": [1-9]' "$work/np3/summary.json")" -eq 3 ] || no "summary.json lacks the per-rank cost"
  ls "$work/np3/particles/frame_00002_p0002.vtu" > /dev/null || no "no piece of rank 2"
  xvfb-run -a pvpython "$here/compare_frames.py" "$work/serial" "$work/np3" || no "frames differ"
  # Restart: the 3-rank checkpoint at 1 us on 2 ranks, and the serial checkpoint serially.
  cp -r "$work/np3" "$work/np3to2"; cp -r "$work/serial" "$work/serial_re"
  # (Split by cost, --balance cost: the parts change, the results must not.)
  "${mpi[@]}" -np 2 "$shard" run "$cases/glass_rod_pair.toml" --out "$work/np3to2" "${sets[@]}" --balance cost \
      --restart "$work/np3to2/checkpoints/t_000001.000000us.h5" || no "2-rank restart"
  "$shard" run "$cases/glass_rod_pair.toml" --out "$work/serial_re" "${sets[@]}" \
      --restart "$work/serial_re/checkpoints/t_000001.000000us.h5" || no "serial restart"
  h5diff "$work/serial_re/checkpoints/t_000002.000000us.h5" "$work/np3to2/checkpoints/t_000002.000000us.h5" \
      /particles /particles || no "3 -> 2 rank restart differs from the serial restart"
  h5diff "$work/serial/checkpoints/t_000002.000000us.h5" "$work/np3to2/checkpoints/t_000002.000000us.h5" \
      /particles /particles || no "3 -> 2 rank restart differs from the uninterrupted run"
  cmp "$work/serial_re/history.csv" "$work/np3to2/history.csv" || no "restarted history.csv differs"
  # The 3-rank checkpoint restarted on one process (no mpirun).
  cp -r "$work/np3" "$work/np3to1"
  "$shard" run "$cases/glass_rod_pair.toml" --out "$work/np3to1" "${sets[@]}" \
      --restart "$work/np3to1/checkpoints/t_000001.000000us.h5" || no "serial restart of the 3-rank checkpoint"
  h5diff "$work/serial/checkpoints/t_000002.000000us.h5" "$work/np3to1/checkpoints/t_000002.000000us.h5" \
      /particles /particles || no "3 -> 1 rank restart differs from the uninterrupted run"
  cmp "$work/serial_re/history.csv" "$work/np3to1/history.csv" || no "3 -> 1 rank restarted history.csv differs"
  ;;
bad_input)
  err=$("${mpi[@]}" -np 2 "$shard" run "$cases/../tests/cli/data/bad_wrong_dimension.toml" --out "$work/bad" 2>&1 >/dev/null)
  rc=$?
  echo "stderr: $err"
  [ $rc -eq 2 ] || no "exit status $rc, expected 2"
  [ "$(printf '%s\n' "$err" | grep -c '')" -eq 1 ] || no "expected one stderr line, got: $err"
  printf '%s\n' "$err" | grep -q '^shard: .*bad_wrong_dimension.toml' || no "the line does not name the file"
  [ -e "$work/bad" ] && no "the run directory was created"
  ;;
one_rank_fails)
  case_file="$here/data/one_rank_fails.toml"
  serial_err=$("$shard" run "$case_file" --out "$work/serial" --quiet 2>&1 >/dev/null)
  err=$("${mpi[@]}" -np 2 "$shard" run "$case_file" --out "$work/np2" --quiet 2>&1 >/dev/null)
  rc=$?
  echo "stderr: $err"
  [ $rc -eq 3 ] || no "exit status $rc, expected 3 (124: the job hung)"
  [ "$err" = "$serial_err" ] || no "diagnosis differs from the serial run's: $serial_err"
  [ "$(printf '%s\n' "$err" | grep -c '')" -eq 1 ] || no "expected one stderr line"
  grep -q '"status": "failed"' "$work/np2/summary.json" 2>/dev/null || no "summary status"
  ls "$work"/np2/checkpoints/t_*.h5 >/dev/null 2>&1 || no "no failure checkpoint"
  last=$(grep -o 'file="[^"]*"' "$work/np2/particles.pvd" | tail -1 | cut -d'"' -f2)
  [ -n "$last" ] && [ -s "$work/np2/$last" ] || no "no final frame"
  ;;
sigterm)
  # Long enough never to finish on its own (a quiet machine takes ~1 s per simulated us).
  case_file="$cases/../tests/cli/data/good.toml"
  "${mpi[@]}" -np 2 "$shard" run "$case_file" --out "$work/run" --quiet --set "scene.end_time=100 us" \
      --set "output.interval=0.5 us" 2>/dev/null &
  pid=$!
  # Wait for the first frames, then stop the job.
  while kill -0 "$pid" 2>/dev/null && [ "$(grep -c '<DataSet' "$work/run/particles.pvd" 2>/dev/null || echo 0)" -lt 2 ]; do
    sleep 0.05
  done
  # SIGTERM to the ranks themselves, as a batch system's signal to a job's processes does.
  # (Sent to mpirun, Open MPI forwards it and SIGKILLs the ranks 1 s later
  # (odls_base_sigkill_timeout), which on a loaded machine can come before the checkpoint.)
  # ($pid is timeout's; the ranks are the children of its mpirun.)
  launcher=$(pgrep -P "$pid" -x mpirun || echo "$pid")
  pkill -TERM -P "$launcher" -x shard || kill -TERM "$pid"
  wait "$pid"
  grep -q '"status": "interrupted"' "$work/run/summary.json" 2>/dev/null || no "summary status is not interrupted"
  ls "$work"/run/checkpoints/t_*.h5 >/dev/null 2>&1 || no "no checkpoint at the interruption"
  # Resume on 2 ranks to a little past the interruption; it must complete.
  t_end=$(/usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['final_time'] + 2e-7)" "$work/run/summary.json")
  "${mpi[@]}" -np 2 "$shard" run --resume "$work/run" --quiet --set "scene.end_time=$t_end" 2>/dev/null || no "resumed run"
  grep -q '"status": "completed"' "$work/run/summary.json" 2>/dev/null || no "resumed run did not complete"
  ;;
*) no "unknown mode $mode" ;;
esac
[ $fail -eq 0 ] && echo "ok: $mode"
exit $fail
