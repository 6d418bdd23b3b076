#include "analytic.h"

#include "texture.h"

#include <algorithm>
#include <cmath>
#include <glm/matrix.hpp>
#include <optional>
#include <vector>

#include "camera.h"
#include "lighting.h"

namespace shadecheck {

namespace {

// The inverse of a 4x4 matrix; none for a singular (or non-finite) one, which glm::inverse,
// dividing by the determinant, would fill with infinities or NaN.
std::optional<glm::dmat4> inverse(const glm::dmat4& m) {
    if (glm::determinant(m) == 0.0) return std::nullopt;
    const glm::dmat4 inv = glm::inverse(m);
    for (int col = 0; col < 4; ++col)
        for (int row = 0; row < 4; ++row)
            if (!std::isfinite(inv[col][row])) return std::nullopt;
    return inv;
}

// An object's transforms, computed once per render.
struct PreparedObject {
    bool invertible = false;  // a singular transform flattens the object: it shows no surface
    glm::dmat4 worldFromObject, objectFromWorld;
    glm::dmat3 normalWorldFromObject;
};

std::vector<PreparedObject> prepare(const Case& c) {
    std::vector<PreparedObject> out;
    for (const Object& object : c.objects) {
        PreparedObject p;
        p.worldFromObject = object.transform.worldFromObject();
        if (std::optional<glm::dmat4> inv = inverse(p.worldFromObject)) {
            p.invertible = true;
            p.objectFromWorld = *inv;
            p.normalWorldFromObject = normalMatrix(p.worldFromObject);  // GL 2.1 section 2.11.3
        }
        out.push_back(p);
    }
    return out;
}

AnalyticHit hitObject(const Case& c, const std::vector<PreparedObject>& prepared, std::size_t k,
                      const Vec3d& originWorld, const Vec3d& directionWorld, double tMin,
                      double tMax) {
    const PreparedObject& p = prepared[k];
    if (!p.invertible) return {};
    // The ray in object space: an affine map keeps the parameter t.
    Vec3d o = transformPoint(p.objectFromWorld, originWorld);
    Vec3d d = transformDirection(p.objectFromWorld, directionWorld);
    const Shape& shape = c.objects[k].shape;
    std::optional<ShapeHit> h = intersectShape(shape, o, d, tMin, tMax);
    if (!h) return {};
    SurfaceFrame f = surfaceAt(shape, h->pObject);
    AnalyticHit hit;
    hit.hit = true;
    hit.object = k;
    hit.t = h->t;
    hit.pObject = h->pObject;
    hit.nObject = f.nObject;
    hit.texcoord = f.texcoord;
    hit.pWorld = transformPoint(p.worldFromObject, h->pObject);
    hit.nWorld = normalize(transformDirection(p.normalWorldFromObject, f.nObject));
    return hit;
}

AnalyticHit castPrepared(const Case& c, const std::vector<PreparedObject>& prepared,
                         const Vec3d& originWorld, const Vec3d& directionWorld, double tMin,
                         double tMax) {
    AnalyticHit visible;
    // The depth test in draw order (GL 2.1 section 4.1.6), by the distance along the ray,
    // which orders points as window z does; the cleared depth is the far end, tMax. Without
    // it the last drawn covers the others.
    double stored = tMax;
    for (std::size_t k = 0; k < c.objects.size(); ++k) {
        AnalyticHit h = hitObject(c, prepared, k, originWorld, directionWorld, tMin, tMax);
        if (!h.hit) continue;
        if (c.render.depthTest) {
            if (!depthPasses(c.render.depthFunc, h.t, stored)) continue;
            stored = h.t;
        }
        visible = h;
    }
    return visible;
}

Vec4d clamp01(const Vec4d& v) {
    return {std::clamp(v.x, 0.0, 1.0), std::clamp(v.y, 0.0, 1.0), std::clamp(v.z, 0.0, 1.0),
            std::clamp(v.w, 0.0, 1.0)};
}

// The color of a visible point, lit per pixel (GL 2.1 section 2.14.1 at the exact point and
// normal), or the object's color with lighting off.
// Texturing (GL 2.1 section 3.8) at the surface's own texture coordinates; rho, the texels
// per pixel, from the coordinates the neighbouring pixels' rays find on the same object.
Vec4d textured(const Object& object, const AnalyticHit& hit, const AnalyticHit& right,
               const AnalyticHit& up, const Vec4d& color) {
    if (!object.texture || object.texture->image.texels.empty()) return color;
    const Texture& t = *object.texture;
    auto delta = [&](const AnalyticHit& n) {
        if (!n.hit || n.object != hit.object) return 0.0;
        return std::max(std::abs(n.texcoord.x - hit.texcoord.x) * t.image.width,
                        std::abs(n.texcoord.y - hit.texcoord.y) * t.image.height);
    };
    Rgba texel =
        sampleTexture(t, hit.texcoord.x, hit.texcoord.y, std::max(delta(right), delta(up)));
    Rgba out = textureEnvironment(t.envMode, t.format, {color.x, color.y, color.z, color.w}, texel);
    return {out[0], out[1], out[2], out[3]};
}

Vec4d shade(const Case& c, const AnalyticHit& hit, const AnalyticHit& right, const AnalyticHit& up,
            const CameraMatrices& cam, const glm::dmat3& normalEyeFromWorld,
            const std::vector<EyeSpaceLight>& lights, const Vec3d& directionEye) {
    const Object& object = c.objects[hit.object];
    if (!c.render.lighting) return clamp01(textured(object, hit, right, up, clamp01(object.color)));
    Vec3d pEye = transformPoint(cam.eyeFromWorld, hit.pWorld);
    Vec3d nEye = normalize(transformDirection(normalEyeFromWorld, hit.nWorld));
    // Two-sided lighting (2.14.1): a surface facing away from the viewer, n . (-view ray) < 0,
    // takes the back material and the reversed normal. The eye ray runs along pEye for a
    // perspective camera and along -z for an orthographic one.
    // Shapes are wound counter-clockwise seen from their normal's side, so the normal facing
    // away from the eye is a clockwise, back face unless glFrontFace says clockwise.
    bool away = dot(nEye, directionEye) > 0.0;
    bool back = c.lightModel.twoSide && (c.render.frontFace == FrontFace::ccw ? away : !away);
    const Material& m = back && object.backMaterial ? *object.backMaterial : object.material;
    VertexColor<double> color = lightVertex<double>(
        m, c.lightModel, lights, pEye, back ? -nEye : nEye, 0.0, LightingOptions::of(c.render));
    // The texture applies to the primary color; the color sum (3.9) then adds the
    // secondary and clamps; alpha is the primary's.
    Vec4d primary = textured(object, hit, right, up,
                             {color.primary.x, color.primary.y, color.primary.z, color.alpha});
    return clamp01({primary.x + color.secondary.x, primary.y + color.secondary.y,
                    primary.z + color.secondary.z, primary.w});
}

void store(Image& image, int x, int yFromBottom, const Vec4d& color) {
    std::uint8_t* px = image.pixel(x, image.height - 1 - yFromBottom);  // row 0 is the top
    px[0] = toUnorm8(color.x);
    px[1] = toUnorm8(color.y);
    px[2] = toUnorm8(color.z);
    px[3] = toUnorm8(color.w);
}

}  // namespace
AnalyticHit castRay(const Case& c, const Vec3d& originWorld, const Vec3d& directionWorld,
                    double tMin, double tMax) {
    return castPrepared(c, prepare(c), originWorld, directionWorld, tMin, tMax);
}

namespace {

// The rays through the pixel centers of a case, from the near (z = -1) to the far (z = 1)
// plane in normalized device coordinates: that segment, t in [0, 1], is what clipping keeps.
class PixelRays {
  public:
    struct Ray {
        Vec3d originWorld, directionWorld, directionEye;
        bool valid = false;
    };

