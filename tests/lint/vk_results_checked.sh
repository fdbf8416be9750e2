#!/usr/bin/env bash
# vk_results_checked.sh VULKAN_CORE_H SOURCE...: fails, naming file and line, where a Vulkan call
# that returns a VkResult has it dropped: the call starts a statement (alone, after a `for (...)`
# or an `if (...)`, or cast to void) instead of being tested or passed to vk_check. A call whose
# result means nothing to its caller (vkDeviceWaitIdle in a destructor) says why on its line, in
# a comment beginning "result ignored:".
set -u
header=$1; shift
fns=$(grep -oP 'VKAPI_ATTR VkResult VKAPI_CALL \Kvk\w+' "$header" | sort -u | paste -sd'|')
if [ -z "$fns" ]; then echo "no VkResult functions found in $header"; exit 2; fi
bad=$(grep -nHP "(^|[;{)]|\belse)\s*\b($fns)\(" "$@" | grep -v "result ignored:")
if [ -n "$bad" ]; then
  printf 'Vulkan results dropped (check them with vk_check or PACE_VK_TRY):\n%s\n' "$bad"
  exit 1
fi
echo "ok: every VkResult in $# files is checked"
