#!/usr/bin/env bash
# check.sh PACEMARK PACE_COMPARE DIR FILE ORIGINAL SCENE: one file of the content corpus. It
# loads and draws on gl and vk equal to the bit (its scene at frame 0, levels of detail on);
# and its frame on gl matches the unpacked original's within the quantization tolerance: with
# levels of detail off (Pace builds its levels from the file's vertex order, which packers
# change), at most 0.05% of the pixels differ by more than 8/255.
set -u
pacemark=$1 compare=$2 dir=$3 file=$4 original=$5 scene=$6
common=(--scene "$scene" --instances 200 --frames 1 --warmup 0 --size 640x360)
[ "$scene" = crowd ] && lod=(--lod off) || lod=()
out=$("$pacemark" --backend gl,vk "${common[@]}" --mesh "$dir/$file" 2>&1) || { echo "$file: $out"; exit 1; }
line=$(grep "pixels differing" <<<"$out")
case "$line" in
  *"image: 0 ("*) ;;
  *) printf '%s: gl and vk differ: %s\n%s\n' "$file" "$line" "$out"; exit 1 ;;
esac
png=$(mktemp -d)
trap 'rm -rf "$png"' EXIT
"$pacemark" --backend gl "${common[@]}" "${lod[@]}" --mesh "$dir/$file" --out "$png/packed.png" > /dev/null 2>&1 || { echo "$file: no image"; exit 1; }
"$pacemark" --backend gl "${common[@]}" "${lod[@]}" --mesh "$dir/$original" --out "$png/original.png" > /dev/null 2>&1 ||
  { echo "$original: no image"; exit 1; }
if ! vs=$("$compare" "$png/packed.png" "$png/original.png" --tolerance 8 --max-fraction 0.0005 2>&1); then
  printf '%s against %s: %s\n' "$file" "$original" "$vs"; exit 1
fi
echo "ok: $file loads, gl = vk; against $original: $(head -n1 <<<"$vs" | sed 's/.*png: //')"
