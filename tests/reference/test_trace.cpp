#include <gtest/gtest.h>

#include "scenes.h"

#include <cmath>

#include "pipeline.h"
#include "texture.h"
#include "trace.h"
#include "trace_text.h"

namespace shadecheck {
namespace {

using test::orthoCase;
using test::quad;

PixelTrace traceOf(const Case& c, int x, int y) {
    Result<PixelTrace> t = tracePixel(c, buildGeometry(c), PrecisionProfile{}, x, y);
    EXPECT_TRUE(t.ok());
    return *t;
}

bool contains(const Interval& band, double v) {
    return band.lo <= v && v <= band.hi;
}

// The window position of the quad's corner (X, Y) in [-1, 1]^2 on a w x h image (the ortho
// camera of orthoCase: the view volume fills the viewport).
bool isCorner(const Vec4d& window, int w, int h) {
    auto near = [](double a, double b) { return std::abs(a - b) < 1e-9; };
    return (near(window.x, 0) || near(window.x, w)) && (near(window.y, 0) || near(window.y, h));
}

// Quad, flat shading, light 0 directional from (0.6, 0, 0.8) in eye space: n . VP = 0.8, so
// c_pri = a_cm a_cs + (n . VP) d_cm d_cl = 0.04 + 0.8 d_cm (GL 2.1 section 2.14.1).
TEST(Trace, LitFlatTriangleTermByTerm) {
    Case c = orthoCase(16, 16);
    c.render.lighting = true;
    c.render.shadeModel = ShadeModel::flat;
    Light l = Light::defaults(0);
    l.position = {0.6, 0, 0.8, 0};
    c.lights.push_back(l);
    Object o = quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1});
    o.material.diffuse = {0.5, 0.25, 1.0, 1.0};
    c.objects.push_back(o);
    const double expected[3] = {0.04 + 0.8 * 0.5, 0.04 + 0.8 * 0.25, 0.04 + 0.8 * 1.0};

    // Report pixel (3, 12): GL window pixel (3, 3), center (3.5, 3.5), on the quad's diagonal
    // x = y, so both triangles may cover it; (3, 2) is GL (3, 13), far from every edge.
    PixelTrace t = traceOf(c, 3, 2);
    EXPECT_EQ(t.raster.x, 3);
    EXPECT_EQ(t.raster.y, 13);
    ASSERT_EQ(t.fragments.size(), 1u);
    const FragmentExplanation& f = t.fragments[0];
    EXPECT_TRUE(f.raster.surelyCovers);
    EXPECT_TRUE(f.raster.nominal);
    EXPECT_TRUE(f.raster.visible);
    // The triangle's window vertices are quad corners; the barycentrics weigh them to the
    // center, and with w = 1 the perspective-correct weights equal them (equation 3.8).
    double px = 0, py = 0, sum = 0;
    for (std::size_t k = 0; k < 3; ++k) {
        EXPECT_TRUE(isCorner(f.raster.window[k], 16, 16));
        px += f.raster.barycentric[k] * f.raster.window[k].x;
        py += f.raster.barycentric[k] * f.raster.window[k].y;
        sum += f.raster.barycentric[k];
        EXPECT_NEAR(f.raster.f.weights[k], f.raster.barycentric[k], 1e-12);
        EXPECT_GE(f.raster.barycentric[k], 0.0);
    }
    EXPECT_NEAR(px, 3.5, 1e-12);
    EXPECT_NEAR(py, 13.5, 1e-12);
    EXPECT_NEAR(sum, 1.0, 1e-12);

    for (const VertexTrace& v : f.vertices) {
        ASSERT_TRUE(v.lit);
        ASSERT_EQ(v.terms.lights.size(), 1u);
        const LightTerms<double>& n = v.terms.lights[0];
        const LightTerms<Interval>& b = v.termsBand.lights[0];
        EXPECT_NEAR(n.nDotL, 0.8, 1e-12);
        EXPECT_TRUE(contains(b.nDotL, 0.8));
        EXPECT_NEAR(n.attenuation, 1.0, 0.0);
        EXPECT_NEAR(n.spot, 1.0, 0.0);
        EXPECT_NEAR(v.terms.globalAmbient.x, 0.04, 1e-15);
        EXPECT_NEAR(n.diffuse.x, 0.4, 1e-12);
        EXPECT_NEAR(n.diffuse.y, 0.2, 1e-12);
        EXPECT_NEAR(n.specular.x, 0.0, 0.0);  // s_cm is 0 by default
        for (int ch = 0; ch < 3; ++ch) {
            EXPECT_NEAR(v.shade[ch].value, expected[ch], 1e-12);
            EXPECT_LE(v.shade[ch].band.lo, expected[ch]);
            EXPECT_GE(v.shade[ch].band.hi, expected[ch]);
        }
    }
    for (int ch = 0; ch < 3; ++ch) {
        EXPECT_NEAR(f.stages.nominal.sum[ch], expected[ch], 1e-12);
        EXPECT_NEAR(t.raster.nominal[ch], expected[ch], 1e-6);  // stored as float
        EXPECT_LE(t.raster.lo[ch], expected[ch]);
        EXPECT_GE(t.raster.hi[ch], expected[ch]);
    }

