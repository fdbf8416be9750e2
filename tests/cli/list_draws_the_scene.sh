#!/usr/bin/env bash
# list_draws_the_scene.sh PACEMARK FLAGS...: a backend list (null,null) draws the scene the flags
# describe: each backend's frame hash (stream and instance data) equals a single run's.
set -u
pacemark=$1; shift
single=$("$pacemark" --backend null "$@" 2>&1 | grep -oP 'frame hash\s+\K0x[0-9a-f]{16}' | head -1)
list=$("$pacemark" --backend null,null "$@" 2>&1 | grep -oP 'frame hash \K0x[0-9a-f]{16}' | sort -u)
if [ -z "$single" ] || [ -z "$list" ]; then echo "no frame hash printed (single '$single', list '$list')"; exit 1; fi
if [ "$list" != "$single" ]; then
  printf 'the list drew another frame: single run %s, list %s\n' "$single" "$(echo $list)"; exit 1
fi
echo "ok: the list and a single run drew frame $single"
