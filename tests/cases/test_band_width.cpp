// How much the filtered-value term (PrecisionProfile::filteredValueBits) widens the bands of
// the catalogue: every case's reference band rendered with the term (8 bits, the format's) and
// without it (0), under the default profile. Prints the mean and largest band width in LSB
// (RGB channels) before and after; asserts that the term only ever widens, and only where a
// texture is sampled. Run build/tests/cases/test_band_width to see the figures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

#include "case_loader.h"
#include "case_parser.h"
#include "geometry.h"
#include "pipeline.h"

namespace shadecheck {
namespace {

struct WidthStats {
    double sum = 0.0;
    double max = 0.0;
    std::size_t count = 0;

    void add(double w) {
        sum += w;
        max = std::max(max, w);
        ++count;
    }
    double mean() const { return count ? sum / static_cast<double>(count) : 0.0; }
};

// Whether the case samples a texture or a normal map anywhere.
bool sampled(const Case& c) {
    for (const Object& o : c.objects)
        if (o.texture || o.normalMap) return true;
    return false;
}

TEST(BandWidth, FilteredValueTermOverTheCatalogue) {
    Result<std::vector<CaseFile>> files =
        findCaseFiles(std::string(SHADECHECK_SOURCE_DIR) + "/cases");
    ASSERT_TRUE(files.ok()) << formatError(files.error());
    // All pixels; those no edge may cover or uncover (an edge pixel's band is anything from
    // the background to the surface, 255 LSB wide, whatever the texture does); the textured
    // cases' pixels of that kind; and the growth there.
    WidthStats before, after, interiorBefore, interiorAfter, texturedBefore, texturedAfter, growth;
    std::string widest;
    std::size_t cases = 0;
    for (const CaseFile& f : *files) {
        Result<Case> c = loadCase(f.path, f.id);
        ASSERT_TRUE(c.ok()) << formatError(c.error());
        ++cases;
        PrecisionProfile unrounded;  // the default profile: llvmpipe's and lavapipe's numbers
        unrounded.filteredValueBits = 0;
        PrecisionProfile rounded = unrounded;
        rounded.filteredValueBits = 8;
        const SceneGeometry g = buildGeometry(*c);
        const BandImage a = renderReference(*c, g, unrounded);
        const BandImage b = renderReference(*c, g, rounded);
        ASSERT_EQ(a.lo.size(), b.lo.size());
        const bool textured = sampled(*c);
        for (std::size_t i = 0; i < a.lo.size(); ++i) {
            if (i % 4 == 3) continue;  // RGB
            ASSERT_LE(b.lo[i], a.lo[i]) << f.id << " value " << i;
            ASSERT_GE(b.hi[i], a.hi[i]) << f.id << " value " << i;
            if (!textured) {
                ASSERT_EQ(a.lo[i], b.lo[i]) << f.id << ": no texture, yet the band moved";
                ASSERT_EQ(a.hi[i], b.hi[i]) << f.id << ": no texture, yet the band moved";
            }
            const double wa = 255.0 * (a.hi[i] - a.lo[i]), wb = 255.0 * (b.hi[i] - b.lo[i]);
            before.add(wa);
            after.add(wb);
            if (a.coverageAmbiguous[i / 4]) continue;
            interiorBefore.add(wa);
            interiorAfter.add(wb);
            if (!textured) continue;
            texturedBefore.add(wa);
            texturedAfter.add(wb);
            if (wb - wa > growth.max) widest = f.id;
            growth.add(wb - wa);
        }
    }
    std::printf(
        "%zu cases, band width in LSB (RGB), without -> with the filtered-value term:\n"
        "  all pixels:             mean %.4f -> %.4f, max %.2f -> %.2f\n"
        "  no edge ambiguity:      mean %.4f -> %.4f, max %.2f -> %.2f\n"
        "  those, textured cases:  mean %.4f -> %.4f, max %.2f -> %.2f\n"
        "  growth there:           mean %.4f, max %.2f (%s)\n",
        cases, before.mean(), after.mean(), before.max, after.max, interiorBefore.mean(),
        interiorAfter.mean(), interiorBefore.max, interiorAfter.max, texturedBefore.mean(),
        texturedAfter.mean(), texturedBefore.max, texturedAfter.max, growth.mean(), growth.max,
        widest.c_str());
    EXPECT_GT(texturedAfter.mean(), texturedBefore.mean());
}

}  // namespace
}  // namespace shadecheck
