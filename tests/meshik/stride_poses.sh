# Sourced by the meshik CLI tests: Model1's rest, its stride and halfway between, as pose
# files in $tmp (rest.pose, stride.pose, half.pose): the examples and where handles come from.
stride_pose() {  # FILE T: Model1's stride pose scaled by T
  awk -v t="$2" 'BEGIN { for (j = 0; j < 18; j++) { x = y = z = 0
      if (j == 5) x = -0.8 * t; if (j == 6) x = 0.9 * t; if (j == 9) x = 0.5 * t
      if (j == 13) z = -0.9 * t; if (j == 14) y = -0.8 * t; if (j == 16) z = 0.9 * t
      print x, y, z } }' >"$1"
}
stride_pose "$tmp/rest.pose" 0; stride_pose "$tmp/stride.pose" 1; stride_pose "$tmp/half.pose" 0.5
