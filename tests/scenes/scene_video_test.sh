#!/usr/bin/env bash
# A scene file's video through the real binary: `render S.scene -o OUT.mp4|OUT.gif|OUT%04d.png`.
# Two instances of Model1 play one clip, the second 1 s later (time_offset 1): frame count
# and size read back through libavformat (ffprobe); frames change over time; at t = 1 the
# first is bent and the second still at rest, pixel for pixel the still scene with those
# poses; --loop, --from/--to; a scene without clips needs --to; nothing half-written.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"
needs_course_data
unset DISPLAY WAYLAND_DISPLAY

# Joint 1 of Model1 turns from rest to 1.2 rad about z in the clip's one second.
mkdir -p "$tmp/s"
printf 'key 0 linear\n0 0 0\n0 0 0\nkey 1\n0 0 0\n0 0 1.2\n' >"$tmp/s/bend.keys"
printf '0 0 0\n0 0 1.2\n' >"$tmp/s/bent.pose"
# A fixed camera: the video and the still pictures see the scene from the same place.
scene() {  # NAME FIRST SECOND: the two instances' extra keys
  cat >"$tmp/s/$1.scene" <<JSON
{ "camera": {"yaw": 0, "pitch": 10, "distance": 5, "target": [0, 0.6, 0]},
  "instances": [
    {"model": "$C/Model1", "position": [-1.2, 0, -0.2]$2},
    {"model": "$C/Model1", "position": [0.2, 0, -0.2]$3} ] }
JSON
}
scene offsets ', "anim": "bend.keys"' ', "anim": "bend.keys", "time_offset": 1'
scene first_bent ', "pose": "bent.pose"' ''
scene both_bent ', "pose": "bent.pose"' ', "pose": "bent.pose"'
scene still '' ''

# The span: 0 until the last clip ends, 1 + 1 s: at 4 fps frames 0, 0.25, ..., 2.
"$M" render "$tmp/s/offsets.scene" --size 96x64 --fps 4 -o "$tmp/o.mp4" 2>"$tmp/bar" && ok || { bad "render a scene's mp4"; cat "$tmp/bar"; }
grep -q "9/9 frames" "$tmp/bar" && ok || { bad "progress bar:"; cat "$tmp/bar"; }
probe() { ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=codec_name,width,height,nb_read_frames -of csv=p=0 "$1"; }
[ "$(probe "$tmp/o.mp4")" = "h264,96,64,9" ] && ok || bad "scene mp4: $(probe "$tmp/o.mp4")"
# --loop: one period of the clip, 1 s, the last frame before it (it would repeat the first).
"$M" render "$tmp/s/offsets.scene" --size 64x48 --fps 4 --loop -o "$tmp/o.gif" 2>/dev/null && ok || bad "render a scene's gif"
[ "$(probe "$tmp/o.gif")" = "gif,64,48,4" ] && ok || bad "scene gif --loop: $(probe "$tmp/o.gif")"
"$M" render "$tmp/s/offsets.scene" --size 64x48 --fps 10 --from 0.5 --to 1 -o "$tmp/ft.gif" 2>/dev/null && ok || bad "--from --to"
[ "$(probe "$tmp/ft.gif")" = "gif,64,48,6" ] && ok || bad "scene gif --from 0.5 --to 1: $(probe "$tmp/ft.gif")"

