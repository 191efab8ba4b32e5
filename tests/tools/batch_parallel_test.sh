#!/bin/sh
# batch_parallel_test.sh POSEKIT NODE VALIDATE_MJS CLIP_DIR WORK_DIR
# Runs docs/batch.md's GNU parallel block, as written there, on every clip in CLIP_DIR (copied
# to WORK_DIR/clips), then checks that there is one GLB per clip, that Khronos's validator
# accepts each, and that each GLB, rig and animation is byte for byte what the same two commands
# write when they run on their own: parallel runs share nothing.
set -eu
posekit=$1 node=$2 validate=$3 clips=$4 work=$5
here=$(cd "$(dirname "$0")" && pwd)
doc="$here/../../docs/batch.md"

command -v parallel >/dev/null || { echo "batch: GNU parallel is missing (apt-get install parallel; scripts/setup installs it)"; exit 1; }

# The sh block after the batch-example marker, up to its closing fence.
block=$(sed -n '/<!-- batch-example/,/^```$/p' "$doc" | sed '1,2d;$d')
[ -n "$block" ] || { echo "batch: no batch-example block in $doc"; exit 1; }

rm -rf "$work"
mkdir -p "$work/clips" "$work/bin" "$work/alone"
cp "$clips"/*.bvh "$work/clips/"
ln -s "$posekit" "$work/bin/posekit"

echo "batch: running docs/batch.md's block:"
echo "$block"
(cd "$work" && PATH="$work/bin:$PATH" sh -eu -c "$block" </dev/null)

count=0
for clip in "$work"/clips/*.bvh; do
  name=$(basename "$clip" .bvh)
  glb="$work/glb/$name.glb"
  [ -s "$glb" ] || { echo "batch: $glb was not written"; exit 1; }
  "$node" "$validate" "$glb"
  "$posekit" import "$clip" --scale auto --rig-out "$work/alone/$name.rig.json" --anim-out "$work/alone/$name.anim.json" >/dev/null
  "$posekit" export "$work/alone/$name.rig.json" --anim "$work/alone/$name.anim.json" --out "$work/alone/$name.glb"
  for file in "$name.rig.json" "$name.anim.json" "$name.glb"; do
    cmp "$work/glb/$file" "$work/alone/$file" || { echo "batch: glb/$file differs from the run on its own"; exit 1; }
  done
  count=$((count + 1))
done
[ "$count" -gt 0 ] || { echo "batch: no clips in $clips"; exit 1; }
leftovers=$(find "$work/glb" -name '.*' | wc -l)
[ "$leftovers" -eq 0 ] || { echo "batch: $leftovers temporary files left in glb/"; exit 1; }
echo "batch: $count clips converted in parallel, each valid and identical to its run alone"
