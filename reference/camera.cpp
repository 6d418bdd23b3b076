#include "camera.h"

#include <cmath>
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <numbers>

namespace shadecheck {

CameraMatrices cameraMatrices(const Camera& camera, int width, int height) {
    // The RH_NO forms are GL's own: eye space right-handed, looking down -z, and clip depth
    // -1..1 (GL 2.1 section 2.11.2), whatever GLM's configured defaults.
    CameraMatrices out;
    out.eyeFromWorld = glm::lookAtRH(toGlm(camera.eye), toGlm(camera.center), toGlm(camera.up));
    if (const auto* p = std::get_if<Perspective>(&camera.projection)) {
        // gluPerspective as a frustum, the aspect ratio taken from the image.
        double aspect = static_cast<double>(width) / height;
        double top = p->near * std::tan(p->fovyDegrees * std::numbers::pi / 360.0);
        out.clipFromEye =
            glm::frustumRH_NO(-top * aspect, top * aspect, -top, top, p->near, p->far);
    } else {
        const auto& o = std::get<Orthographic>(camera.projection);
        out.clipFromEye = glm::orthoRH_NO(o.left, o.right, o.bottom, o.top, o.near, o.far);
    }
    return out;
}

EyeLight eyeLight(const Light& light, const glm::dmat4& eyeFromWorld) {
    glm::dmat4 eyeFromSet = light.space == LightSpace::world ? eyeFromWorld : glm::dmat4(1.0);
    // GL 2.1 section 2.14.2: the position by the modelview, the spot direction by its
    // upper-left 3x3.
    return {transform(eyeFromSet, light.position),
            transformDirection(eyeFromSet, light.spotDirection)};
}

}  // namespace shadecheck
