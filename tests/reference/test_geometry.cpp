#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <set>
#include <tuple>

#include "geometry.h"

namespace shadecheck {
namespace {

constexpr double kPi = std::numbers::pi;

Case caseWith(Shape shape) {
    Case c;
    Object o;
    o.shape = shape;
    c.objects.push_back(o);
    return c;
}

Vec3d pos(const Vertex& v) {
    return {v.position[0], v.position[1], v.position[2]};
}
Vec3d nrm(const Vertex& v) {
    return {v.normal[0], v.normal[1], v.normal[2]};
}

TEST(Torus, PointAndNormalFollowTheLecture) {
    // Q = P + R2 n expanded by hand: ((R1 + R2 cos psi) cos phi, R2 sin psi,
    // (R1 + R2 cos psi) sin phi).
    Torus t{3.0, 0.75, 8, 6};
    for (double phi : {0.0, 0.3, 2.0, 5.5})
        for (double psi : {0.0, 1.1, 3.0, 4.7}) {
            Vec3d q = torusPoint(t, phi, psi);
            double ring = t.R1 + t.R2 * std::cos(psi);
            EXPECT_NEAR(q.x, ring * std::cos(phi), 1e-12);
            EXPECT_NEAR(q.y, t.R2 * std::sin(psi), 1e-12);
            EXPECT_NEAR(q.z, ring * std::sin(phi), 1e-12);
            Vec3d n = torusNormal(phi, psi);
            EXPECT_NEAR(length(n), 1.0, 1e-12);
            // n is the direction from the tube's center circle to Q.
            Vec3d center{t.R1 * std::cos(phi), 0.0, t.R1 * std::sin(phi)};
            Vec3d d = (q - center) * (1.0 / t.R2);
            EXPECT_NEAR(d.x, n.x, 1e-12);
            EXPECT_NEAR(d.y, n.y, 1e-12);
            EXPECT_NEAR(d.z, n.z, 1e-12);
        }
}

TEST(Torus, MeshIsTheLecturesGridTwoTrianglesPerCell) {
    Torus t{2.0, 0.5, 4, 3};
    SceneGeometry g = buildGeometry(caseWith(t));
    ASSERT_EQ(g.draws.size(), 1u);
    EXPECT_EQ(g.vertices.size(), static_cast<std::size_t>(t.N1 * t.N2 * 2 * 3));
    EXPECT_EQ(g.draws[0].vertexCount, g.vertices.size());

    // Every vertex is Q_ij = Q(2 pi i / N1, 2 pi j / N2) with its normal n_ij, where
    // (i / N1, j / N2) are its texture coordinates.
    std::set<std::pair<int, int>> seen;
    for (const Vertex& v : g.vertices) {
        int i = static_cast<int>(std::lround(static_cast<double>(v.texcoord[0]) * t.N1));
        int j = static_cast<int>(std::lround(static_cast<double>(v.texcoord[1]) * t.N2));
        ASSERT_TRUE(i >= 0 && i <= t.N1 && j >= 0 && j <= t.N2);
        EXPECT_NEAR(static_cast<double>(v.texcoord[0]) * t.N1, i, 1e-5);
        EXPECT_NEAR(static_cast<double>(v.texcoord[1]) * t.N2, j, 1e-5);
        double phi = 2 * kPi * i / t.N1, psi = 2 * kPi * j / t.N2;
        double ring = t.R1 + t.R2 * std::cos(psi);
        Vec3d q{ring * std::cos(phi), t.R2 * std::sin(psi), ring * std::sin(phi)};
        Vec3d n{std::cos(phi) * std::cos(psi), std::sin(psi), std::sin(phi) * std::cos(psi)};
        EXPECT_LT(length(pos(v) - q), 1e-6) << i << " " << j;
        EXPECT_LT(length(nrm(v) - n), 1e-6) << i << " " << j;
        seen.insert({i, j});
    }
    // Every cell (i, j), i < N1, j < N2, contributes its corners: all (N1 + 1) x (N2 + 1)
    // grid points appear.
    EXPECT_EQ(seen.size(), static_cast<std::size_t>((t.N1 + 1) * (t.N2 + 1)));
}

// Each vertex's first copy (SceneGeometry::firstCopy) is an earlier or the same vertex of
// its draw with the same bytes, and a first copy is its own: for every shape.
TEST(Geometry, EachVertexNamesAnEarlierCopyOfItsBytesInItsDraw) {
    Case c;
    for (Shape shape : {Shape{Torus{1.0, 0.4, 12, 8}}, Shape{Sphere{1.0, 8, 6}},
                        Shape{PlaneGrid{{2.0, 1.0}, 3, 2}}, Shape{Quad{}}}) {
        Object o;
        o.shape = shape;
        c.objects.push_back(o);
        c.objects.push_back(o);  // a second object in the same place: its own copies
    }
    const SceneGeometry g = buildGeometry(c);
    ASSERT_EQ(g.firstCopy.size(), g.vertices.size());
    std::size_t copies = 0;
    for (const Draw& d : g.draws)
        for (std::size_t i = d.firstVertex; i < d.firstVertex + d.vertexCount; ++i) {
            const std::size_t first = g.firstCopy[i];
            ASSERT_GE(first, d.firstVertex) << i;
            ASSERT_LE(first, i) << i;
            EXPECT_EQ(g.firstCopy[first], first) << i;
            EXPECT_EQ(std::memcmp(&g.vertices[first], &g.vertices[i], sizeof(Vertex)), 0) << i;
            copies += first != i;
        }
    // Each object's grid points, twice (each object has its own): the torus's 13 x 9, the
    // sphere's 9 x 7 but one point at each pole that only collapsed (dropped) triangles
    // have, the plane's 4 x 3, the quad's 4 corners.
    EXPECT_EQ(g.vertices.size() - copies, 2u * (13 * 9 + (9 * 7 - 2) + 4 * 3 + 4));
}

TEST(Geometry, TrianglesFaceOutwardCounterClockwise) {
    for (Shape s : {Shape{Torus{1.0, 0.3, 12, 8}}, Shape{Sphere{1.5, 10, 6}},
                    Shape{PlaneGrid{{2.0, 3.0}, 3, 2}}, Shape{Quad{}}}) {
        SceneGeometry g = buildGeometry(caseWith(s));
        ASSERT_FALSE(g.vertices.empty());
        for (std::size_t i = 0; i < g.vertices.size(); i += 3) {
            Vec3d a = pos(g.vertices[i]), b = pos(g.vertices[i + 1]), c = pos(g.vertices[i + 2]);
            Vec3d geometric = cross(b - a, c - a);
            Vec3d shading = nrm(g.vertices[i]) + nrm(g.vertices[i + 1]) + nrm(g.vertices[i + 2]);
            EXPECT_GT(dot(geometric, shading), 0.0) << "triangle " << i / 3;
        }
    }
}

TEST(Sphere, VerticesLieOnTheSphereWithRadialNormals) {
    Sphere s{2.5, 12, 7};
    SceneGeometry g = buildGeometry(caseWith(s));
    // Two triangles a cell, one at each pole cell.
    EXPECT_EQ(g.vertices.size(), static_cast<std::size_t>(3 * s.slices * (2 * s.stacks - 2)));
    for (const Vertex& v : g.vertices) {
        EXPECT_NEAR(length(pos(v)), s.radius, 1e-5);
        Vec3d radial = pos(v) * (1.0 / s.radius);
        EXPECT_LT(length(radial - nrm(v)), 1e-5);
    }
}

TEST(Quad, TheCaseChoosesTheDiagonal) {
    auto diagonalOf = [](Diagonal d) {
        Quad q{{2.0, 2.0}, d};
        SceneGeometry g = buildGeometry(caseWith(q));
        EXPECT_EQ(g.vertices.size(), 6u);
        // The two corners both triangles share are the diagonal's ends.
        std::set<std::tuple<float, float>> first, shared;
        for (int i = 0; i < 3; ++i)
            first.insert({g.vertices[i].position[0], g.vertices[i].position[1]});
        for (int i = 3; i < 6; ++i) {
            std::tuple<float, float> p{g.vertices[i].position[0], g.vertices[i].position[1]};
            if (first.count(p)) shared.insert(p);
        }
        return shared;
    };
    using P = std::tuple<float, float>;
    EXPECT_EQ(diagonalOf(Diagonal::bottomLeftToTopRight), (std::set<P>{{-1.f, -1.f}, {1.f, 1.f}}));
    EXPECT_EQ(diagonalOf(Diagonal::topLeftToBottomRight), (std::set<P>{{-1.f, 1.f}, {1.f, -1.f}}));
}

TEST(Geometry, ObjectTransformIsTranslateRotateScale) {
    Case c = caseWith(Quad{{2.0, 2.0}, Diagonal::bottomLeftToTopRight});
    c.objects[0].transform.scale = {2.0, 1.0, 1.0};
    c.objects[0].transform.rotateDegrees = 90.0;
    c.objects[0].transform.rotateAxis = {0.0, 0.0, 1.0};
    c.objects[0].transform.translate = {10.0, 0.0, 0.0};
    c.objects[0].color = {0.1, 0.2, 0.3, 0.4};
    SceneGeometry g = buildGeometry(c);
    // The bottom-left corner (-1, -1): scaled (-2, -1), rotated by 90 degrees (1, -2),
    // translated (11, -2).
    EXPECT_NEAR(g.vertices[0].position[0], 11.0, 1e-6);
    EXPECT_NEAR(g.vertices[0].position[1], -2.0, 1e-6);
    EXPECT_NEAR(g.vertices[0].normal[2], 1.0, 1e-6);
    EXPECT_FLOAT_EQ(g.vertices[0].color[3], 0.4f);
}

TEST(Geometry, PlaneGridHasTwoTrianglesPerCell) {
    SceneGeometry g = buildGeometry(caseWith(PlaneGrid{{4.0, 2.0}, 5, 3}));
    EXPECT_EQ(g.vertices.size(), 5u * 3u * 6u);
    for (const Vertex& v : g.vertices) {
        EXPECT_LE(std::abs(v.position[0]), 2.0f);
        EXPECT_LE(std::abs(v.position[1]), 1.0f);
        EXPECT_EQ(v.position[2], 0.0f);
    }
}

}  // namespace
}  // namespace shadecheck
