#!/bin/bash
# Under an address-space limit (prlimit --as) that the memory budget does not know about, a texel bake
# whose allocations the system refuses ends with exit 3 and one line naming the node, never with
# std::bad_alloc, and writes nothing. Usage: address_limit_test.sh GRAPHRUN REPO_ROOT
set -u
graphrun=$1 root=$2
command -v prlimit >/dev/null || { echo "SKIP: prlimit (util-linux) is absent"; exit 77; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# 8192 x 8192 texels: the texel list alone is 1.75 GiB, past the 1.5 GiB of address space allowed, and
# below the default budget (a fraction of physical memory) on machines with 4 GiB or more.
prlimit --as=$((1536 * 1024 * 1024)) "$graphrun" "$root/graphs/scratch_texels.json" --no-cache -q \
  --threads 2 --set 'resolution=[8192,8192]' --out "$tmp/out" >"$tmp/log" 2>&1
code=$?
cat "$tmp/log"
fail=0
[ "$code" -eq 3 ] || { echo "FAIL: exit code $code, want 3"; fail=1; }
grep -q "bad_alloc" "$tmp/log" && { echo "FAIL: std::bad_alloc reached the user"; fail=1; }
[ "$(grep -c 'error:' "$tmp/log")" -eq 1 ] || { echo "FAIL: want exactly one error line"; fail=1; }
grep -q "node '" "$tmp/log" || { echo "FAIL: the error names no node"; fail=1; }
if [ -d "$tmp/out" ] && [ -n "$(find "$tmp/out" -type f)" ]; then
  echo "FAIL: files written: $(find "$tmp/out" -type f)"
  fail=1
fi
[ "$fail" -eq 0 ] && echo "PASS"
exit "$fail"
