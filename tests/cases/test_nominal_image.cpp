// renderNominal, the reference's nominal image without the band's work, draws every case of
// the catalogue exactly as the full reference's nominal image does: for both provoking-vertex
// conventions (flat shading takes one or the other), each case drawn flat, Gouraud and Phong
// shaded, since the vertex stage without bands and the nominal pass alone share no code path
// with the band that could hide a difference.
#include <gtest/gtest.h>

#include "case_loader.h"
#include "case_parser.h"
#include "geometry.h"
#include "pipeline.h"

namespace shadecheck {
namespace {

std::size_t differingPixels(const Image& a, const Image& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.rgba.size(); i += 4)
        n += !std::equal(&a.rgba[i], &a.rgba[i] + 4, &b.rgba[i]);
    return n;
}

TEST(NominalImage, IsTheFullReferencesNominalImageForEveryCase) {
    Result<std::vector<CaseFile>> files =
        findCaseFiles(std::string(SHADECHECK_SOURCE_DIR) + "/cases");
    ASSERT_TRUE(files.ok()) << formatError(files.error());
    std::size_t drawn = 0;
    for (const CaseFile& f : *files) {
        Result<Case> c = loadCase(f.path, f.id);
        ASSERT_TRUE(c.ok()) << formatError(c.error());
        const SceneGeometry g = buildGeometry(*c);
        for (ShadeModel model : {ShadeModel::flat, ShadeModel::smooth, ShadeModel::phong}) {
            Case v = *c;
            v.render.shadeModel = model;
            for (auto provoking : {PrecisionProfile::ProvokingVertex::last,
                                   PrecisionProfile::ProvokingVertex::first}) {
                PrecisionProfile p;
                p.provokingVertex = provoking;
                const Image alone = renderNominal(v, g, p);
                const Image full = renderReference(v, g, p).nominalImage();
                ASSERT_EQ(alone.width, full.width) << f.id;
                ASSERT_EQ(alone.height, full.height) << f.id;
                EXPECT_EQ(differingPixels(alone, full), 0u) << f.id;
                ++drawn;
                if (model != ShadeModel::flat) break;  // the convention matters to flat only
            }
        }
    }
    EXPECT_EQ(drawn, 4 * files->size());
}

// Smooth and Phong shaded, the nominal image does not depend on the precision profile (only
// flat shading's provoking vertex does): a run takes a Gouraud or Phong case's view from its
// band's nominal image, whatever profile the band was drawn at (case_run.cpp).
TEST(NominalImage, SmoothAndPhongDoNotDependOnTheProfile) {
    Result<std::vector<CaseFile>> files =
        findCaseFiles(std::string(SHADECHECK_SOURCE_DIR) + "/cases");
    ASSERT_TRUE(files.ok()) << formatError(files.error());
    PrecisionProfile coarse;
    coarse.subpixelBits = 2;
    coarse.subtexelBits = 2;
    coarse.filteredValueBits = 0;
    coarse.colorBits = 5;
    coarse.relativeError = 1e-3;
    coarse.provokingVertex = PrecisionProfile::ProvokingVertex::first;
    std::size_t drawn = 0;
    for (const CaseFile& f : *files) {
        Result<Case> c = loadCase(f.path, f.id);
        ASSERT_TRUE(c.ok()) << formatError(c.error());
        const SceneGeometry g = buildGeometry(*c);
        for (ShadeModel model : {ShadeModel::smooth, ShadeModel::phong}) {
            Case v = *c;
            v.render.shadeModel = model;
            const Image atDefault = renderNominal(v, g, PrecisionProfile{});
            const Image atCoarse = renderReference(v, g, coarse).nominalImage();
            EXPECT_EQ(differingPixels(atDefault, atCoarse), 0u) << f.id;
            ++drawn;
        }
    }
    EXPECT_EQ(drawn, 2 * files->size());
}

}  // namespace
}  // namespace shadecheck
