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

}  // namespace shadecheck::test
