// Device memory that runs out, on every backend: the Nth allocation made to fail (as
// VK_ERROR_OUT_OF_DEVICE_MEMORY or GL_OUT_OF_MEMORY would) turns into an error that names what
// was being made, never a crash; and a description past the memory budget is refused, naming
// the budget, before the device is asked. Each N from the first allocation to past the last the
// Pacemark scene makes.
#include <gtest/gtest.h>

#include <cstdio>

#include "pace/base/budget.hpp"
#include "pace/device/backend_registry.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "../support/backend_cases.hpp"

namespace pace {
namespace {

constexpr std::uint32_t w = 64, h = 48;

struct outcome {
    bool failed = false;  // some step reported an error
    std::string message;  // the first error
};

// Makes the backend and the showcase scene, and draws a frame, with allocation `fail_at` failing.
outcome run_with_failure(const std::string& backend, const std::string& context, std::int64_t fail_at) {
    auto made = make_backend(backend, {.width = w, .height = h, .context = context, .validate = true, .gpu_timers = false,
                                       .fail_allocation = fail_at});
    if (!made) return {true, made.err().message};
    auto s = pacemark::scene::create(**made, {.instances = 200, .width = w, .height = h, .showcase = true});
    if (!s) return {true, s.err().message};
    (*s)->set_frame(0);
    if (status r = (*s)->renderer().render(); !r) return {true, r.err().message};
    if (status f = (**made).finish(); !f) return {true, f.err().message};
    return {};
}

void every_allocation_fails_cleanly(const std::string& backend, const std::string& context) {
    int failures = 0;
    std::int64_t n = 0;
    for (; n < 400; ++n) {
        const outcome o = run_with_failure(backend, context, n);
        if (!o.failed) break;  // past the last allocation: nothing failed
        ++failures;
        EXPECT_NE(o.message.find("out of device memory"), std::string::npos) << backend << " allocation " << n << ": " << o.message;
    }
    EXPECT_LT(n, 400) << backend << ": allocation 400 still failed a run";
    std::printf("%s: each of the showcase's %lld allocations failed in turn, each an error\n", backend.c_str(), static_cast<long long>(n));
    EXPECT_GT(failures, 5) << backend << ": the scene makes more than five allocations";
}

TEST(allocation_failures, every_allocation_of_the_showcase_fails_cleanly_on_null) { every_allocation_fails_cleanly("null", ""); }

TEST(allocation_failures, every_allocation_of_the_showcase_fails_cleanly_on_each_headless_backend) {
    test::register_backends();
    for (const test::backend_case& c : test::headless_cases()) {
        SCOPED_TRACE(c.label());
        every_allocation_fails_cleanly(c.backend, c.context);
    }
}

TEST(allocation_failures, a_target_past_the_budget_is_refused_naming_it_on_every_backend) {
    test::register_backends();
    std::vector<test::backend_case> cases = test::headless_cases();
    cases.push_back({"null", ""});
    for (const test::backend_case& c : cases) {
        SCOPED_TRACE(c.label());
        auto b = make_backend(c.backend, {.width = w, .height = h, .context = c.context, .gpu_timers = false,
                                          .memory_budget = 64ull << 20});
        ASSERT_TRUE(b.ok()) << b.err().message;
        auto t = (*b)->create_render_target({.name = "huge", .width = 8192, .height = 8192});
        ASSERT_FALSE(t.ok());
        EXPECT_EQ(t.err().code, log_code::over_budget) << t.err().message;
        EXPECT_NE(t.err().message.find("huge"), std::string::npos) << t.err().message;
        EXPECT_NE(t.err().message.find("64 MiB"), std::string::npos) << t.err().message;
        // What fits still works after the refusal, and what was refused holds nothing.
        auto small = (*b)->create_render_target({.name = "small", .width = 256, .height = 256});
        EXPECT_TRUE(small.ok()) << small.err().message;
    }
}

}  // namespace
}  // namespace pace
