#!/usr/bin/env bash
# Textures through `marionette render`: a character's own texture by default, one image on
# any character with UVs (--texture IMG), the plain clay color with --no-textures, and a
# clear refusal where there are no UVs. Pixels are read back with ImageMagick.
source "${TEST_LIB:-$(dirname "$0")/../lib.sh}"

# pixel PNG X Y: "R G B" of one pixel
pixel() { convert "$1" -crop "1x1+$2+$3" -depth 8 txt: | tail -1 | sed -E 's/^[^(]*\(([0-9.]+),([0-9.]+),([0-9.]+).*/\1 \2 \3/'; }
# green PNG X Y: the pixel is clearly green (the solid green texture, lit)
green() { pixel "$1" "$2" "$3" | awk '{ exit !($2 > 120 && $1 < 0.4 * $2 && $3 < 0.4 * $2) }'; }

convert -size 4x4 xc:'#00ff00' "$tmp/green.png" || bad "ImageMagick cannot make the test image"

# The humanoid's torso is at the picture's middle; its chest higher up.
"$M" render humanoid --texture "$tmp/green.png" --size 200x200 -o "$tmp/green-on.png" && ok || bad "render --texture"
for y in 100 60; do green "$tmp/green-on.png" 100 $y && ok || bad "--texture: pixel (100, $y) is $(pixel "$tmp/green-on.png" 100 $y), not green"; done
"$M" render humanoid --texture "$tmp/green.png" --no-textures --size 200x200 -o "$tmp/green-off.png" && ok || bad "render --no-textures"
for y in 100 60; do green "$tmp/green-off.png" 100 $y && bad "--no-textures: pixel (100, $y) is still green" || ok; done

# The built-in's own texture, through a .glb and back: textured differs from plain.
"$M" convert humanoid "$tmp/humanoid.glb" >/dev/null && ok || bad "convert humanoid.glb"
"$M" render "$tmp/humanoid.glb" --size 200x200 -o "$tmp/own.png" && "$M" render "$tmp/humanoid.glb" --no-textures --size 200x200 -o "$tmp/plain.png" || bad "render humanoid.glb"
[ "$(pixel "$tmp/own.png" 100 100)" != "$(pixel "$tmp/plain.png" 100 100)" ] && ok || bad "the glb's own texture does not show"
[ "$(pixel "$tmp/plain.png" 100 100)" = "$(pixel "$tmp/green-off.png" 100 100)" ] && ok || bad "--no-textures differs between a glb and its built-in"

if have_course_data; then
  expect_fail "--texture without UVs" "Model1 has no texture coordinates \(UVs\)" "$M" render "$C/Model1" --texture "$tmp/green.png" -o "$tmp/x.png"
  [ -e "$tmp/x.png" ] && bad "a refused render wrote its picture" || ok
fi
echo "not an image" >"$tmp/bad.png"
expect_fail "--texture that is no image" "$tmp/bad.png" "$M" render humanoid --texture "$tmp/bad.png" -o "$tmp/y.png"
finish texture_cli
