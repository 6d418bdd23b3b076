#include "camera.h"

#include <numbers>

namespace shadecheck {

namespace {

// gluLookAt: the eye at the origin looking down -z, up along +y.
Mat4 lookAt(const Vec3d& eye, const Vec3d& center, const Vec3d& up) {
    Vec3d f = normalize(center - eye);
    Vec3d s = normalize(cross(f, up));
    Vec3d u = cross(s, f);
    Mat4 m = Mat4::identity();
    m.at(0, 0) = s.x, m.at(0, 1) = s.y, m.at(0, 2) = s.z;
    m.at(1, 0) = u.x, m.at(1, 1) = u.y, m.at(1, 2) = u.z;
    m.at(2, 0) = -f.x, m.at(2, 1) = -f.y, m.at(2, 2) = -f.z;
    m.at(0, 3) = -dot(s, eye);
    m.at(1, 3) = -dot(u, eye);
    m.at(2, 3) = dot(f, eye);
    return m;
}

// glFrustum (GL 2.1 section 2.11.2).
Mat4 frustum(double l, double r, double b, double t, double n, double f) {
    Mat4 m;
    m.at(0, 0) = 2.0 * n / (r - l);
    m.at(0, 2) = (r + l) / (r - l);
    m.at(1, 1) = 2.0 * n / (t - b);
    m.at(1, 2) = (t + b) / (t - b);
    m.at(2, 2) = -(f + n) / (f - n);
    m.at(2, 3) = -2.0 * f * n / (f - n);
    m.at(3, 2) = -1.0;
    return m;
}

// glOrtho (GL 2.1 section 2.11.2).
Mat4 ortho(double l, double r, double b, double t, double n, double f) {
    Mat4 m = Mat4::identity();
    m.at(0, 0) = 2.0 / (r - l);
    m.at(1, 1) = 2.0 / (t - b);
    m.at(2, 2) = -2.0 / (f - n);
    m.at(0, 3) = -(r + l) / (r - l);
    m.at(1, 3) = -(t + b) / (t - b);
    m.at(2, 3) = -(f + n) / (f - n);
    return m;
}

}  // namespace

CameraMatrices cameraMatrices(const Camera& camera, int width, int height) {
    CameraMatrices out;
    out.eyeFromWorld = lookAt(camera.eye, camera.center, camera.up);
    if (const auto* p = std::get_if<Perspective>(&camera.projection)) {
        // gluPerspective as a frustum, the aspect ratio taken from the image.
        double aspect = static_cast<double>(width) / height;
        double top = p->near * std::tan(p->fovyDegrees * std::numbers::pi / 360.0);
        out.clipFromEye = frustum(-top * aspect, top * aspect, -top, top, p->near, p->far);
    } else {
        const auto& o = std::get<Orthographic>(camera.projection);
        out.clipFromEye = ortho(o.left, o.right, o.bottom, o.top, o.near, o.far);
    }
    return out;
}

Vec4d windowFromClip(const Vec4d& clip, int width, int height) {
    // Perspective division, then the viewport (0, 0, width, height) and depth range [0, 1]
    // (GL 2.1 section 2.11.1).
    double invW = 1.0 / clip.w;
    double xd = clip.x * invW, yd = clip.y * invW, zd = clip.z * invW;
    return {(xd + 1.0) * 0.5 * width, (yd + 1.0) * 0.5 * height, (zd + 1.0) * 0.5, invW};
}

EyeLight eyeLight(const Light& light, const Mat4& eyeFromWorld) {
    Mat4 eyeFromSet = light.space == LightSpace::world ? eyeFromWorld : Mat4::identity();
    // GL 2.1 section 2.14.2: the position by the modelview, the spot direction by its
    // upper-left 3x3.
    return {eyeFromSet * light.position, eyeFromSet.transformDirection(light.spotDirection)};
}

}  // namespace shadecheck
