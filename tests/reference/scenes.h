// Small scenes the reference tests share.
#pragma once

#include "case.h"

namespace shadecheck::test {

// An orthographic camera whose view volume is [-1, 1]^2, looking down -z from z = 2.
inline Case orthoCase(int w, int h) {
    Case c;
    c.width = w;
    c.height = h;
    c.camera.projection = Orthographic{-1, 1, -1, 1, 0.5, 10.0};
    c.camera.eye = {0, 0, 2};
    c.camera.center = {0, 0, 0};
    return c;
}

// A quad in the xy plane, split bottom-left to top-right, with an unlit color.
inline Object quad(Vec2d size, Vec3d at, Vec4d color) {
    Object o;
    o.shape = Quad{size, Diagonal::bottomLeftToTopRight};
    o.transform.translate = at;
    o.color = color;
    return o;
}

// A lit quad filling the view, a positional light 1 above its center in eye space (the
// camera looks down -z from z = 2, so the quad is at eye z = -2 and the light at eye z = -1).
inline Case litQuad() {
    Case c = orthoCase(8, 8);
    c.render.lighting = true;
    c.lightModel.ambient = {0, 0, 0, 1};
    Light l = Light::defaults(0);
    l.position = {0, 0, -1, 1};
    l.specular = {0, 0, 0, 1};
    l.quadraticAttenuation = 1.0;
    c.lights.push_back(l);
    Object o = quad({2, 2}, {0, 0, 0}, {1, 1, 1, 1});
    o.material.ambient = {0, 0, 0, 1};
    o.material.diffuse = {0.5, 0.5, 0.5, 1};
    c.objects.push_back(o);
    return c;
}

}  // namespace shadecheck::test
