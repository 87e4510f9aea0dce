#!/usr/bin/env bash
# Animation on the command line, end to end: --anim/--clip/--time/--loop for joints, pose and
# render; BVH motion and its stick figure; retarget; videos (frame count and size through
# ffprobe); errors with file:line and nothing half-written.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
needs_course_data
D=${ANIM_DATA:?ANIM_DATA must name tests/anim/data}
unset DISPLAY WAYLAND_DISPLAY

# A clip for Model1: joint 3 turns about z, joint 16 holds until 0.5 (the issue's example, on Model1).
cat >"$tmp/wave.keys" <<'KEYS'
# wave
key 0
0 0 0
key 0.5 linear
0 0 0
0 0 0.8
key 1.25
0 0 0
0 0 -0.4
KEYS
printf '0 0 0\n0 0 0.8\n' >"$tmp/at05.pose"
printf '0 0 0\n0 0 -0.4\n' >"$tmp/at125.pose"

# Keys are met exactly: at a key time the clip's pose is the pose file of that key's lines.
"$M" joints "$C/Model1" --anim "$tmp/wave.keys" --time 0.5 >"$tmp/j05" && ok || bad "joints --anim"
"$M" joints "$C/Model1" --pose "$tmp/at05.pose" >"$tmp/p05"
cmp -s "$tmp/j05" "$tmp/p05" && ok || bad "key 0.5 is not the pose of its lines"
"$M" joints "$C/Model1" --anim "$tmp/wave.keys" --time 1.25 >"$tmp/j125"
"$M" joints "$C/Model1" --pose "$tmp/at125.pose" >"$tmp/p125"
cmp -s "$tmp/j125" "$tmp/p125" && ok || bad "key 1.25 is not the pose of its lines"
# Joint 1 holds 0.8 until 0.5: the same pose at 0.2 as at 0.5.
"$M" joints "$C/Model1" --anim "$tmp/wave.keys" --time 0.2 >"$tmp/j02"
cmp -s "$tmp/j02" "$tmp/j05" && ok || bad "joint 1 does not hold its first key"
# Past either end: clamped; with --loop, 1.25 + 0.5 plays 0.5.
"$M" joints "$C/Model1" --anim "$tmp/wave.keys" --time 9 >"$tmp/j9"
cmp -s "$tmp/j9" "$tmp/j125" && ok || bad "past the end does not hold the last key"
"$M" joints "$C/Model1" --anim "$tmp/wave.keys" --time 1.75 --loop >"$tmp/jl"
cmp -s "$tmp/jl" "$tmp/j05" && ok || bad "--loop"
"$M" joints "$C/Model1" --anim "$tmp/wave.keys" --time 0.9 >"$tmp/j09"
cmp -s "$tmp/j09" "$tmp/j05" && bad "between keys the pose did not move" || ok
# pose writes the mesh at that time.
"$M" pose "$C/Model1" --anim "$tmp/wave.keys" --time 0.5 -o "$tmp/a.obj" && "$M" pose "$C/Model1" --pose "$tmp/at05.pose" -o "$tmp/b.obj"
diff <(grep '^v ' "$tmp/a.obj") <(grep '^v ' "$tmp/b.obj") >/dev/null && ok || bad "pose --anim differs from pose --pose at a key"

# BVH: frame k at k * Frame Time; the motion file is MODEL and clip at once.
"$M" joints "$D/walk.bvh" --time 0 --json | grep -q '"name":"LeftToeBase_end"' && ok || bad "BVH End Sites are joints"
[ "$("$M" joints "$D/walk.bvh" --time 0.0333333 | head -1)" = "$("$M" joints "$D/walk.bvh" --clip 0 --time 0.0333333 | head -1)" ] && ok || bad "--clip 0"
# Frame 1's hips, from the file's numbers: Xposition Yposition Zposition.
read -r x y z <<<"$(sed -n '/^Frame Time/{n;n;p}' "$D/walk.bvh" | cut -d' ' -f1-3)"
"$M" joints "$D/walk.bvh" --time 0.0333333 | awk -v x="$x" -v y="$y" -v z="$z" '
  NR == 1 { d = ($3 - x)^2 + ($4 - y)^2 + ($5 - z)^2; exit !(d < 1e-6) }' && ok || bad "BVH frame 1's hips"
"$M" render "$D/walk.bvh" --time 0.5 --size 96x96 -o "$tmp/stick.png" && ok || bad "render a BVH"
"$M" render "$D/walk.bvh" --size 96x96 --no-floor -o "$tmp/stick_rest.png"
"$M" render "$D/walk.bvh" --size 96x96 --no-floor --time 0.25 -o "$tmp/stick_moved.png"
cmp -s "$tmp/stick_rest.png" "$tmp/stick_moved.png" && bad "the stick figure did not move" || ok