    explicit PixelRays(const Case& c)
        : c_(c), cam_(cameraMatrices(c.camera, c.width, c.height)), prepared_(prepare(c)) {
        // The camera inverted: window -> normalized device -> eye -> world (GL 2.1 2.11).
        eyeFromClip_ = inverse(cam_.clipFromEye);
        worldFromEye_ = inverse(cam_.eyeFromWorld);
    }

    // A degenerate camera sees nothing.
    bool sees() const { return eyeFromClip_ && worldFromEye_; }
    const CameraMatrices& camera() const { return cam_; }

    // The ray through window point (px, py), y up.
    Ray at(double px, double py) const {
        double xd = 2.0 * px / c_.width - 1.0, yd = 2.0 * py / c_.height - 1.0;
        std::optional<Vec3d> nearEye = unproject(xd, yd, -1.0);
        std::optional<Vec3d> farEye = unproject(xd, yd, 1.0);
        if (!nearEye || !farEye) return Ray{};
        Vec3d directionEye = *farEye - *nearEye;
        return Ray{transformPoint(*worldFromEye_, *nearEye),
                   transformDirection(*worldFromEye_, directionEye), directionEye, true};
    }

    AnalyticHit cast(const Ray& r) const {
        return r.valid ? castPrepared(c_, prepared_, r.originWorld, r.directionWorld, 0.0, 1.0)
                       : AnalyticHit{};
    }

