#!/bin/sh
# gltf_export_validate.sh POSEKIT NODE VALIDATE_MJS OUT export RIG [--pose P] [--anim A]
# Exports RIG (and pose or animation) to OUT with `posekit export`, then runs Khronos's glTF
# validator on it; fails unless both succeed (the validator wants zero errors and zero warnings).
set -eu
tool=$1 node=$2 script=$3 out=$4
shift 4
rm -f "$out"
"$tool" "$@" --out "$out"
exec "$node" "$script" "$out"
