// The conventions docs/cases.md states ("Conventions"), read off the generated vertices and
// texels: texcoords (0, 0) at the bottom left of quads and planes, plane cells split along the
// bottom-left/top-right diagonal, the vertex order inside each triangle (GL's provoking vertex
// is the last), and the checker's i along s. The expected vertices are written out here.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "geometry.h"
#include "texture.h"

namespace shadecheck {
namespace {

// A vertex as (x, y, s, t); z is 0 and the normal +z for quads and planes.
using Corner = std::array<double, 4>;

std::vector<Corner> corners(const Shape& shape) {
    Case c;
    Object o;
    o.shape = shape;
    c.objects.push_back(o);
    std::vector<Corner> out;
    for (const Vertex& v : buildGeometry(c).vertices) {
        EXPECT_EQ(v.position[2], 0.0f);
        EXPECT_EQ(v.normal[2], 1.0f);
        out.push_back({v.position[0], v.position[1], v.texcoord[0], v.texcoord[1]});
    }
    return out;
}

// Twice the signed area of each triangle in the xy plane: > 0 is counter-clockwise seen from
// +z, the side the normal points to (GL's front face).
void expectCounterClockwise(const std::vector<Corner>& v) {
    for (std::size_t k = 0; k + 2 < v.size(); k += 3) {
        const double area = (v[k + 1][0] - v[k][0]) * (v[k + 2][1] - v[k][1]) -
                            (v[k + 2][0] - v[k][0]) * (v[k + 1][1] - v[k][1]);
        EXPECT_GT(area, 0.0) << "triangle " << k / 3;
    }
}

// A 2 x 2 quad split bl-tr: triangles (bl, br, tr) and (bl, tr, tl); texcoords (0, 0) at the
// bottom left (-1, -1), (1, 1) at the top right. GL's provoking vertex, the last, is tr for the
// first triangle and tl for the second; Vulkan's first is bl for both.
TEST(Conventions, QuadBottomLeftToTopRight) {
    const std::vector<Corner> expected = {{-1, -1, 0, 0}, {1, -1, 1, 0}, {1, 1, 1, 1},
                                          {-1, -1, 0, 0}, {1, 1, 1, 1},  {-1, 1, 0, 1}};
    const std::vector<Corner> v = corners(Quad{{2.0, 2.0}, Diagonal::bottomLeftToTopRight});
    EXPECT_EQ(v, expected);
    expectCounterClockwise(v);
}

// Split tl-br: (bl, br, tl) and (br, tr, tl); the last vertex of both is tl.
TEST(Conventions, QuadTopLeftToBottomRight) {
    const std::vector<Corner> expected = {{-1, -1, 0, 0}, {1, -1, 1, 0}, {-1, 1, 0, 1},
                                          {1, -1, 1, 0},  {1, 1, 1, 1},  {-1, 1, 0, 1}};
    const std::vector<Corner> v = corners(Quad{{2.0, 2.0}, Diagonal::topLeftToBottomRight});
    EXPECT_EQ(v, expected);
    expectCounterClockwise(v);
}

// A 4 x 2 plane of 2 x 1 cells: cell (i, j) spans x in [-2 + 2 i, 2 i], y in [-1, 1], texcoords
// (i / 2, j) at its bottom left; cells in order of i (then j), each split along its
// bottom-left/top-right diagonal into (p00, p10, p11) and (p00, p11, p01).
TEST(Conventions, PlaneCellsSplitBottomLeftToTopRight) {
    const std::vector<Corner> expected = {{-2, -1, 0, 0},  {0, -1, 0.5, 0}, {0, 1, 0.5, 1},
                                          {-2, -1, 0, 0},  {0, 1, 0.5, 1},  {-2, 1, 0, 1},
                                          {0, -1, 0.5, 0}, {2, -1, 1, 0},   {2, 1, 1, 1},
                                          {0, -1, 0.5, 0}, {2, 1, 1, 1},    {0, 1, 0.5, 1}};
    const std::vector<Corner> v = corners(PlaneGrid{{4.0, 2.0}, 2, 1});
    EXPECT_EQ(v, expected);
    expectCounterClockwise(v);
}

// The checker's i is the texel column, which runs along s: a 4 x 1 checker of 2 x 1 squares
// is color0, color0, color1, color1 from s = 0, and NEAREST at s = 0.1 and 0.9 takes the first
// and the last column. The gradient's weight of the right corners at column i is i / (W - 1).
TEST(Conventions, CheckerIRunsAlongSAndGradientWeightsAreIOverWMinusOne) {
    Texture tex;
    tex.width = 4;
    tex.height = 1;
    tex.format = TexelFormat::rgb;
    tex.minFilter = tex.magFilter = TextureFilter::nearest;
    tex.source = CheckerImage{2, 1, {0.0, 0.0, 0.0, 1.0}, {1.0, 1.0, 1.0, 1.0}};
    tex.image = generateTexels(tex);
    const std::vector<std::uint8_t> row = {0, 0, 0, 0, 0, 0, 255, 255, 255, 255, 255, 255};
    EXPECT_EQ(tex.image.texels, row);
    EXPECT_EQ(sampleTexture(tex, 0.1, 0.5, 0.5)[0], 0.0);
    EXPECT_EQ(sampleTexture(tex, 0.9, 0.5, 0.5)[0], 1.0);

    GradientImage g;
    g.bottomLeft = g.topLeft = {0.0, 0.0, 0.0, 1.0};
    g.bottomRight = g.topRight = {1.0, 1.0, 1.0, 1.0};
    tex.source = g;
    tex.width = 6;  // 255 i / 5 = 0, 51, 102, 153, 204, 255
    const TexelImage gradient = generateTexels(tex);
    ASSERT_EQ(gradient.texels.size(), 18u);
    for (int i = 0; i < 6; ++i) EXPECT_EQ(gradient.texels[3 * i], 51 * i) << i;
}

}  // namespace
}  // namespace shadecheck
