#!/usr/bin/env bash
# texgraph-slurm on a real, single-node Slurm cluster started here (local_cluster.sh): a graph split into 4
# shards whose shard 2 is killed by scancel on its first attempt and retried (the others are not rerun), the
# same graph and settings as rows of a JSON manifest with 1, 2 and 7 shards (so N = 1, 2, 4 and 7 of one run
# all go through Slurm) beside a row that fails, and a 3-row CSV manifest of three assets with 1, 2 and 7
# shards. Every output must equal, byte for byte (cmp), a single-machine graphrun of the same row. Exit 77
# (skipped) only when the Slurm or munge binaries are absent.
set -euo pipefail
graphrun=$(realpath "$1")
slurm_tool=$(realpath "$2")
here=$(dirname "$(realpath "$0")")
work=$(mktemp -d /tmp/texgraph-slurm-test.XXXXXX)
cluster=$work/cluster
cleanup() {
  "$here/local_cluster.sh" stop "$cluster" || true
  rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*" >&2
  for f in "$cluster"/log/*.log; do tail -n 20 "$f" >&2; done 2> /dev/null || true
  exit 1
}
export XDG_CACHE_HOME=$work/xdg

set +e
env_line=$("$here/local_cluster.sh" start "$cluster")
rc=$?
set -e
[ "$rc" = 77 ] && exit 77
[ "$rc" = 0 ] || fail "the local cluster did not start"
eval "$env_line"
export PATH=$PATH:/usr/sbin
echo "cluster up: $(sinfo -h -o '%P %D %t %c')"

small=(--set 'resolution=[96,80]' --set 'frames=[1,90]')
compare() {  # compare REFERENCE_DIR DIR WHAT
  local files
  files=$(cd "$1" && ls)
  [ -n "$files" ] || fail "$3: the reference wrote nothing"
  for f in $files; do cmp "$1/$f" "$2/$f" || fail "$3: $f differs from the single-machine run"; done
  [ "$(cd "$2" && ls)" = "$files" ] || fail "$3: other files than the single-machine run: $(ls "$2")"
  echo "ok: $3: $(echo $files | wc -w) files byte-identical to the single-machine run"
}

# 1. Four shards; the first attempt of shard 2 hangs until it is cancelled.
cat > "$work/graphrun-hangs-once" << WRAP
#!/usr/bin/env bash
for a in "\$@"; do
  if [ "\$a" = 2/4 ] && [ ! -e "$work/killed-once" ]; then touch "$work/killed-once"; sleep 300; fi
done
exec "$graphrun" "\$@"
WRAP
chmod +x "$work/graphrun-hangs-once"
"$graphrun" scratch_default.json "${small[@]}" -q --no-cache --out "$work/ref/graph"
"$slurm_tool" graph scratch_default.json --shards 4 "${small[@]}" --out "$work/graph" --cache "$work/cache" \
  --graphrun "$work/graphrun-hangs-once" --cpus-per-task 1 --time 00:05:00 --wait --retries 1 --poll 0.3 \
  > "$work/graph.log" 2>&1 &
tool_pid=$!
for _ in $(seq 300); do [ -e "$work/killed-once" ] && break; sleep 0.2; done
[ -e "$work/killed-once" ] || fail "shard 2 never started: $(cat "$work/graph.log")"
array=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))[0]["array"])' "$work/graph/_slurm/jobs.json")
scancel "${array}_2"
echo "cancelled array task ${array}_2 while it ran"
wait "$tool_pid" || fail "texgraph-slurm graph did not succeed after the retry: $(cat "$work/graph.log")"
grep -q "retry 1 of 1: tasks 2" "$work/graph.log" || fail "no retry of task 2 alone: $(cat "$work/graph.log")"
for k in 0 1 2 3; do
  want=1
  [ "$k" = 2 ] && want=2
  got=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["attempts"])' "$work/graph/_slurm/status/task-$k.json")
  [ "$got" = "$want" ] || fail "task $k ran $got time(s), expected $want (succeeded tasks are not rerun)"
done
compare "$work/ref/graph" "$work/graph/scratch_default" "4 shards through Slurm, shard 2 killed and retried"

# 2. The same run in 1, 2 and 7 shards (rows of a JSON manifest), each against the same single-machine run,
# beside a row whose two shards fail (a part the scene does not have): it holds back no other row's merge.
cat > "$work/same.json" << 'JSON'
{ "overrides": { "resolution": [96, 80], "frames": [1, 90] },
  "rows": [ { "name": "same_n1", "shards": 1 }, { "name": "same_n2", "shards": 2 },
            { "name": "broken", "shards": 2, "scratcher": "no_such_part" },
            { "name": "same_n7", "shards": 7 } ] }
JSON
set +e
"$slurm_tool" batch "$work/same.json" --out "$work/same" --no-cache --graphrun "$graphrun" --cpus-per-task 1 \
  --wait --retries 0 --poll 0.3 > "$work/same.log" 2>&1
rc=$?
set -e
[ "$rc" = 1 ] || fail "the JSON manifest with a broken row: exit $rc, expected 1: $(cat "$work/same.log")"
python3 - "$work/same/_slurm/summary.json" << 'PY' || fail "summary: $(cat "$work/same/_slurm/summary.json")"
import json, sys
s = json.load(open(sys.argv[1]))
assert (s["ok"], s["failed"], s["incomplete"]) == (3, 1, 0), s
assert [(r["name"], r["status"], len(r["tasks"])) for r in s["rows"]] == [
    ("same_n1", "ok", 1), ("same_n2", "ok", 2), ("broken", "failed", 2), ("same_n7", "ok", 7)], s
PY
for n in 1 2 7; do
  compare "$work/ref/graph" "$work/same/same_n$n" "the 4-shard job's run in $n shard(s) through Slurm"
done

# 3. A CSV manifest of three assets with 1, 2 and 7 shards.
cat > "$work/rows.csv" << 'CSV'
name,scene,scratcher,scratchee,shards,overrides
pendulum_n1,builtin:pendulum,arm,plate,1,"threshold=1.4;resolution=[96,80];frames=[1,90]"
pendulum_n2,builtin:pendulum,arm,plate,2,"padding=0.3;resolution=[96,80];frames=[1,90]"
robot_n7,builtin:robot,arm,body,7,"threshold=0.5;resolution=[96,80];frames=[1,90]"
CSV
ref_row() {
  local name=$1
  shift
  "$graphrun" scratch_default.json "$@" -q --no-cache --out "$work/ref/$name"
}
ref_row pendulum_n1 --set scene=builtin:pendulum --set scratcher=arm --set scratchee=plate --set threshold=1.4 "${small[@]}"
ref_row pendulum_n2 --set scene=builtin:pendulum --set scratcher=arm --set scratchee=plate --set padding=0.3 "${small[@]}"
ref_row robot_n7 --set scene=builtin:robot --set scratcher=arm --set scratchee=body --set threshold=0.5 "${small[@]}"
"$slurm_tool" batch "$work/rows.csv" --out "$work/batch" --cache "$work/cache" --graphrun "$graphrun" \
  --cpus-per-task 1 --wait --poll 0.3 > "$work/batch.log" 2>&1 || fail "the batch failed: $(cat "$work/batch.log")"
for row in pendulum_n1 pendulum_n2 robot_n7; do
  compare "$work/ref/$row" "$work/batch/$row" "manifest row $row through Slurm"
done
python3 - "$work/batch/_slurm/summary.json" << 'PY' || fail "summary: $(cat "$work/batch/_slurm/summary.json")"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["ok"] == 3 and s["failed"] == 0, s
assert [len(r["tasks"]) for r in s["rows"]] == [1, 2, 7], s
PY
"$slurm_tool" status "$work/batch/_slurm" | tail -1
echo "ok: texgraph-slurm on a local Slurm cluster"
