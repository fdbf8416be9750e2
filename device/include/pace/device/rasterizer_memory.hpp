/// \file
/// A software rasterizer's per-frame memory, kept from one frame to the next.
///
/// llvmpipe and lavapipe (Mesa's CPU drivers for OpenGL and Vulkan, and zink over lavapipe) bin
/// and shade each frame in memory their threads allocate and free. glibc hands freed memory at
/// the top of a heap back to the system once it passes its trim threshold (128 KiB by default),
/// so every frame faults the same pages in again, in the kernel, on the threads the frame waits
/// for. A backend on such a device raises the threshold once per process
/// (backend_options::keep_rasterizer_memory): the memory stays the process's, at the peak a frame
/// needs.
#pragma once

#include <string_view>

namespace pace {

/// Whether `device_name` (GL_RENDERER, VkPhysicalDeviceProperties::deviceName) names one of Mesa's
/// software rasterizers (llvmpipe, lavapipe, softpipe; zink reports the device under it).
bool is_software_rasterizer(std::string_view device_name);

/// Raises the C library's trim threshold to 64 MiB, above a large crowd's frame on llvmpipe
/// (mallopt, process-wide, once) where `device_name` is a software rasterizer and the C library is glibc; returns whether
/// the threshold is raised (false for other devices, other C libraries, and an allocator that
/// refuses mallopt, as the sanitizers' do).
bool keep_rasterizer_memory(std::string_view device_name);

}  // namespace pace
