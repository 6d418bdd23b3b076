#include "geometry.h"

#include <cmath>
#include <numbers>

namespace shadecheck {

namespace {

struct SurfacePoint {
    Vec3d position;
    Vec3d normal;
    Vec2d texcoord;
};

// Appends triangles in object space, transforming them into world space, and each vertex's
// first copy (SceneGeometry::firstCopy).
class MeshWriter {
  public:
    MeshWriter(const Object& object, SceneGeometry& out)
        : worldFromObject_(object.transform.worldFromObject()),
          normalFromObject_(normalMatrix(worldFromObject_)),
          color_(object.color),
          texcoordScale_(object.texcoordScale),
          texcoordOffset_(object.texcoordOffset),
          out_(out) {}

    // Surface points that triangles share, each one's vertex made once.
    class Points {
      public:
        Points(const MeshWriter& mesh, std::size_t count) : mesh_(mesh) {
            at_.reserve(count);
            vertices_.reserve(count);
            emittedAt_.reserve(count);
        }
        void add(const SurfacePoint& p) {
            at_.push_back(p);
            vertices_.push_back(mesh_.vertex(p));
            emittedAt_.push_back(kNone);
        }
        const SurfacePoint& operator[](std::size_t k) const { return at_[k]; }

      private:
        friend class MeshWriter;
        static constexpr std::uint32_t kNone = ~std::uint32_t{0};
        const MeshWriter& mesh_;
        std::vector<SurfacePoint> at_;
        std::vector<Vertex> vertices_;
        std::vector<std::uint32_t> emittedAt_;  // where each one's first copy went
    };

    // The triangle of points a, b, c in this order (GL's provoking vertex is c). Degenerate
    // triangles, as at a sphere's poles, are dropped.
    void triangle(Points& points, std::size_t a, std::size_t b, std::size_t c) {
        if (length(cross(points[b].position - points[a].position,
                         points[c].position - points[a].position)) == 0.0)
            return;
        for (std::size_t k : {a, b, c}) {
            std::uint32_t& first = points.emittedAt_[k];
            if (first == Points::kNone) first = static_cast<std::uint32_t>(out_.vertices.size());
            out_.firstCopy.push_back(first);
            out_.vertices.push_back(points.vertices_[k]);
        }
    }
    void reserve(std::size_t triangles) {
        out_.vertices.reserve(out_.vertices.size() + 3 * triangles);
        out_.firstCopy.reserve(out_.vertices.capacity());
    }

    // A point's vertex in world space, as the float inputs GL takes.
    Vertex vertex(const SurfacePoint& p) const {
        Vec3d pw = transformPoint(worldFromObject_, p.position);
        Vec3d nw = normalize(transformDirection(normalFromObject_, p.normal));
        auto f = [](double v) { return static_cast<float>(v); };
        return Vertex{{f(pw.x), f(pw.y), f(pw.z)},
                      {f(nw.x), f(nw.y), f(nw.z)},
                      {f(texcoordOffset_.x + texcoordScale_.x * p.texcoord.x),
                       f(texcoordOffset_.y + texcoordScale_.y * p.texcoord.y)},
                      {f(color_.x), f(color_.y), f(color_.z), f(color_.w)}};
    }

