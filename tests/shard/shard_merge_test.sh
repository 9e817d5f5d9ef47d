#!/usr/bin/env bash
# graphrun --shard K/N then --merge-shards gives the bytes of one unsplit run: for N = 1, 2, 4, 7 on the
# texel-mode graph and N = 3, 4 on the default graph (slurm_cluster_test.sh runs it with N = 1, 2, 4, 7
# through Slurm); every output file compared with cmp, an independent program;
# a merge refuses, exit 2 and one line naming the file, a missing, truncated, corrupt or foreign shard; a
# graph whose contacts feed something other than a histogram is refused.
set -euo pipefail
graphrun=$(realpath "$1")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_CACHE_HOME=$work/xdg
fail() { echo "FAIL: $*" >&2; exit 1; }

check_graph() {
  local graph=$1 splits=$2
  shift 2
  local sets=("$@")
  local single=$work/$graph/single
  "$graphrun" "$graph" "${sets[@]}" -q --no-cache --out "$single"
  local files
  files=$(cd "$single" && ls)
  [ -n "$files" ] || fail "$graph: the single run wrote nothing"
  for n in $splits; do
    local shards=$work/$graph/shards$n merged=$work/$graph/merged$n
    for ((k = 0; k < n; k++)); do
      "$graphrun" "$graph" "${sets[@]}" -q --no-cache --shard "$k/$n" --out "$shards"
    done
    "$graphrun" "$graph" "${sets[@]}" -q --no-cache --merge-shards "$shards" --out "$merged"
    for f in $files; do
      cmp "$single/$f" "$merged/$f" || fail "$graph: $f of $n shards differs from the single run"
    done
    [ "$(cd "$merged" && ls)" = "$files" ] || fail "$graph: $n shards wrote other files than the single run"
    echo "ok: $graph, $n shard(s): $(echo $files | wc -w) files byte-identical"
  done
  # The shards split the contacts between them: no shard of 4 holds them all (else this proves little).
  local sums
  sums=$(for ((k = 0; k < 4; k++)); do md5sum < "$work/$graph/shards4/shard-$k-of-4.hist.sums"; done | sort -u | wc -l)
  [ "$sums" = 4 ] || fail "$graph: the 4 shards' sums are not all different"
}

check_graph scratch_default.json "3 4" --set 'resolution=[96,80]' --set 'frames=[1,90]'
check_graph scratch_texels.json "1 2 4 7" --set 'resolution=[64,64]'

# Refusals: exit 2, one line, naming the file at fault.
expect_refusal() {
  local what=$1 pattern=$2
  shift 2
  set +e
  "$graphrun" scratch_default.json --set 'resolution=[96,80]' --set 'frames=[1,90]' -q --no-cache "$@" \
    > "$work/out.txt" 2> "$work/err.txt"
  local rc=$?
  set -e
  [ "$rc" = 2 ] || fail "$what: exit $rc, expected 2: $(cat "$work/err.txt")"
  [ "$(wc -l < "$work/err.txt")" = 1 ] || fail "$what: not one line: $(cat "$work/err.txt")"
  grep -q -- "$pattern" "$work/err.txt" || fail "$what: no '$pattern' in: $(cat "$work/err.txt")"
  echo "ok: refused $what: $(cat "$work/err.txt")"
}
bad=$work/bad
cp -r "$work/scratch_default.json/shards4" "$bad"
expect_refusal "a foreign --set" "shard-0-of-4.json: computed from other inputs" \
  --set threshold=1.4 --merge-shards "$bad" --out "$work/x"
rm "$bad/shard-2-of-4.json"
expect_refusal "a missing shard" "shard-2-of-4.json: shard 2 of 4 is missing" --merge-shards "$bad" --out "$work/x"
cp "$work/scratch_default.json/shards4/shard-2-of-4.json" "$bad/"
head -c 1000 "$work/scratch_default.json/shards4/shard-3-of-4.hist.sums" > "$bad/shard-3-of-4.hist.sums"
expect_refusal "a truncated shard" "shard-3-of-4.hist.sums: truncated" --merge-shards "$bad" --out "$work/x"
cp "$work/scratch_default.json/shards4/shard-3-of-4.hist.sums" "$bad/"
printf 'X' | dd of="$bad/shard-1-of-4.hist.sums" bs=1 seek=100 conv=notrunc status=none
expect_refusal "a corrupt shard" "shard-1-of-4.hist.sums: corrupt" --merge-shards "$bad" --out "$work/x"
echo '{"texgraph_shard": 1, "shard": 0' > "$bad/shard-0-of-4.json"
expect_refusal "a corrupt manifest" "shard-0-of-4.json: corrupt shard manifest" --merge-shards "$bad" --out "$work/x"
[ ! -e "$work/x" ] || [ -z "$(ls "$work/x")" ] || fail "a refused merge wrote outputs"
expect_refusal "an empty folder" "no shard manifests" --merge-shards "$work" --out "$work/x"
expect_refusal "a bad --shard" "--shard 4/4" --shard 4/4 --out "$work/x"
expect_refusal "several texture sets" "makes 2 texture sets" --set scene=builtin:robot \
  --set 'scratchee=["body","upper_arm"]' --set threshold=0.4 --shard 0/2 --out "$work/sets"
[ ! -e "$work/sets" ] || fail "a refused shard run of several texture sets wrote a folder"
set +e
"$graphrun" wear_mesh.json -q --no-cache --shard 0/2 --out "$work/wear" 2> "$work/err.txt"
rc=$?
set -e
[ "$rc" = 2 ] && grep -q "cannot be merged from shards" "$work/err.txt" || fail "wear_mesh.json: exit $rc: $(cat "$work/err.txt")"
[ ! -e "$work/wear" ] || fail "a refused shard run wrote a folder"
echo "ok: refused wear_mesh.json: $(cat "$work/err.txt")"