    // On the diagonal both triangles may cover the center, and exactly one writes it.
    PixelTrace edge = traceOf(c, 3, 12);
    ASSERT_EQ(edge.fragments.size(), 2u);
    EXPECT_NE(edge.fragments[0].raster.nominal, edge.fragments[1].raster.nominal);
    EXPECT_NEAR(std::min(std::abs(edge.fragments[0].raster.edgeDistance[0]),
                         std::min(std::abs(edge.fragments[0].raster.edgeDistance[1]),
                                  std::abs(edge.fragments[0].raster.edgeDistance[2]))),
                0.0, 1e-12);
}

// A 2 x 2 gradient (texels 0 or 255: exact) magnified on a 16 x 16 quad with LINEAR.
// Quad texcoords run from (0, 0) at the bottom left, so at GL window pixel (5, 9):
// s = 5.5 / 16, t = 9.5 / 16, u = 2 s = 0.6875, v = 2 t = 1.1875, alpha = frac(u - 1/2) =
// 0.1875, beta = frac(v - 1/2) = 0.6875, texels i0 = j0 = 0 (GL 2.1 section 3.8.8).
TEST(Trace, TexturedQuadLinearTexelsAndWeights) {
    Case c = orthoCase(16, 16);
    Object o = quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1});
    Texture tex;
    GradientImage g;
    g.bottomLeft = {0, 0, 0, 1};
    g.bottomRight = {1, 0, 0, 1};
    g.topLeft = {0, 1, 0, 1};
    g.topRight = {1, 1, 1, 1};
    tex.source = g;
    tex.width = tex.height = 2;
    tex.magFilter = TextureFilter::linear;
    tex.image = generateTexels(tex);
    o.texture = tex;
    c.objects.push_back(o);

    PixelTrace t = traceOf(c, 5, 15 - 9);
    ASSERT_EQ(t.fragments.size(), 1u);
    const FragmentTrace& s = t.fragments[0].stages;
    ASSERT_TRUE(s.texture.has_value());
    const TextureTrace& tr = *s.texture;
    EXPECT_NEAR(tr.s, 5.5 / 16, 1e-12);
    EXPECT_NEAR(tr.t, 9.5 / 16, 1e-12);
    EXPECT_NEAR(tr.rho, 2.0 / 16, 1e-12);
    EXPECT_EQ(tr.taps.filter, TextureFilter::linear);
    const double a = 0.1875, b = 0.6875;
    EXPECT_NEAR(tr.taps.alpha, a, 1e-12);
    EXPECT_NEAR(tr.taps.beta, b, 1e-12);
    ASSERT_EQ(tr.taps.taps().size(), 4u);
    const int ij[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
    const double w[4] = {(1 - a) * (1 - b), a * (1 - b), (1 - a) * b, a * b};
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(tr.taps.taps()[k].i, ij[k][0]);
        EXPECT_EQ(tr.taps.taps()[k].j, ij[k][1]);
        EXPECT_NEAR(tr.taps.taps()[k].weight, w[k], 1e-12);
    }
    // R is 1 at i = 1, G at j = 1, B only at (1, 1): the sample is (alpha, beta, alpha beta).
    const double expected[3] = {a, b, a * b};
    for (int ch = 0; ch < 3; ++ch) {
        EXPECT_NEAR(tr.value[ch], expected[ch], 1e-12);
        EXPECT_LE(tr.band.lo[ch], expected[ch]);
        EXPECT_GE(tr.band.hi[ch], expected[ch]);
        EXPECT_NEAR(s.nominal.textured[ch], expected[ch], 1e-12);  // MODULATE by white
        EXPECT_NEAR(t.raster.nominal[ch], expected[ch], 1e-6);
    }
}