  private:
    glm::dmat4 worldFromObject_;
    glm::dmat3 normalFromObject_;
    Vec4d color_;
    Vec2d texcoordScale_;
    Vec2d texcoordOffset_;
    SceneGeometry& out_;
};

// A parametric surface sampled on a (nu + 1) x (nv + 1) grid, two triangles per cell split
// along the (i, j)-(i+1, j+1) diagonal, each wound counter-clockwise seen from the side the
// normals point to (GL's front face).
template <class Surface>
void grid(MeshWriter& mesh, int nu, int nv, Surface surface) {
    // Each grid point and its vertex once: a point is in up to six triangles.
    const std::size_t row = static_cast<std::size_t>(nv) + 1;
    MeshWriter::Points points(mesh, (static_cast<std::size_t>(nu) + 1) * row);
    for (int i = 0; i <= nu; ++i)
        for (int j = 0; j <= nv; ++j) points.add(surface(i, j));
    auto index = [&](int i, int j) {
        return static_cast<std::size_t>(i) * row + static_cast<std::size_t>(j);
    };
    mesh.reserve(2 * static_cast<std::size_t>(nu) * static_cast<std::size_t>(nv));
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const std::size_t k00 = index(i, j), k10 = index(i + 1, j), k11 = index(i + 1, j + 1),
                              k01 = index(i, j + 1);
            const SurfacePoint &p00 = points[k00], &p10 = points[k10], &p11 = points[k11],
                               &p01 = points[k01];
            auto triangle = [&](std::size_t a, std::size_t b, std::size_t c) {
                mesh.triangle(points, a, b, c);
            };
            // The cell's orientation from its diagonals: robust where an edge collapses, as
            // at a sphere's pole.
            Vec3d geometric = cross(p11.position - p00.position, p01.position - p10.position);
            Vec3d shading = p00.normal + p10.normal + p11.normal + p01.normal;
            if (dot(geometric, shading) >= 0.0) {
                triangle(k00, k10, k11);
                triangle(k00, k11, k01);
            } else {
                triangle(k00, k01, k11);
                triangle(k00, k11, k10);
            }
        }
}

void emit(const Torus& t, MeshWriter& mesh) {
    // Lecture section 4: Q_ij = Q(2 pi i / N1, 2 pi j / N2), i = 0..N1, j = 0..N2.
    grid(mesh, t.N1, t.N2, [&](int i, int j) {
        double phi = kTwoPi * i / t.N1, psi = kTwoPi * j / t.N2;
        return SurfacePoint{torusPoint(t, phi, psi),
                            torusNormal(phi, psi),
                            {static_cast<double>(i) / t.N1, static_cast<double>(j) / t.N2}};
    });
}

void emit(const Sphere& s, MeshWriter& mesh) {
    // theta from the +y pole to the -y pole, phi around +y.
    grid(mesh, s.slices, s.stacks, [&](int i, int j) {
        double phi = kTwoPi * i / s.slices, theta = std::numbers::pi * j / s.stacks;
        // The poles exactly, so that their collapsed triangles are recognised as such.
        double sinTheta = j == 0 || j == s.stacks ? 0.0 : std::sin(theta);
        double cosTheta = j == 0 ? 1.0 : j == s.stacks ? -1.0 : std::cos(theta);
        Vec3d n{sinTheta * std::cos(phi), cosTheta, -sinTheta * std::sin(phi)};
        return SurfacePoint{
            n * s.radius,
            n,
            {static_cast<double>(i) / s.slices, 1.0 - static_cast<double>(j) / s.stacks}};
    });
}

void emit(const PlaneGrid& p, MeshWriter& mesh) {
    grid(mesh, p.cellsX, p.cellsY, [&](int i, int j) {
        double u = static_cast<double>(i) / p.cellsX, v = static_cast<double>(j) / p.cellsY;
        return SurfacePoint{
            {(u - 0.5) * p.size.x, (v - 0.5) * p.size.y, 0.0}, {0.0, 0.0, 1.0}, {u, v}};
    });
}

void emit(const Quad& q, MeshWriter& mesh) {
    double hx = 0.5 * q.size.x, hy = 0.5 * q.size.y;
    Vec3d n{0.0, 0.0, 1.0};
    MeshWriter::Points corners(mesh, 4);
    constexpr std::size_t bl = 0, br = 1, tr = 2, tl = 3;
    corners.add({{-hx, -hy, 0.0}, n, {0.0, 0.0}});
    corners.add({{hx, -hy, 0.0}, n, {1.0, 0.0}});
    corners.add({{hx, hy, 0.0}, n, {1.0, 1.0}});
    corners.add({{-hx, hy, 0.0}, n, {0.0, 1.0}});
    mesh.reserve(2);
    if (q.diagonal == Diagonal::bottomLeftToTopRight) {
        mesh.triangle(corners, bl, br, tr);
        mesh.triangle(corners, bl, tr, tl);
    } else {
        mesh.triangle(corners, bl, br, tl);
        mesh.triangle(corners, br, tr, tl);
    }
}

}  // namespace

Vec3d torusPoint(const Torus& t, double phi, double psi) {
    Vec3d p{t.R1 * std::cos(phi), 0.0, t.R1 * std::sin(phi)};  // P(phi)
    return p + torusNormal(phi, psi) * t.R2;                   // Q = P + R2 n
}

Vec3d torusNormal(double phi, double psi) {
    return {std::cos(phi) * std::cos(psi), std::sin(psi), std::sin(phi) * std::cos(psi)};
}

SceneGeometry buildGeometry(const Case& c) {
    SceneGeometry g;
    for (std::size_t k = 0; k < c.objects.size(); ++k) {
        const Object& object = c.objects[k];
        std::size_t first = g.vertices.size();
        MeshWriter mesh(object, g);
        std::visit([&](const auto& shape) { emit(shape, mesh); }, object.shape);
        g.draws.push_back({first, g.vertices.size() - first, k});
    }
    return g;
}

}  // namespace shadecheck
