#!/usr/bin/env bash
# Are the course's four sample characters where the tests read them (CMake's
# MARIONETTE_COURSE_DATA, default data/course)? If not, say so once, pointing at
# data/README.md; the tests that need them skip themselves.
dir=${1:?usage: course_data_test.sh DIR}
missing=()
for n in 1 2 3 4; do
  for ext in skel obj attach; do
    [ -r "$dir/Model$n.$ext" ] || missing+=("Model$n.$ext")
  done
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "The course models are not in $dir (missing: ${missing[*]})."
  echo "data/course is a link to ../../shared/data/course, the workspace's copy beside the clone;"
  echo "data/README.md says where the models come from and how to point the tests at another"
  echo "folder (cmake -DMARIONETTE_COURSE_DATA=DIR). The tests that read them are skipped."
  exit 1
fi
echo "course models: $dir/Model1..4 (.skel, .obj, .attach)"
