// renderNominal, the reference's nominal image without the band's work, draws every case of
// the catalogue exactly as the full reference's nominal image does: for both provoking-vertex
// conventions (flat shading takes one or the other), each case drawn flat, Gouraud and Phong
// shaded, since the vertex stage without bands and the nominal pass alone share no code path
// with the band that could hide a difference; and that both give, at a grid of pixels, what
// the fragment stage gives for the fragment that wrote the pixel, as the trace evaluates it.
#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>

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

// How many traced pixels a grid checked, and how many of them took each shortcut.
struct Checked {
    std::size_t written = 0;          // pixels some fragment wrote
    std::size_t smooth = 0;           // ... smooth shaded, untextured
    std::size_t fromVertexColor = 0;  // ... flat or smooth, textured
};

// At a grid x grid of pixels of every case (`textured`: of every case with a texture), drawn
// with each of `models`, the nominal value is the fragment stage's value for the last
// fragment that wrote it, as the trace evaluates it from that fragment's every interpolated
// input (trace.cpp, which takes no shortcut).
Checked checkTracedGrid(int grid, std::initializer_list<ShadeModel> models, bool textured) {
    Checked out;
    Result<std::vector<CaseFile>> files =
        findCaseFiles(std::string(SHADECHECK_SOURCE_DIR) + "/cases");
    EXPECT_TRUE(files.ok()) << formatError(files.error());
    if (!files.ok()) return out;
    for (const CaseFile& f : *files) {
        Result<Case> c = loadCase(f.path, f.id);
        EXPECT_TRUE(c.ok()) << formatError(c.error());
        if (!c.ok()) continue;
        if (!c->perturbations.empty()) continue;  // the trace draws the perturbed reference
        auto hasTexture = [](const Object& o) { return o.texture.has_value(); };
        if (textured && std::none_of(c->objects.begin(), c->objects.end(), hasTexture)) continue;
        const SceneGeometry g = buildGeometry(*c);
        for (ShadeModel model : models) {
            Case v = *c;
            v.render.shadeModel = model;
            const Image alone = renderNominal(v, g, PrecisionProfile{});
            const BandImage full = renderReference(v, g, PrecisionProfile{});
            for (int j = 0; j < grid; ++j)
                for (int i = 0; i < grid; ++i) {
                    const int x = (2 * i + 1) * v.width / (2 * grid);
                    const int y = (2 * j + 1) * v.height / (2 * grid);
                    Result<PixelTrace> t = tracePixel(v, g, PrecisionProfile{}, x, y);
                    EXPECT_TRUE(t.ok()) << f.id;
                    if (!t.ok()) continue;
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
                    ++out.written;
                    const bool texture = v.objects[last->raster.objectIndex].texture.has_value();
                    out.smooth += model == ShadeModel::smooth && !texture;
                    out.fromVertexColor += model != ShadeModel::phong && texture;
                }
        }
    }
    return out;
}

// The rasterizer's shortcuts (a flat, untextured triangle evaluated once, a fragment's color
// taken straight from its vertex color and texture coordinates, the nominal image alone
// interpolating only what it reads) give what the fragment stage gives, flat, Gouraud and
// Phong shaded.
TEST(NominalImage, EachPixelIsTheFragmentStagesValueForItsLastFragment) {
    const Checked c =
        checkTracedGrid(3, {ShadeModel::flat, ShadeModel::smooth, ShadeModel::phong}, false);
    EXPECT_GT(c.written, 1800u);  // 1926 of the 9 pixels x 3 models of each case
    EXPECT_GT(c.smooth, 400u);    // 444: the smooth, untextured shortcut is among them
}

// The same at a finer grid of the textured cases, flat and Gouraud shaded, where the color
// comes from the vertex color and the texture coordinates alone: a 3 x 3 grid can miss the
// texel a wrong coordinate takes (screen-linear ones, for one).
TEST(NominalImage, EachTexturedPixelIsTheFragmentStagesValueForItsLastFragment) {
    const Checked c = checkTracedGrid(6, {ShadeModel::flat, ShadeModel::smooth}, true);
    EXPECT_GT(c.fromVertexColor, 1500u);  // 1544
}

}  // namespace
}  // namespace shadecheck
