#!/usr/bin/env bash
# Makes the pictures of docs/mesh-ik.md: a drag made with `marionette meshik` on Model1's
# mesh, with no skeleton in the solve, drawn by `marionette render`. Not a test: run it by
# hand after mesh IK changes, and look at every picture before committing it.
#   tests/meshik/meshik_pictures.sh build/bin/marionette docs/images [COURSE_DIR]
#
# The examples are Model1 skinned in four poses (the skeleton makes them, and is then set
# aside). The results are OBJ files; render draws them as Model1's rest mesh
# (--mesh RESULT.obj at the rest pose), so what is seen is exactly the solved vertices.
# Handles are marked on the pictures by projecting them with the same orbit camera as
# render (--camera, --target, 45 degree field of view).
set -euo pipefail
M=$(realpath "$1")
OUT=$(realpath "$2")
C=$(realpath "${3:-$(dirname "$0")/../../data/course}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"

W=420 H=480 CAMERA=20,8,1.75 TARGET=0.5,0.53,0.5
# pose FILE [JOINT RX RY RZ]...: a pose file for Model1's 18 joints
pose() {
  local f=$1; shift
  awk -v spec="$*" 'BEGIN { n = split(spec, a, " "); for (i = 1; i <= n; i += 4) j[a[i]] = a[i+1] " " a[i+2] " " a[i+3]
                            for (k = 0; k < 18; k++) print (k in j ? j[k] : "0 0 0") }' >"$f"
}
pose rest.pose
pose armsup.pose 13 0 0 -1.2 16 0 0 1.2
pose legs.pose 5 -0.8 0 0 6 0.9 0 0 9 0.5 0 0
pose reach.pose 13 0 0 -0.3 14 0 -1.2 0 16 0 -0.9 0.3 17 0 1.2 0
for p in rest armsup legs reach; do "$M" pose "$C/Model1" --pose $p.pose -o $p.obj; done
grep '^v ' rest.obj >rest.v

# The handles: the top of the head, the right hand, both feet (the vertices farthest along
# a few directions); the hand is dragged up and in, the others stay.
awk 'BEGIN { split("0 1 0|1 0.2 0|0.3 -1 0.2|-0.3 -1 0.2", D, "|") }
  { for (k = 1; k <= 4; k++) { split(D[k], d, " "); s = $2 * d[1] + $3 * d[2] + $4 * d[3]
      if (!(k in best) || s > best[k]) { best[k] = s; v[k] = NR - 1; p[k] = $2 " " $3 " " $4 } } }
  END { print "# head, right hand (dragged), feet"
        for (k = 1; k <= 4; k++) { split(p[k], q, " "); if (k == 2) { q[1] -= 0.14; q[2] += 0.32 } print v[k], q[1], q[2], q[3] } }' \
  rest.v >drag.txt
# The frozen region of the last picture: the character's left arm and shoulder.
awk '$2 < 0.4 && $3 > 0.45 { print NR - 1 }' rest.v >freeze.txt

examples=(rest.obj armsup.obj legs.obj reach.obj)
"$M" meshik --rest rest.obj --examples rest.obj --handles drag.txt -o one.obj
"$M" meshik --rest rest.obj --examples "${examples[@]}" --handles drag.txt --json -o four.obj >four.json
"$M" meshik --rest rest.obj --examples "${examples[@]}" --handles drag.txt --freeze freeze.txt -o frozen.obj
cat four.json

draw() {  # OBJ PNG: the mesh as Model1's rest mesh
  "$M" render --skel "$C/Model1.skel" --mesh "$1" --weights "$C/Model1.attach" -o "$2" --size ${W}x$H \
    --camera $CAMERA --target $TARGET
}
# marks PNG COLOR RADIUS X Y Z...: circles at the projections of the points
marks() {
  local png=$1 color=$2 radius=$3; shift 3
  local circles
  circles=$(echo "$@" | awk -v W=$W -v H=$H -v cam=$CAMERA -v target=$TARGET -v r="$radius" '{
    split(cam, c, ","); split(target, t, ","); pi = 3.14159265358979
    yaw = c[1] * pi / 180; pitch = c[2] * pi / 180; dist = c[3]; f = 1 / (sin(pi / 8) / cos(pi / 8))
    for (i = 1; i + 2 <= NF; i += 3) {
      dx = $i - t[1]; dy = $(i + 1) - t[2]; dz = $(i + 2) - t[3]
      x1 = cos(yaw) * dx - sin(yaw) * dz; z1 = sin(yaw) * dx + cos(yaw) * dz
      y2 = cos(pitch) * dy - sin(pitch) * z1; z2 = sin(pitch) * dy + cos(pitch) * z1 - dist
      px = (f * H / W * x1 / -z2 + 1) / 2 * W; py = (1 - f * y2 / -z2) / 2 * H
      printf "circle %.1f,%.1f %.1f,%.1f ", px, py, px + r, py }
  }')
  convert "$png" -fill none -stroke "$color" -strokewidth 3 -draw "$circles" "$png"
}
caption() { convert "$1" -gravity north -fill white -font DejaVu-Sans -pointsize 17 -annotate +0+10 "$2" "$1"; }
vertex() { sed -n "$(($1 + 1))p" "$2" | awk '{ print $2, $3, $4 }'; }

# The drag: before, then after with the rest alone as example, with four, with four and a frozen region.
draw rest.obj before.png
fixed=$(awk '!/^#/ && NR != 3 { print $2, $3, $4 }' drag.txt | tr '\n' ' ')
hand=$(awk '!/^#/ { n++ } n == 2 && !/^#/ { print $1; exit }' drag.txt)
target=$(awk '!/^#/ { n++ } n == 2 && !/^#/ { print $2, $3, $4; exit }' drag.txt)
marks before.png '#3cb371' 7 $fixed
marks before.png '#e0503c' 7 $(vertex "$hand" rest.v)
marks before.png '#e0503c' 11 $target
caption before.png "before: 4 handles (red: dragged)"
draw one.obj one.png
caption one.png "the rest as the only example"
draw four.obj four.png
caption four.png "mesh IK, 4 examples"
draw frozen.obj frozen.png
marks frozen.png '#4a90d9' 5 $(awk 'NR % 150 == 1' freeze.txt | while read -r v; do vertex "$v" rest.v; done | tr '\n' ' ')
caption frozen.png "4 examples, left arm frozen (blue)"
for png in one four frozen; do marks $png.png '#3cb371' 7 $fixed; marks $png.png '#e0503c' 11 $target; done
convert before.png one.png four.png frozen.png +append "$OUT/meshik-drag.png"

# The examples, as the skeleton posed them.
for p in armsup legs reach; do draw $p.obj ex-$p.png; done
caption ex-armsup.png "example: arms up"; caption ex-legs.png "example: legs"; caption ex-reach.png "example: elbows bent"
draw rest.obj ex-rest.png
caption ex-rest.png "example: the rest"
convert ex-rest.png ex-armsup.png ex-legs.png ex-reach.png +append "$OUT/meshik-examples.png"
echo "wrote $OUT/meshik-drag.png $OUT/meshik-examples.png"
