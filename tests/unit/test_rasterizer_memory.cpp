#include <gtest/gtest.h>

#include "pace/device/rasterizer_memory.hpp"

namespace pace {
namespace {

TEST(rasterizer_memory, mesas_software_rasterizers_are_named_as_their_drivers_report_them) {
    EXPECT_TRUE(is_software_rasterizer("llvmpipe (LLVM 15.0.6, 256 bits)"));  // GL_RENDERER, and lavapipe's deviceName
    EXPECT_TRUE(is_software_rasterizer("zink (llvmpipe (LLVM 15.0.6, 256 bits))"));
    EXPECT_TRUE(is_software_rasterizer("softpipe"));
    EXPECT_FALSE(is_software_rasterizer("NVIDIA H100 80GB HBM3"));
    EXPECT_FALSE(is_software_rasterizer("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6)"));
    EXPECT_FALSE(is_software_rasterizer(""));
}

TEST(rasterizer_memory, only_a_software_rasterizer_changes_the_allocator) {
    EXPECT_FALSE(keep_rasterizer_memory("NVIDIA H100 80GB HBM3"));
    EXPECT_FALSE(keep_rasterizer_memory(""));
    // Once per process: asking again answers as the first time did.
    const bool raised = keep_rasterizer_memory("llvmpipe (LLVM 15.0.6, 256 bits)");
    EXPECT_EQ(keep_rasterizer_memory("llvmpipe (LLVM 15.0.6, 256 bits)"), raised);
#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
    EXPECT_TRUE(raised);  // glibc's own allocator accepts the threshold (the sanitizers' refuse it)
#endif
}

}  // namespace
}  // namespace pace
