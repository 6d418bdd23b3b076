// --backends: names, patterns and "all"; a backend named twice is bad input (issue 14,
// finding 14), since every case would get two rows with one key.
#include <gtest/gtest.h>

#include "backend_list.h"

namespace shadecheck {
namespace {

const std::vector<std::string> kKnown = {"reference", "analytic", "gl-llvmpipe", "gl-softpipe",
                                         "vk-lavapipe"};

std::string error(const std::string& arg) {
    Result<std::vector<std::string>> r = backendList(arg, kKnown);
    return r.ok() ? "ok" : formatError(r.error());
}

TEST(BackendList, NamesPatternsAndAllInTheOrderGiven) {
    Result<std::vector<std::string>> r = backendList("vk-*,reference,gl-softpipe", kKnown);
    ASSERT_TRUE(r.ok()) << formatError(r.error());
    EXPECT_EQ(*r, (std::vector<std::string>{"vk-lavapipe", "reference", "gl-softpipe"}));
    r = backendList("reference,all", kKnown);
    ASSERT_TRUE(r.ok()) << formatError(r.error());
    EXPECT_EQ(*r,
              (std::vector<std::string>{"reference", "gl-llvmpipe", "gl-softpipe", "vk-lavapipe"}));
}

TEST(BackendList, ABackendNamedTwiceIsBadInput) {
    EXPECT_EQ(error("reference,reference"),
              "--backends names reference twice (by 'reference' and 'reference')");
    EXPECT_EQ(error("all,gl-softpipe"),
              "--backends names gl-softpipe twice (by 'all' and 'gl-softpipe')");
    EXPECT_EQ(error("gl-*,all"), "--backends names gl-llvmpipe twice (by 'gl-*' and 'all')");
    EXPECT_EQ(error("all,all"), "--backends names gl-llvmpipe twice (by 'all' and 'all')");
}

TEST(BackendList, UnknownNamesAndEmptyListsAreBadInput) {
    EXPECT_EQ(error("nope").rfind("unknown backend 'nope' (known: reference, analytic", 0), 0u);
    EXPECT_EQ(error("dx-*"), "--backends dx-* matches no backend this build knows");
    EXPECT_EQ(error(","), "--backends names no backend");
}

}  // namespace
}  // namespace shadecheck