  private:
    std::optional<Vec3d> unproject(double xd, double yd, double zd) const {
        Vec4d v = transform(*eyeFromClip_, Vec4d{xd, yd, zd, 1.0});
        if (v.w == 0.0) return std::nullopt;
        return Vec3d{v.x / v.w, v.y / v.w, v.z / v.w};
    }

    const Case& c_;
    CameraMatrices cam_;
    std::vector<PreparedObject> prepared_;
    std::optional<glm::dmat4> eyeFromClip_, worldFromEye_;
};

}  // namespace

Image renderAnalytic(const Case& c) {
    if (c.width <= 0 || c.height <= 0) return Image{};
    Image image(c.width, c.height);
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) store(image, x, y, clamp01(c.background));

    PixelRays rays(c);
    if (!rays.sees()) return image;
    const CameraMatrices& cam = rays.camera();
    glm::dmat3 normalEyeFromWorld = normalMatrix(cam.eyeFromWorld);

    // The lights in eye space, as glLightfv stores them (the reference's own construction).
    std::vector<EyeSpaceLight> lights;
    for (const Light& l : c.lights) {
        EyeLight e = eyeLight(l, cam.eyeFromWorld);
        lights.push_back({l, e.position, e.spotDirection});
    }
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) {
            PixelRays::Ray ray = rays.at(x + 0.5, y + 0.5);
            AnalyticHit hit = rays.cast(ray);
            if (!hit.hit) continue;
            // The neighbours' hits give the texture's scale factor; only textures need them.
            bool needsNeighbours = c.objects[hit.object].texture.has_value();
            AnalyticHit right =
                needsNeighbours ? rays.cast(rays.at(x + 1.5, y + 0.5)) : AnalyticHit{};
            AnalyticHit up = needsNeighbours ? rays.cast(rays.at(x + 0.5, y + 1.5)) : AnalyticHit{};
            store(image, x, y,
                  shade(c, hit, right, up, cam, normalEyeFromWorld, lights, ray.directionEye));
        }
    return image;
}

std::vector<std::uint8_t> analyticCoverage(const Case& c) {
    if (c.width <= 0 || c.height <= 0) return {};
    std::vector<std::uint8_t> covered(static_cast<std::size_t>(c.width) * c.height, 0);
    PixelRays rays(c);
    if (!rays.sees()) return covered;
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x)
            if (rays.cast(rays.at(x + 0.5, y + 0.5)).hit)  // row 0 is the top
                covered[static_cast<std::size_t>(c.height - 1 - y) * c.width + x] = 1;
    return covered;
}

}  // namespace shadecheck
