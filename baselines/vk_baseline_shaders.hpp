// The Vulkan baselines' SPIR-V, compiled from bench/baselines/shaders/ by glslangValidator at
// build time (a shader error fails the build), as arrays of 32-bit words.
#pragma once

#include <cstdint>

#include "vk_flat.frag.h"
#include "vk_ideal.vert.h"
#include "vk_naive.vert.h"
