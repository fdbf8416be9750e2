// Vulkan results as Pace's errors.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <string_view>

#include "pace/base/result.hpp"

namespace pace::vk {

std::string result_name(VkResult r);

// A Vulkan call's VkResult as a status: anything but VK_SUCCESS is an error naming the call
// ("vk: vkCreateImageView: VK_ERROR_OUT_OF_HOST_MEMORY"). `call` may be the whole call's text;
// its name is what comes before the first '('.
status vk_check(VkResult r, std::string_view call);
// Returns vk_check's error from the enclosing function (which returns a status or a result) when
// the call fails. Every call that returns a VkResult is checked, by this, by vk_check or by a
// test of its own (tests/lint/vk_results_checked.sh fails the build's tests otherwise).
#define PACE_VK_TRY(call)                                                          \
    do {                                                                           \
        if (::pace::status pace_vk_status = ::pace::vk::vk_check((call), #call); !pace_vk_status) \
            return pace_vk_status.err();                                           \
    } while (0)

}  // namespace pace::vk
