#include <gtest/gtest.h>

#include "case.h"
#include "transform.h"

namespace shadecheck {
namespace {

TEST(Transform, WorldFromObjectIsTranslateRotateScaleInThatOrder) {
    Transform tf;
    tf.translate = {1, 2, 3};
    tf.rotateDegrees = 90.0;  // about +z: x -> y, y -> -x
    tf.rotateAxis = {0, 0, 5};
    tf.scale = {2, 3, 4};
    const glm::dmat4 m = tf.worldFromObject();
    // T R S (1, 1, 1): scaled (2, 3, 4), rotated (-3, 2, 4), translated (-2, 4, 7).
    const Vec3d p = transformPoint(m, {1, 1, 1});
    EXPECT_NEAR(p.x, -2.0, 1e-15);
    EXPECT_NEAR(p.y, 4.0, 1e-15);
    EXPECT_NEAR(p.z, 7.0, 1e-15);
    const Vec3d d = transformDirection(m, {1, 0, 0});  // the translation does not apply
    EXPECT_NEAR(d.x, 0.0, 1e-15);
    EXPECT_NEAR(d.y, 2.0, 1e-15);
    EXPECT_NEAR(d.z, 0.0, 1e-15);
    const Vec4d h = transform(m, Vec4d{1, 1, 1, 2});  // w = 2: twice the translation
    EXPECT_NEAR(h.x, -1.0, 1e-15);
    EXPECT_NEAR(h.y, 6.0, 1e-15);
    EXPECT_NEAR(h.z, 10.0, 1e-15);
    EXPECT_EQ(h.w, 2.0);
}

TEST(Transform, NormalMatrixIsTheInverseTransposeAndZeroWhenSingular) {
    Transform tf;
    tf.scale = {2, 4, 8};
    // The inverse transpose of diag(2, 4, 8) is diag(1/2, 1/4, 1/8): a normal (1, 1, 1) of the
    // plane x + y + z = 0 goes to (1/2, 1/4, 1/8), still perpendicular to the scaled plane.
    const Vec3d n = transformDirection(normalMatrix(tf.worldFromObject()), {1, 1, 1});
    EXPECT_DOUBLE_EQ(n.x, 0.5);
    EXPECT_DOUBLE_EQ(n.y, 0.25);
    EXPECT_DOUBLE_EQ(n.z, 0.125);
    tf.scale = {1, 0, 1};  // flattened: no normal matrix, and no NaN
    const Vec3d flat = transformDirection(normalMatrix(tf.worldFromObject()), {1, 1, 1});
    EXPECT_EQ(flat.x, 0.0);
    EXPECT_EQ(flat.y, 0.0);
    EXPECT_EQ(flat.z, 0.0);
}

}  // namespace
}  // namespace shadecheck