# Numbered frames at 1 fps: t = 0, 1, 2.
mkdir "$tmp/f"
"$M" render "$tmp/s/offsets.scene" --size 160x100 --fps 1 -o "$tmp/f/f%04d.png" 2>/dev/null && ok || bad "render a scene's frames"
[ "$(ls "$tmp/f")" = "$(printf 'f0000.png\nf0001.png\nf0002.png')" ] && ok || bad "frames: $(ls "$tmp/f")"
[ "$(png_size "$tmp/f/f0001.png")" = "160x100" ] && ok || bad "frame size $(png_size "$tmp/f/f0001.png")"
for n in still first_bent both_bent; do "$M" render "$tmp/s/$n.scene" --size 160x100 -o "$tmp/$n.png"; done
differ() { compare -metric AE -fuzz 3% "$1" "$2" null: 2>&1 | awk '{ printf "%d\n", $1 }'; }  # pixels apart
expect_like() {  # NAME A B: at most 20 pixels apart
  local n; n=$(differ "$2" "$3"); [ "$n" -le 20 ] && ok || bad "$1: $n pixels differ"
}
expect_unlike() {  # NAME A B
  local n; n=$(differ "$2" "$3"); [ "$n" -ge 100 ] && ok || bad "$1: only $n pixels differ"
}
# t = 0: both at rest. t = 1: the first bent, the second (offset by 1 s) at rest. t = 2: both bent.
expect_like "frame 0 is the scene at rest" "$tmp/f/f0000.png" "$tmp/still.png"
expect_like "frame 1 has the first bent and the second at rest" "$tmp/f/f0001.png" "$tmp/first_bent.png"
expect_like "frame 2 has both bent" "$tmp/f/f0002.png" "$tmp/both_bent.png"
expect_unlike "at t = 1 the offset instance is in another pose than the first" "$tmp/f/f0001.png" "$tmp/both_bent.png"
expect_unlike "the frames change over time" "$tmp/f/f0000.png" "$tmp/f/f0001.png"
expect_unlike "the frames change over time, again" "$tmp/f/f0001.png" "$tmp/f/f0002.png"
# A picture of the scene at --time is that frame.
"$M" render "$tmp/s/offsets.scene" --size 160x100 --time 1 -o "$tmp/at1.png" && ok || bad "render S.scene --time 1"
expect_like "--time 1 is frame 1" "$tmp/at1.png" "$tmp/f/f0001.png"
# The scene's switches hold in every frame: a reflection shows in each (seen from higher
# up and closer, where the floor shows it well).
sed 's/"pitch": 10, "distance": 5/"pitch": 25, "distance": 3.5/' "$tmp/s/offsets.scene" >"$tmp/s/close.scene"
mkdir "$tmp/m" "$tmp/n"
"$M" render "$tmp/s/close.scene" --size 240x150 --fps 1 --reflection -o "$tmp/m/m%04d.png" 2>/dev/null && ok || bad "--reflection frames"
"$M" render "$tmp/s/close.scene" --size 240x150 --fps 1 -o "$tmp/n/n%04d.png" 2>/dev/null && ok || bad "frames without reflection"
for k in 0000 0001 0002; do expect_unlike "frame $k has the reflection" "$tmp/m/m$k.png" "$tmp/n/n$k.png"; done

# The examples' crowd: three instances of one clip, 0.5 s apart: 0 to 1 + 2 s at 2 fps.
root=$(cd "$(dirname "${TEST_LIB:-$0}")/.." && pwd)
if [ -f "$root/examples/wave_crowd.scene" ] && [ -d "$root/data/course" ]; then
  "$M" render "$root/examples/wave_crowd.scene" --size 48x32 --fps 2 -o "$tmp/crowd.gif" 2>/dev/null && ok || bad "examples/wave_crowd.scene"
  [ "$(probe "$tmp/crowd.gif")" = "gif,48,32,7" ] && ok || bad "crowd gif: $(probe "$tmp/crowd.gif")"
fi

# A scene without clips: a video needs --to (a usage error, exit 64); with --to, a still video.
expect_status "no animated instance" 64 "no animated instance" "$M" render "$tmp/s/still.scene" -o "$tmp/never.mp4"
"$M" render "$tmp/s/still.scene" --size 64x48 --fps 4 --to 0.5 -o "$tmp/still.gif" 2>/dev/null && ok || bad "a still scene with --to"
[ "$(probe "$tmp/still.gif")" = "gif,64,48,3" ] && ok || bad "still scene gif: $(probe "$tmp/still.gif")"
# Every clip over before --from.
expect_status "clips over" 64 "has ended by 5 s" "$M" render "$tmp/s/offsets.scene" --from 5 -o "$tmp/never.mp4"
expect_fail "--time with a video" "a video plays" "$M" render "$tmp/s/offsets.scene" --time 1 -o "$tmp/never.mp4"
expect_fail "--anim with a scene" "each instance's" "$M" render "$tmp/s/offsets.scene" --anim "$tmp/s/bend.keys" -o "$tmp/never.mp4"
expect_fail "several MODELs" "put them in a .scene file" "$M" render "$C/Model1" "$C/Model2" -o "$tmp/never.mp4"
expect_fail "no folder" "cannot create" "$M" render "$tmp/s/offsets.scene" --size 32x32 -o "$tmp/nodir/x.mp4"
[ -e "$tmp/never.mp4" ] && bad "a refused video left a file" || ok
no_leftovers "scene videos" "$tmp"

finish "scene video"
