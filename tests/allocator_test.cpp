// The executables run on jemalloc with transparent huge pages (app/common/allocator.cpp): a
// build that silently fell back to glibc's malloc, or lost the settings, is 1.5x slower at
// 1.25M faces. This binary links the same allocator target as bfree and bfree-view.
#include <gtest/gtest.h>
#include <jemalloc/jemalloc.h>

#include <string>

namespace {
std::string option(const char* name) {
    const char* value = nullptr;
    size_t size = sizeof value;
    if (mallctl(name, &value, &size, nullptr, 0) != 0 || !value) return "(not jemalloc)";
    return value;
}
}  // namespace

TEST(Allocator, JemallocRunsWithHugePages) {
    EXPECT_EQ(option("opt.thp"), "always");
    EXPECT_EQ(option("opt.metadata_thp"), "auto");
}
