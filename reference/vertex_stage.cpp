#include "vertex_stage.h"

#include <algorithm>
#include <cstring>
#include <optional>
#include <utility>

#include "parallel.h"

namespace shadecheck {

namespace {

Shade unlitShade(const Vertex& v) {
    Color<double> c;
    for (int k = 0; k < 4; ++k) c[k] = std::clamp(static_cast<double>(v.color[k]), 0.0, 1.0);
    return exactShade(c);
}

// The modelview applied to a float input, in the scalar T: for Interval each matrix entry
// and coordinate is rounded and each operation widened. GLM's products take no Interval, so
// the rows are written out here, m[column][row].
template <class T>
Vec3<T> transform(const glm::dmat4& m, const float (&p)[3], double w, double eps) {
    auto L = [eps](double x) { return lift<T>(x, eps); };
    auto row = [&](int r) {
        return L(m[0][r]) * L(p[0]) + L(m[1][r]) * L(p[1]) + L(m[2][r]) * L(p[2]) + L(m[3][r] * w);
    };
    return {row(0), row(1), row(2)};
}

}  // namespace

EyeVertex eyeVertex(const Vertex& v, const glm::dmat4& eyeFromWorld,
                    const glm::dmat3& normalFromWorld, double eps) {
    const glm::dmat4 normal4(normalFromWorld);  // the normal as a direction: w = 0
    return {transform<double>(eyeFromWorld, v.position, 1.0, 0.0),
            unit(transform<double>(normal4, v.normal, 0.0, 0.0)),
            transform<Interval>(eyeFromWorld, v.position, 1.0, eps),
            unit(transform<Interval>(normal4, v.normal, 0.0, eps))};
}

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, double t) {
    auto l = [t](double x, double y) { return x + t * (y - x); };
    auto l3 = [&](const Vec3d& x, const Vec3d& y) {
        return Vec3d{l(x.x, y.x), l(x.y, y.y), l(x.z, y.z)};
    };
    return {{l(a.clip.x, b.clip.x), l(a.clip.y, b.clip.y), l(a.clip.z, b.clip.z),
             l(a.clip.w, b.clip.w)},
            lerp(a.front, b.front, t),
            lerp(a.back, b.back, t),
            l3(a.pEye, b.pEye),
            l3(a.nEye, b.nEye),
            {l(a.texcoord.x, b.texcoord.x), l(a.texcoord.y, b.texcoord.y)}};
}

std::vector<ClipVertex> clipNearFar(std::vector<ClipVertex> poly, TexcoordInterpolation texcoords) {
    // The clipped point P = (1 - t) a + t b in clip space lies at the fraction
    // s = t w_b / ((1 - t) w_a + t w_b) of the edge on screen.
    auto cut = [texcoords](const ClipVertex& a, const ClipVertex& b, double t) {
        ClipVertex p = lerp(a, b, t);
        if (texcoords == TexcoordInterpolation::affine) {
            double s = t * b.clip.w / ((1.0 - t) * a.clip.w + t * b.clip.w);
            p.texcoord = {a.texcoord.x + s * (b.texcoord.x - a.texcoord.x),
                          a.texcoord.y + s * (b.texcoord.y - a.texcoord.y)};
        }
        return p;
    };
    for (double side : {1.0, -1.0}) {
        auto dist = [side](const ClipVertex& v) { return v.clip.w + side * v.clip.z; };
        std::vector<ClipVertex> out;
        for (std::size_t i = 0; i < poly.size(); ++i) {
            const ClipVertex& a = poly[i];
            const ClipVertex& b = poly[(i + 1) % poly.size()];
            double da = dist(a), db = dist(b);
            if (da >= 0.0) out.push_back(a);
            if ((da >= 0.0) != (db >= 0.0)) out.push_back(cut(a, b, da / (da - db)));
        }
        poly = std::move(out);
        if (poly.size() < 3) return {};
    }
    return poly;
}

namespace {

// The distinct vertices of the geometry, per object: an open-addressing table over each
// vertex's bytes (equal bytes in one object transform and light alike).
class DistinctVertices {
  public:
    explicit DistinctVertices(std::size_t count) {
        std::size_t capacity = 16;
        while (capacity < 2 * count) capacity *= 2;
        slots_.assign(capacity, Slot{});
        mask_ = capacity - 1;
    }

    // The first vertex equal to geometry vertex i of `object`: i itself if there is none.
    std::size_t first(const std::vector<Vertex>& all, std::size_t i, std::size_t object) {
        for (std::size_t h = hash(all[i], object) & mask_;; h = (h + 1) & mask_) {
            Slot& slot = slots_[h];
            if (slot.vertex == kEmpty) {
                slot = {static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(object)};
                return i;
            }
            if (slot.object == object &&
                std::memcmp(&all[slot.vertex], &all[i], sizeof(Vertex)) == 0)
                return slot.vertex;
        }
    }

