#!/usr/bin/env bash
# Runs the image chain with texgraph (bench_image --chain) and the same chain with oiiotool in the same
# run, and prints per-step times, ratios texgraph/oiiotool, totals and peak memory.
#
#   tools/bench/image_vs_oiiotool.sh [SIZE...]        default sizes: 4096 8192
#   env: BUILD=build dir with bin/bench_image (default: build)   WORK=scratch dir (default: a temp dir)
#        THREADS=2   PNG_LEVEL=1 (oiiotool gets texgraph's default PNG level, so -o compares like for like)
#        R64=auto    also time oiiotool's radius-64 separable box blur (auto: only at 4096 and below)
#
# The chain (thesis 3.3-3.4): read the base texture, blur the histogram (separable box, radius 8),
# normalize by the max, colour with the thesis ramp (red = t, green = 1 - t, transparent where empty),
# composite it over the base, desaturate (Rec. 709) and contrast, write the composite and the height
# map as 8-bit PNG. oiiotool starts from counts.exr (the histogram texgraph computed); texgraph also
# times the steps oiiotool has no equivalent for (histogram of 10M contacts, radius-64 blur, normal
# map, dilation), which count in its full total but not in the like-for-like total.
set -euo pipefail
BUILD=${BUILD:-build}
BENCH="$BUILD/bin/bench_image"
THREADS=${THREADS:-2}
PNG_LEVEL=${PNG_LEVEL:-1}
R64=${R64:-auto}
SIZES=("$@")
[ ${#SIZES[@]} -eq 0 ] && SIZES=(4096 8192)
command -v oiiotool > /dev/null || { echo "oiiotool not found (apt install openimageio-tools)" >&2; exit 1; }
[ -x "$BENCH" ] || { echo "$BENCH not found: build the bench_image target (BUILD=path/to/build)" >&2; exit 1; }
WORK=${WORK:-$(mktemp -d /tmp/texgraph_image_bench.XXXXXX)}
mkdir -p "$WORK"
echo "work folder: $WORK   threads: $THREADS   $(nproc) cores   load: $(cut -d' ' -f1-3 /proc/loadavg)"

# oiiotool --runstats lines "   -op   :  1.23" -> "op seconds"
parse_oiio() { awk '/runtime statistics/{on=1} on && /:/ && $1 ~ /^-|^chappend|^chnames|^unaccounted/ {
  n=$0; sub(/:[ \t]*[0-9.]+[ \t]*$/, "", n); gsub(/^[ \t]+|[ \t]+$/, "", n); v=$NF; print n, v }
  /Total time:/ { t=0; for (i=3; i<=NF; i++) { v=$i; u=substr(v, length(v)); sub(/[hms]$/, "", v);
                   t += v * (u=="h" ? 3600 : u=="m" ? 60 : 1) } print "TOTAL", t }
  /Peak memory:/ { print "PEAK", $3, $4 }' "$1"; }

for N in "${SIZES[@]}"; do
  D="$WORK/$N"
  mkdir -p "$D"
  echo
  echo "== ${N}x${N} =="
  "$BENCH" --prepare "$N" "$D" --threads "$THREADS"
  "$BENCH" --chain "$N" "$D" --threads "$THREADS" > "$D/texgraph.txt"
  # contrast 1.5 around 0.5 as oiiotool's linear remap: black = 0.5 - 0.5/1.5, white = black + 1/1.5
  oiiotool --threads "$THREADS" --runstats \
    "$D/base.png" --ch R,G,B,A=1.0 \
    "$D/counts.exr" --kernel box 17x1 --convolve --kernel box 1x17 --convolve \
    --dup --divc "{TOP.MAXCOLOR}" --colormap "0,1,0,1,0,0" \
    --swap --mulc 1e30 --clamp:min=0:max=1 --chappend --chnames R,G,B,A --premult \
    --swap --over \
    -d uint8 --attrib png:compressionLevel "$PNG_LEVEL" -o "$D/oiio_overlay.png" \
    --chsum:weight=0.2126,0.7152,0.0722,0 --contrast:black=0.1666667:white=0.8333333:clamp=1 \
    -o "$D/oiio_height.png" > "$D/oiiotool.txt" 2>&1
  parse_oiio "$D/oiiotool.txt" > "$D/oiio_ops.txt"
  R64_S=""
  if [ "$R64" = 1 ] || { [ "$R64" = auto ] && [ "$N" -le 4096 ]; }; then
    oiiotool --threads "$THREADS" --runstats "$D/counts.exr" --kernel box 129x1 --convolve --kernel box 1x129 --convolve \
      > "$D/oiiotool_r64.txt" 2>&1
    R64_S=$(parse_oiio "$D/oiiotool_r64.txt" | awk '$1=="-convolve"{print $2}')
  fi
  awk -v r64="$R64_S" '
    FNR==1 { file++ }
    file==1 && $1=="step" { tg[$2]=$3; order[++n]=$2 }
    file==1 && $1=="peak_rss_mib" { tgpeak=$2 }
    file==2 {
      op=$1; v=$2
      if (op=="TOTAL") { ototal=v; next }
      if (op=="PEAK") { opeak=$2 " " $3; next }
      g="other"
      # -i only opens files (ImageCache is lazy); --ch is the first op that touches the base texture pixels, so
      # its time is the decode (plus adding alpha): both count as read.
      if (op=="-i" || op=="--ch") g="read"
      else if (op=="-convolve" || op=="-kernel") g="blur_r8"
      else if (op=="-divc") g="normalize"
      else if (op=="-colormap" || op=="-mulc" || op ~ /^--clamp/ || op=="chappend" || op=="chnames" || op=="-premult") g="colormap"
      else if (op=="-over") g="over"
      else if (op=="-chsum" || op ~ /^-contrast/) g="desaturate_contrast"
      else if (op=="-o" || op=="-attrib") g="png_write"
      oi[g]+=v
    }
    END {
      if (r64 != "") oi["blur_r64"]=r64
      printf "%-22s %12s %12s %10s\n", "step", "texgraph_s", "oiiotool_s", "ratio"
      for (i=1; i<=n; i++) {
        s=order[i]
        if (s in oi) { printf "%-22s %12.3f %12.3f %10.3f\n", s, tg[s], oi[s], (oi[s] > 0 ? tg[s]/oi[s] : 0); like+=tg[s]; if (s!="blur_r64") olike+=oi[s] }
        else printf "%-22s %12.3f %12s %10s\n", s, tg[s], "-", "-"
        total+=tg[s]
        if (s!="read" && s!="png_write") comp+=tg[s]
        if (s!="read" && s!="png_write" && (s in oi) && s!="blur_r64") { lcomp+=tg[s]; locomp+=oi[s] }
      }
      if ("other" in oi) printf "%-22s %12s %12.3f %10s\n", "(oiiotool other)", "-", oi["other"], "-"
      like_tg = like - (("blur_r64" in oi) ? tg["blur_r64"] : 0)
      printf "%-22s %12.3f %12.3f %10.3f\n", "like-for-like total", like_tg, ototal, like_tg/ototal
      printf "%-22s %12.3f %12.3f %10.3f\n", "like-for-like compute", lcomp, locomp, (locomp > 0 ? lcomp/locomp : 0)
      printf "%-22s %12.3f\n", "texgraph compute, all", comp
      printf "%-22s %12.3f\n", "texgraph total, all", total
      printf "%-22s %12s %12s\n", "peak memory", tgpeak " MiB", opeak
    }' "$D/texgraph.txt" "$D/oiio_ops.txt"
done