// A spotlight at the eye, pointing down -z, cutoff 45, exponent 2, over a quad at eye depth
// -2: every corner (+-1, +-1, -2) sees the light along d = (-+1, -+1, 2) / sqrt(6), so
// spot = (2 / sqrt 6)^2 = 2/3 (inside the cone: acos(2 / sqrt 6) = 35.3 degrees), n . VP =
// 2 / sqrt 6, and c_pri = 0.04 + 0.8 (2 / sqrt 6) (2/3) (GL 2.1 equations 2.4, 2.5).
TEST(Trace, SpotlightFactorAtEachVertex) {
    Case c = orthoCase(8, 8);
    c.render.lighting = true;
    Light l = Light::defaults(0);
    l.position = {0, 0, 0, 1};
    l.spotDirection = {0, 0, -1};
    l.spotCutoff = 45;
    l.spotExponent = 2;
    c.lights.push_back(l);
    c.objects.push_back(quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1}));
    const double cosine = 2.0 / std::sqrt(6.0);
    const double expected = 0.04 + 0.8 * cosine * (cosine * cosine);

    PixelTrace t = traceOf(c, 1, 1);
    ASSERT_EQ(t.fragments.size(), 1u);
    for (const VertexTrace& v : t.fragments[0].vertices) {
        ASSERT_EQ(v.terms.lights.size(), 1u);
        EXPECT_NEAR(std::abs(v.eye.p.x), 1.0, 1e-6);
        EXPECT_NEAR(v.eye.p.z, -2.0, 1e-6);
        const LightTerms<double>& n = v.terms.lights[0];
        EXPECT_NEAR(n.spot, cosine * cosine, 1e-6);
        EXPECT_TRUE(contains(v.termsBand.lights[0].spot, cosine * cosine));
        EXPECT_NEAR(n.nDotL, cosine, 1e-6);
        EXPECT_NEAR(n.attenuation, 1.0, 0.0);
        EXPECT_NEAR(v.shade[0].value, expected, 1e-6);
    }
    EXPECT_NEAR(t.fragments[0].stages.nominal.sum[0], expected, 1e-6);
    // The text names the stages by the specification's sections.
    std::string text = traceText(t, nullptr);
    for (const char* s : {"(2.4)", "(2.5)", "(3.5.1)", "equation 3.8", "(3.9)", "cutoff 45"})
        EXPECT_NE(text.find(s), std::string::npos) << s;
}

// The trace is the reference: at every pixel, coverage-ambiguous ones included, its value
// and band are renderReference's.
TEST(Trace, EveryPixelMatchesRenderReference) {
    Case c = orthoCase(12, 12);
    c.render.lighting = true;
    c.render.depthTest = true;
    Light l = Light::defaults(0);
    l.position = {0.3, 0.4, 1, 0};
    c.lights.push_back(l);
    Object a = quad({1.3, 1.1}, {-0.2, 0.1, 0}, {1, 1, 1, 1});
    a.transform.rotateDegrees = 20;
    Object b = quad({1.2, 1.4}, {0.3, -0.2, 0.5}, {1, 1, 1, 1});
    b.material.diffuse = {0.2, 0.9, 0.4, 1};
    c.objects = {a, b};
    SceneGeometry g = buildGeometry(c);
    PrecisionProfile coarse;
    coarse.subpixelBits = 2;  // edges within 1/4 pixel: many coverage-ambiguous pixels
    BandImage band = renderReference(c, g, coarse);
    int overlapping = 0, ambiguous = 0;
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) {
            Result<PixelTrace> t = tracePixel(c, g, coarse, x, y);
            ASSERT_TRUE(t.ok());
            const std::size_t p = band.index(x, y);
            for (int ch = 0; ch < 4; ++ch) {
                EXPECT_EQ(t->raster.nominal[ch], band.nominal[p * 4 + ch]) << x << "," << y;
                EXPECT_EQ(t->raster.lo[ch], band.lo[p * 4 + ch]) << x << "," << y;
                EXPECT_EQ(t->raster.hi[ch], band.hi[p * 4 + ch]) << x << "," << y;
            }
            EXPECT_EQ(t->raster.widest, band.widest[p]);
            overlapping += t->fragments.size() >= 2;
            ambiguous += t->raster.coverageAmbiguous;
        }
    EXPECT_GT(overlapping, 10);  // the scene has overlaps and edges to test
    EXPECT_GT(ambiguous, 10);
}

TEST(Trace, PixelOutsideTheImageIsAnError) {
    Case c = orthoCase(8, 4);
    c.objects.push_back(quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1}));
    SceneGeometry g = buildGeometry(c);
    EXPECT_FALSE(tracePixel(c, g, PrecisionProfile{}, 8, 0).ok());
    EXPECT_FALSE(tracePixel(c, g, PrecisionProfile{}, 0, 4).ok());
    EXPECT_FALSE(tracePixel(c, g, PrecisionProfile{}, -1, 0).ok());
    EXPECT_TRUE(tracePixel(c, g, PrecisionProfile{}, 7, 3).ok());
}

}  // namespace
}  // namespace shadecheck