  private:
    // 8 bytes: vertices are numbered in 32 bits (VertexStage::vertexOf), objects fewer.
    static constexpr std::uint32_t kEmpty = ~std::uint32_t{0};
    struct Slot {
        std::uint32_t vertex = kEmpty;
        std::uint32_t object = 0;
    };
    static std::size_t hash(const Vertex& v, std::size_t object) {
        std::uint64_t words[sizeof(Vertex) / 8];
        std::memcpy(words, &v, sizeof(Vertex));
        std::uint64_t h = object * 0x9e3779b97f4a7c15ull;
        for (std::uint64_t w : words) {
            h = (h ^ w) * 0xff51afd7ed558ccdull;
            h ^= h >> 32;
        }
        return static_cast<std::size_t>(h);
    }
    std::vector<Slot> slots_;
    std::size_t mask_ = 0;
};

}  // namespace

VertexStage runVertexStage(const Case& c, const SceneGeometry& geometry,
                           const PrecisionProfile& precision, Bands bands) {
    VertexStage out;
    out.camera = cameraMatrices(c.camera, c.width, c.height);
    for (const Light& l : c.lights) {
        EyeLight e = eyeLight(l, out.camera.eyeFromWorld);
        out.lights.push_back({l, e.position, e.spotDirection});
    }
    const glm::dmat4& eyeFromWorld = out.camera.eyeFromWorld;
    const glm::dmat3 normalFromWorld = normalMatrix(eyeFromWorld);
    const glm::dmat4 normal4(normalFromWorld);  // the normal as a direction: w = 0
    const double eps = precision.relativeError;
    const bool perVertexLighting = c.render.lighting && c.render.shadeModel != ShadeModel::phong;
    const LightingOptions options = LightingOptions::of(c.render);

    // Each distinct vertex once, with the object it belongs to: the geometry's own copies
    // where it names them, else those of equal bytes.
    const std::vector<Vertex>& all = geometry.vertices;
    out.vertexOf.resize(all.size());
    std::vector<std::size_t> firstOf;           // per distinct vertex: its geometry vertex
    std::vector<std::size_t> objectOfDistinct;  // and its object
    const bool named = geometry.firstCopy.size() == all.size();
    std::optional<DistinctVertices> distinct;
    if (!named) distinct.emplace(all.size());
    for (const Draw& d : geometry.draws)
        for (std::size_t i = d.firstVertex; i < d.firstVertex + d.vertexCount; ++i) {
            const std::size_t first =
                named ? geometry.firstCopy[i] : distinct->first(all, i, d.objectIndex);
            if (first == i) {
                out.vertexOf[i] = static_cast<std::uint32_t>(firstOf.size());
                firstOf.push_back(i);
                objectOfDistinct.push_back(d.objectIndex);
            } else {
                out.vertexOf[i] = out.vertexOf[first];
            }
        }
    out.vertices.resize(firstOf.size());
    out.window.resize(firstOf.size());
    // Each vertex on its own: the vertices are split between the cores.
    parallelFor(firstOf.size(), 1024, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            const Object& object = c.objects[objectOfDistinct[i]];
            const Material& back = object.backMaterial ? *object.backMaterial : object.material;
            const Vertex& vx = all[firstOf[i]];
            ClipVertex& v = out.vertices[i];
            v.pEye = transform<double>(eyeFromWorld, vx.position, 1.0, 0.0);
            v.nEye = unit(transform<double>(normal4, vx.normal, 0.0, 0.0));
            v.clip = transform(out.camera.clipFromEye, Vec4d{v.pEye.x, v.pEye.y, v.pEye.z, 1.0});
            v.texcoord = {vx.texcoord[0], vx.texcoord[1]};
            const Vec4d w = windowFromClip(v.clip, c.width, c.height);
            out.window[i] = {w.x, w.y, w.z, w.w, &v};
            if (!perVertexLighting) {
                v.front = v.back = unlitShade(vx);
                continue;
            }
            auto light = [&](const Material& m, double sign) {
                VertexColor<double> nominal = lightVertex<double>(
                    m, c.lightModel, out.lights, v.pEye, v.nEye * sign, 0.0, options);
                if (bands == Bands::off) return shadeFrom(nominal);
                const Vec3<Interval> p = transform<Interval>(eyeFromWorld, vx.position, 1.0, eps);
                const Vec3<Interval> n = unit(transform<Interval>(normal4, vx.normal, 0.0, eps));
                return shadeFrom(nominal, lightVertex<Interval>(m, c.lightModel, out.lights, p,
                                                                n * Interval(sign), eps, options));
            };
            v.front = light(object.material, 1.0);
            v.back = c.lightModel.twoSide ? light(back, -1.0) : v.front;
        }
    });
    return out;
}

}  // namespace shadecheck
