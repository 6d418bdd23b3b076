#include <gtest/gtest.h>

#include <limits>

#include "band.h"

namespace shadecheck {
namespace {

TEST(BandFinite, AFiniteBandHasNoNonFiniteValue) {
    BandImage b(3, 2);
    b.hi.assign(b.hi.size(), 1.f);
    EXPECT_FALSE(firstNonFinite(b).has_value());
}

// A NaN or an infinity put into one plane is found at its pixel and channel, and named so.
TEST(BandFinite, ANaNOrInfinityIsFoundWithPixelChannelAndPlane) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    struct Injected {
        std::vector<float> BandImage::*plane;
        const char* name;
        float value;
        const char* written;
    };
    for (const Injected& in : {Injected{&BandImage::nominal, "nominal", nan, "nan"},
                               Injected{&BandImage::lo, "lo", -inf, "-inf"},
                               Injected{&BandImage::hi, "hi", inf, "inf"}}) {
        BandImage b(5, 4);
        // Pixel (3, 2), channel B (2): index (2 * 5 + 3) * 4 + 2.
        (b.*in.plane)[(2 * 5 + 3) * 4 + 2] = in.value;
        std::optional<NonFiniteValue> bad = firstNonFinite(b);
        ASSERT_TRUE(bad.has_value()) << in.name;
        EXPECT_EQ(bad->x, 3);
        EXPECT_EQ(bad->y, 2);
        EXPECT_EQ(bad->channel, 2);
        EXPECT_STREQ(bad->plane, in.name);
        EXPECT_EQ(describe(*bad), std::string("the reference is not finite: ") + in.name +
                                      " of channel B at pixel (3, 2) is " + in.written);
    }
}

// The first in row order: a later pixel's NaN does not hide an earlier one.
TEST(BandFinite, TheFirstInRowOrderIsReported) {
    BandImage b(4, 4);
    b.hi[(3 * 4 + 0) * 4 + 0] = std::numeric_limits<float>::quiet_NaN();
    b.lo[(1 * 4 + 2) * 4 + 3] = std::numeric_limits<float>::quiet_NaN();
    std::optional<NonFiniteValue> bad = firstNonFinite(b);
    ASSERT_TRUE(bad.has_value());
    EXPECT_EQ(bad->x, 2);
    EXPECT_EQ(bad->y, 1);
    EXPECT_EQ(bad->channel, 3);
}

}  // namespace
}  // namespace shadecheck
