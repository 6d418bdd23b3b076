// renderNominal, the reference's nominal image without the band's work, draws every case of
// the catalogue exactly as the full reference's nominal image does: for both provoking-vertex
// conventions (flat shading takes one or the other), each case drawn flat, Gouraud and Phong
// shaded, since the vertex stage without bands and the nominal pass alone share no code path
// with the band that could hide a difference; and that both give, at a grid of pixels, what
// the fragment stage gives for the fragment that wrote the pixel, as the trace evaluates it.
#include <gtest/gtest.h>

#include "case_loader.h"
#include "case_parser.h"
#include "geometry.h"
#include "image.h"
#include "pipeline.h"
#include "trace.h"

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

// The rasterizer's shortcuts (a flat, untextured triangle evaluated once, a smooth,
// untextured fragment's color taken straight from its vertices, the nominal image alone
// interpolating only what it reads) give what the fragment stage gives: at a grid of pixels
// of every case, flat, Gouraud and Phong shaded, the nominal value is the fragment stage's
// value for the last fragment that wrote it, as the trace evaluates it from that fragment's
// every interpolated input (trace.cpp, which takes no shortcut).
TEST(NominalImage, EachPixelIsTheFragmentStagesValueForItsLastFragment) {
    Result<std::vector<CaseFile>> files =
        findCaseFiles(std::string(SHADECHECK_SOURCE_DIR) + "/cases");
    ASSERT_TRUE(files.ok()) << formatError(files.error());
    constexpr int kGrid = 3;  // kGrid x kGrid pixels a case and model
    std::size_t written = 0, smooth = 0;
    for (const CaseFile& f : *files) {
        Result<Case> c = loadCase(f.path, f.id);
        ASSERT_TRUE(c.ok()) << formatError(c.error());
        if (!c->perturbations.empty()) continue;  // the trace draws the perturbed reference
        const SceneGeometry g = buildGeometry(*c);
        for (ShadeModel model : {ShadeModel::flat, ShadeModel::smooth, ShadeModel::phong}) {
            Case v = *c;
            v.render.shadeModel = model;
            const Image alone = renderNominal(v, g, PrecisionProfile{});
            const BandImage full = renderReference(v, g, PrecisionProfile{});
            for (int j = 0; j < kGrid; ++j)
                for (int i = 0; i < kGrid; ++i) {
                    const int x = (2 * i + 1) * v.width / (2 * kGrid);
                    const int y = (2 * j + 1) * v.height / (2 * kGrid);
                    Result<PixelTrace> t = tracePixel(v, g, PrecisionProfile{}, x, y);
                    ASSERT_TRUE(t.ok()) << f.id;
                    const FragmentExplanation* last = nullptr;
                    for (const FragmentExplanation& e : t->fragments)
                        if (e.raster.nominal) last = &e;
                    if (!last) continue;
                    const std::size_t p = full.index(x, y);
                    for (int ch = 0; ch < 4; ++ch) {
                        const double value = last->stages.nominal.sum[ch];
                        EXPECT_EQ(full.nominal[p * 4 + ch], static_cast<float>(value))
                            << f.id << " " << x << "," << y;
                        EXPECT_EQ(alone.pixel(x, y)[ch], toUnorm8(static_cast<float>(value)))
                            << f.id << " " << x << "," << y;
                    }
                    ++written;
                    smooth += model == ShadeModel::smooth && !v.objects.empty() &&
                              !v.objects[last->raster.objectIndex].texture;
                }
        }
    }
    EXPECT_GT(written, 1800u);  // 1926 of the 9 pixels x 3 models of each case
    EXPECT_GT(smooth, 400u);    // 444: the smooth, untextured shortcut is among them
}

}  // namespace
}  // namespace shadecheck
