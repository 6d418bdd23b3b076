#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "camera.h"

namespace shadecheck {
namespace {

// The matrix written out as GL 2.1 section 2.11.2 prints it, row by row: what camera.cpp's
// matrices must equal entry for entry.
struct RowMajor {
    double e[4][4];
};

void expectEntries(const glm::dmat4& m, const RowMajor& expected) {
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col)
            EXPECT_DOUBLE_EQ(m[col][row], expected.e[row][col]) << "row " << row << " col " << col;
}

TEST(Camera, PerspectiveIsGlFrustumOfGluPerspective) {
    Camera cam;
    cam.projection = Perspective{60.0, 0.5, 20.0};
    const CameraMatrices m = cameraMatrices(cam, 48, 32);
    // gluPerspective: top = near tan(fovy / 2), right = top * aspect; glFrustum's matrix.
    const double n = 0.5, f = 20.0;
    const double t = n * std::tan(30.0 * std::numbers::pi / 180.0), r = t * (48.0 / 32.0);
    expectEntries(m.clipFromEye, {{{2 * n / (2 * r), 0, 0, 0},
                                   {0, 2 * n / (2 * t), 0, 0},
                                   {0, 0, -(f + n) / (f - n), -2 * f * n / (f - n)},
                                   {0, 0, -1, 0}}});
}

TEST(Camera, OrthographicIsGlOrtho) {
    Camera cam;
    cam.projection = Orthographic{-2, 6, -1, 3, 1, 5};
    const CameraMatrices m = cameraMatrices(cam, 40, 20);
    // glOrtho(l, r, b, t, n, f): 2 / (r - l), ..., -(r + l) / (r - l) in the last column.
    expectEntries(m.clipFromEye, {{{2.0 / 8, 0, 0, -4.0 / 8},
                                   {0, 2.0 / 4, 0, -2.0 / 4},
                                   {0, 0, -2.0 / 4, -6.0 / 4},
                                   {0, 0, 0, 1}}});
}

TEST(Camera, LookAtHasRowsSideUpAndBackAndMovesTheEyeToTheOrigin) {
    Camera cam;
    cam.eye = {1, 2, 3};
    cam.center = {4, 6, 3};  // f = (3, 4, 0) / 5
    cam.up = {0, 0, 2};
    const CameraMatrices m = cameraMatrices(cam, 8, 8);
    // gluLookAt: s = f x up / |f x up| = (0.8, -0.6, 0), u = s x f = (0, 0, 1); the rows s, u, -f
    // and the translation -(s . eye, u . eye, -f . eye) = (0.4, -3, 2.2).
    const RowMajor expected{
        {{0.8, -0.6, 0, 0.4}, {0, 0, 1, -3}, {-0.6, -0.8, 0, 2.2}, {0, 0, 0, 1}}};
    for (int row = 0; row < 4; ++row)
        for (int col = 0; col < 4; ++col)
            EXPECT_NEAR(m.eyeFromWorld[col][row], expected.e[row][col], 1e-14)
                << "row " << row << " col " << col;
}

TEST(Camera, OrthographicMapsTheViewVolumeOntoTheViewport) {
    Camera cam;
    cam.projection = Orthographic{-2, 2, -1, 1, 1, 3};
    cam.eye = {0, 0, 0};
    cam.center = {0, 0, -1};
    CameraMatrices m = cameraMatrices(cam, 40, 20);
    Vec4d corner = windowFromClip(
        transform(m.clipFromEye, transform(m.eyeFromWorld, Vec4d{-2, -1, -1, 1})), 40, 20);
    EXPECT_NEAR(corner.x, 0.0, 1e-12);
    EXPECT_NEAR(corner.y, 0.0, 1e-12);
    EXPECT_NEAR(corner.z, 0.0, 1e-12);  // the near plane is depth 0
    Vec4d far = windowFromClip(transform(m.clipFromEye, Vec4d{2, 1, -3, 1}), 40, 20);
    EXPECT_NEAR(far.x, 40.0, 1e-12);
    EXPECT_NEAR(far.y, 20.0, 1e-12);
    EXPECT_NEAR(far.z, 1.0, 1e-12);
}

TEST(Camera, PerspectiveFieldOfViewMeetsTheTopEdge) {
    Camera cam;
    cam.projection = Perspective{90.0, 1.0, 100.0};
    cam.eye = {1, 2, 3};
    cam.center = {1, 2, 0};
    CameraMatrices m = cameraMatrices(cam, 64, 32);
    auto window = [&](const Vec4d& world) {
        return windowFromClip(transform(m.clipFromEye, transform(m.eyeFromWorld, world)), 64, 32);
    };
    // 90 degrees: at distance 5 the top edge is 5 up; the aspect 2 puts the right edge 10 out.
    Vec4d top = window({1, 7, -2, 1});
    EXPECT_NEAR(top.x, 32.0, 1e-9);
    EXPECT_NEAR(top.y, 32.0, 1e-9);
    Vec4d right = window({11, 2, -2, 1});
    EXPECT_NEAR(right.x, 64.0, 1e-9);
    EXPECT_NEAR(right.w, 1.0 / 5.0, 1e-12);
}

TEST(Camera, LightPositionFollowsTheModelviewAtTheCall) {
    Camera cam;
    cam.eye = {0, 0, 5};
    cam.center = {0, 0, 0};
    glm::dmat4 eyeFromWorld = cameraMatrices(cam, 8, 8).eyeFromWorld;
    Light l;
    l.position = {0, 0, 1, 1};
    l.space = LightSpace::eye;
    EXPECT_DOUBLE_EQ(eyeLight(l, eyeFromWorld).position.z, 1.0);  // moves with the camera
    l.space = LightSpace::world;
    EXPECT_DOUBLE_EQ(eyeLight(l, eyeFromWorld).position.z, -4.0);  // fixed in the world
    l.spotDirection = {1, 0, 0};
    EXPECT_DOUBLE_EQ(eyeLight(l, eyeFromWorld).spotDirection.x, 1.0);
}

}  // namespace
}  // namespace shadecheck
