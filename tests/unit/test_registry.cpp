#include <gtest/gtest.h>

#include "pace/device/backend_registry.hpp"

namespace pace {
namespace {

TEST(backend_registry, null_backend_is_always_available) {
    auto b = make_backend("null", {});
    ASSERT_TRUE(b.ok());
    EXPECT_EQ((*b)->name(), "null");
}

TEST(backend_registry, unknown_name_lists_the_available_backends) {
    auto b = make_backend("glide", {});
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(b.err().code, log_code::unknown_backend);
    EXPECT_EQ(b.err().message.rfind("unknown backend 'glide'; available: null", 0), 0u) << b.err().message;
}

TEST(backend_registry, registered_backend_is_found_and_its_failure_reported) {
    register_backend({"broken", "always fails",
                      [](const backend_options&) -> result<std::unique_ptr<backend>> {
                          return make_error(log_code::device_creation_failed, "no such device");
                      },
                      {}});
    EXPECT_NE(backend_names().find("broken"), std::string::npos);
    auto b = make_backend("broken", {});
    ASSERT_FALSE(b.ok());
    EXPECT_EQ(b.err().code, log_code::device_creation_failed);
}

}  // namespace
}  // namespace pace
