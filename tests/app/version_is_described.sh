#!/bin/sh
# `rowsim --version` names the source it was built from, as summaries
# record it: the project's version and, where the source is a git clone,
# '+' and `git describe --always --dirty` of it now
# (sim/app/files/version_header.cmake). A binary built before the last
# commit or edit fails here: build again.
#   version_is_described.sh ROWSIM SOURCE_DIR PROJECT_VERSION [GIT]
rowsim=$1 source_dir=$2 project_version=$3 git=$4
expected=$project_version
if [ -n "$git" ] && described=$("$git" -C "$source_dir" describe --always --dirty 2>/dev/null) &&
  [ -n "$described" ]; then
  expected="$project_version+$described"
fi
actual=$("$rowsim" --version) || exit 1
if [ "$actual" != "$expected" ]; then
  echo "rowsim --version printed '$actual', the source is '$expected'" >&2
  exit 1
fi
