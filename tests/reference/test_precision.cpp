// The reasons of a precision profile: one per number, joined in the profile's order.
#include <gtest/gtest.h>

#include "precision.h"

namespace shadecheck {
namespace {

TEST(PrecisionReason, OneClausePerNumberInOrderWithoutTheEmptyOnes) {
    PrecisionProfile p;
    p.subpixelBits = 4;
    p.filteredValueBits = 0;
    p.provokingVertex = PrecisionProfile::ProvokingVertex::first;
    p.reasons.subpixel = "claimed";
    p.reasons.filteredValue = "exact";
    p.reasons.provokingVertex = "Vulkan's";
    EXPECT_EQ(precisionReason(p),
              "subpixel bits 4: claimed; filtered value bits 0: exact; provoking vertex first: "
              "Vulkan's");
    EXPECT_EQ(precisionReason(PrecisionProfile{}), "");
}

TEST(PrecisionReason, EveryNumberOfTheNominalProfileHasOne) {
    PrecisionProfile p;
    p.reasons = nominalReasons();
    for (const std::string* r :
         {&p.reasons.subpixel, &p.reasons.subtexel, &p.reasons.filteredValue, &p.reasons.color,
          &p.reasons.relativeError, &p.reasons.provokingVertex})
        EXPECT_FALSE(r->empty());
}

// The filtered value's reason cites the texts that allow it: GL 2.1 section 2.1.1 and Vulkan's
// conversion to normalized fixed point, which may give either neighbour.
TEST(PrecisionReason, TheFilteredValueCitesTheSpecifications) {
    const std::string r = filteredValueReason(8);
    EXPECT_NE(r.find("8 bits"), std::string::npos) << r;
    EXPECT_NE(r.find("2.1.1"), std::string::npos) << r;
    EXPECT_NE(r.find("Normalized Fixed-Point"), std::string::npos) << r;
    EXPECT_NE(r.find("one of the two"), std::string::npos) << r;
    EXPECT_NE(relativeErrorReason().find("1 part in 10^5"), std::string::npos);
}

}  // namespace
}  // namespace shadecheck
