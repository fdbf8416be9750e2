#!/usr/bin/env bash
# check.sh PACEMARK PACE_COMPARE DIR FILE ORIGINAL SCENE: one file of the content corpus. It
# loads and draws on gl and vk equal to the bit (its scene at frame 0, levels of detail on);
# and its frame on gl matches the unpacked original's within the quantization tolerance: with
# levels of detail off (Pace builds its levels from the file's vertex order, which packers
# change), at most 0.05% of the pixels differ by more than 8/255.
# check.sh --original PACEMARK DIR ORIGINAL SCENE: draws the original once, into
# DIR/ORIGINAL.png, for every file compared with it (the content_originals fixture).
set -u
frame() {  # frame PACEMARK SCENE MESH OUT.png: the frame every file and its original are compared by
  local lod=()
  [ "$2" = crowd ] && lod=(--lod off)
  "$1" --backend gl --scene "$2" --instances 200 --frames 1 --warmup 0 --size 640x360 "${lod[@]}" --mesh "$3" --out "$4" \
    > /dev/null 2>&1
}
if [ "$1" = --original ]; then
  frame "$2" "$5" "$3/$4" "$3/$4.png" || { echo "$4: no image"; exit 1; }
  echo "ok: $3/$4.png"
  exit 0
fi
pacemark=$1 compare=$2 dir=$3 file=$4 original=$5 scene=$6
out=$("$pacemark" --backend gl,vk --scene "$scene" --instances 200 --frames 1 --warmup 0 --size 640x360 --mesh "$dir/$file" 2>&1) || { echo "$file: $out"; exit 1; }
line=$(grep "pixels differing" <<<"$out")
case "$line" in
  *"image: 0 ("*) ;;
  *) printf '%s: gl and vk differ: %s\n%s\n' "$file" "$line" "$out"; exit 1 ;;
esac
png=$(mktemp -d)
trap 'rm -rf "$png"' EXIT
frame "$pacemark" "$scene" "$dir/$file" "$png/packed.png" || { echo "$file: no image"; exit 1; }
if ! vs=$("$compare" "$png/packed.png" "$dir/$original.png" --tolerance 8 --max-fraction 0.0005 2>&1); then
  printf '%s against %s: %s\n' "$file" "$original" "$vs"; exit 1
fi
echo "ok: $file loads, gl = vk; against $original: $(head -n1 <<<"$vs" | sed 's/.*png: //')"