# Retarget: onto the humanoid through a map; the result plays on it.
"$M" retarget "$D/walk.bvh" humanoid --map "$D/walk_to_humanoid.map" -o "$tmp/walk.keys" >"$tmp/rt" && ok || bad "retarget"
grep -q "18 of 22 joints driven" "$tmp/rt" && ok || { bad "retarget report:"; cat "$tmp/rt"; }
grep -c '^key ' "$tmp/walk.keys" | grep -qx 31 && ok || bad "retargeted keys: one a BVH frame"
"$M" joints humanoid --anim "$tmp/walk.keys" --time 0.5 >/dev/null && ok || bad "play the retargeted clip"
# Onto its own skeleton a clip comes out the same.
"$M" retarget "$D/walk.bvh" "$D/walk.bvh" -o "$tmp/self.keys" >/dev/null && ok || bad "self retarget"
"$M" joints "$D/walk.bvh" --time 0.4 >"$tmp/direct"
"$M" joints "$D/walk.bvh" --anim "$tmp/self.keys" --time 0.4 >"$tmp/viaself"
paste "$tmp/direct" "$tmp/viaself" | awk '{ for (i = 3; i <= 5; i++) { d = $i - $(i + 5); if (d < 0) d = -d; if (d > 1e-3) bad++ } } END { exit bad > 0 }' \
  && ok || bad "self-retargeted clip differs"

# Video: frame count and size read back; frames at T0 + k/fps, both ends for a clamped clip.
"$M" render "$C/Model1" --anim "$tmp/wave.keys" --size 64x48 --fps 8 -o "$tmp/w.mp4" 2>"$tmp/bar" && ok || bad "render mp4"
grep -q "11/11 frames" "$tmp/bar" && ok || { bad "progress bar:"; cat "$tmp/bar"; }
[ "$(ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames,width,height,codec_name -of csv=p=0 "$tmp/w.mp4")" = "h264,64,48,11" ] \
  && ok || bad "mp4: $(ffprobe -v error -count_frames -show_entries stream=nb_read_frames,width,height,codec_name -of csv=p=0 "$tmp/w.mp4")"
"$M" render "$C/Model1" --anim "$tmp/wave.keys" --size 64x48 --fps 10 --from 0.25 --to 0.75 --loop -o "$tmp/w.gif" 2>/dev/null && ok || bad "render gif"
[ "$(ffprobe -v error -count_frames -show_entries stream=nb_read_frames,width,height,codec_name -of csv=p=0 "$tmp/w.gif")" = "gif,64,48,5" ] \
  && ok || bad "gif: $(ffprobe -v error -count_frames -show_entries stream=nb_read_frames,width,height,codec_name -of csv=p=0 "$tmp/w.gif")"
mkdir "$tmp/frames"
"$M" render "$D/walk.bvh" --size 40x40 --fps 10 --to 0.3 -o "$tmp/frames/f%04d.png" 2>/dev/null && ok || bad "render frames"
[ "$(ls "$tmp/frames")" = "$(printf 'f0000.png\nf0001.png\nf0002.png\nf0003.png')" ] && ok || bad "frames: $(ls "$tmp/frames")"
[ "$(png_size "$tmp/frames/f0003.png")" = "40x40" ] && ok || bad "frame size"
no_leftovers "video" "$tmp"

# Errors: what is wrong, exit 1, nothing written.
printf 'key 0\n0 0 0\nkey 0\n' >"$tmp/bad.keys"
expect_fail "bad keys" "bad.keys:3: key time 0 is not after the previous key's 0" "$M" joints "$C/Model1" --anim "$tmp/bad.keys" --time 0
expect_fail "bad keys video" "bad.keys:3:" "$M" render "$C/Model1" --anim "$tmp/bad.keys" -o "$tmp/never.mp4"
[ -e "$tmp/never.mp4" ] && bad "a failed video left a file" || ok
printf 'HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nCHANNELS 1 Qrotation\n}\n' >"$tmp/bad.bvh"
expect_fail "bad bvh" "bad.bvh:5: 'Qrotation' is not a channel" "$M" joints "$tmp/bad.bvh"
expect_fail "no time" "need --time" "$M" joints "$C/Model1" --anim "$tmp/wave.keys"
expect_fail "pose and anim" "excludes" "$M" joints "$C/Model1" --pose "$tmp/at05.pose" --anim "$tmp/wave.keys" --time 0
expect_fail "no clips" "has no clips of its own: give --anim FILE" "$M" joints "$C/Model1" --time 1
expect_fail "no such clip" "has no clip 'run' \(its clips: 0 'walk'\)" "$M" joints "$D/walk.bvh" --clip run --time 0
expect_fail "bad time" "finite" "$M" joints "$D/walk.bvh" --time nan
expect_fail "video time" "a video plays the clip from --from to --to" "$M" render "$D/walk.bvh" --time 1 -o "$tmp/never.gif"
expect_fail "video span" "before the start" "$M" render "$D/walk.bvh" --from 1 --to 0.5 -o "$tmp/never.gif"
expect_fail "video dir" "cannot create" "$M" render "$D/walk.bvh" --size 32x32 -o "$tmp/nodir/x.mp4"
expect_fail "video without motion" "has no clips of its own" "$M" render "$C/Model1" -o "$tmp/never.mp4"
expect_fail "retarget from keys" "no skeleton of its own" "$M" retarget "$tmp/wave.keys" humanoid -o "$tmp/never.keys"
printf 'Hips pelvis\nNope spine\n' >"$tmp/bad.map"
expect_fail "bad map" "bad.map:2: the source has no joint 'Nope'" "$M" retarget "$D/walk.bvh" humanoid --map "$tmp/bad.map" -o "$tmp/never.keys"
expect_fail "retarget output" "written as .keys, .glb or .gltf" "$M" retarget "$D/walk.bvh" humanoid -o "$tmp/never.obj"
ls "$tmp" | grep -q never && bad "a failed command left output: $(ls "$tmp" | grep never)" || ok
no_leftovers "errors" "$tmp"

finish "anim cli"
