#include <gtest/gtest.h>

#include "camera.h"

namespace shadecheck {
namespace {

TEST(Camera, OrthographicMapsTheViewVolumeOntoTheViewport) {
    Camera cam;
    cam.projection = Orthographic{-2, 2, -1, 1, 1, 3};
    cam.eye = {0, 0, 0};
    cam.center = {0, 0, -1};
    CameraMatrices m = cameraMatrices(cam, 40, 20);
    Vec4d corner = windowFromClip(m.clipFromEye * (m.eyeFromWorld * Vec4d{-2, -1, -1, 1}), 40, 20);
    EXPECT_NEAR(corner.x, 0.0, 1e-12);
    EXPECT_NEAR(corner.y, 0.0, 1e-12);
    EXPECT_NEAR(corner.z, 0.0, 1e-12);  // the near plane is depth 0
    Vec4d far = windowFromClip(m.clipFromEye * Vec4d{2, 1, -3, 1}, 40, 20);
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
    // 90 degrees: at distance 5 the top edge is 5 up; the aspect 2 puts the right edge 10 out.
    Vec4d top = windowFromClip(m.clipFromEye * (m.eyeFromWorld * Vec4d{1, 7, -2, 1}), 64, 32);
    EXPECT_NEAR(top.x, 32.0, 1e-9);
    EXPECT_NEAR(top.y, 32.0, 1e-9);
    Vec4d right = windowFromClip(m.clipFromEye * (m.eyeFromWorld * Vec4d{11, 2, -2, 1}), 64, 32);
    EXPECT_NEAR(right.x, 64.0, 1e-9);
    EXPECT_NEAR(right.w, 1.0 / 5.0, 1e-12);
}

TEST(Camera, LightPositionFollowsTheModelviewAtTheCall) {
    Camera cam;
    cam.eye = {0, 0, 5};
    cam.center = {0, 0, 0};
    Mat4 eyeFromWorld = cameraMatrices(cam, 8, 8).eyeFromWorld;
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
