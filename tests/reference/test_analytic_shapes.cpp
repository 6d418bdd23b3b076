// The analytic caster's shapes (analytic_shapes.h) against the test's own geometry: hits on
// the torus's implicit equation with the lecture's normal, the hole, grazing and degenerate
// rays, the sphere.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <string>

#include "analytic.h"

namespace shadecheck {
namespace {

constexpr double kPi = std::numbers::pi;

// A seeded generator (splitmix64), so the rays are the same on every platform.
class Random {
  public:
    explicit Random(std::uint64_t seed) : state_(seed) {}
    double uniform(double lo, double hi) {
        state_ += 0x9e3779b97f4a7c15ull;
        std::uint64_t z = state_;
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
        z ^= z >> 31;
        return lo + (hi - lo) * static_cast<double>(z >> 11) * 0x1.0p-53;
    }

  private:
    std::uint64_t state_;
};

// --- The test's own geometry, written from the lecture and glRotate, not from analytic.cpp.

// Rodrigues' rotation of v by `degrees` about `axis` (counter-clockwise, as glRotate).
Vec3d rotate(Vec3d axis, double degrees, const Vec3d& v) {
    Vec3d k = axis * (1.0 / std::sqrt(dot(axis, axis)));
    double a = degrees * kPi / 180.0;
    return v * std::cos(a) + cross(k, v) * std::sin(a) + k * (dot(k, v) * (1.0 - std::cos(a)));
}

// T R S p, and its inverse S^-1 R^T (p - T).
Vec3d worldFrom(const Transform& tf, const Vec3d& p) {
    Vec3d scaled{p.x * tf.scale.x, p.y * tf.scale.y, p.z * tf.scale.z};
    return rotate(tf.rotateAxis, tf.rotateDegrees, scaled) + tf.translate;
}
Vec3d objectFrom(const Transform& tf, const Vec3d& p) {
    Vec3d r = rotate(tf.rotateAxis, -tf.rotateDegrees, p - tf.translate);
    return {r.x / tf.scale.x, r.y / tf.scale.y, r.z / tf.scale.z};
}
// A normal goes by the inverse transpose: R S^-1 n.
Vec3d worldNormalFrom(const Transform& tf, const Vec3d& n) {
    Vec3d m = rotate(tf.rotateAxis, tf.rotateDegrees,
                     {n.x / tf.scale.x, n.y / tf.scale.y, n.z / tf.scale.z});
    return m * (1.0 / std::sqrt(dot(m, m)));
}

// The torus's implicit equation, relative to the size of its terms: 0 on the surface.
double torusResidual(double R1, double R2, const Vec3d& p) {
    double pp = dot(p, p);
    double lhs = pp + R1 * R1 - R2 * R2;
    double f = lhs * lhs - 4.0 * R1 * R1 * (p.x * p.x + p.z * p.z);
    double scale = pp + R1 * R1 + R2 * R2;
    return f / (scale * scale);
}

// The lecture's n(phi, psi) at a point of the torus, phi = atan2(z, x) and psi the angle
// around the tube.
Vec3d lectureNormal(double R1, const Vec3d& p, double& phi, double& psi) {
    phi = std::atan2(p.z, p.x);
    psi = std::atan2(p.y, std::sqrt(p.x * p.x + p.z * p.z) - R1);
    return {std::cos(phi) * std::cos(psi), std::sin(psi), std::sin(phi) * std::cos(psi)};
}

// The distance between two coordinates on the circle [0, 1).
double circularDistance(double a, double b) {
    double d = std::abs(a - b);
    return std::min(d, 1.0 - d);
}

std::string scientific(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3e", v);
    return text;
}

bool finite(const Vec3d& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

Object torusObject(double R1, double R2, const Transform& tf = {}) {
    Object o;
    o.shape = Torus{R1, R2, 32, 16};
    o.transform = tf;
    return o;
}

Case sceneOf(const Object& o) {
    Case c;
    c.objects.push_back(o);
    return c;
}

Transform tiltedTransform() {
    Transform tf;
    tf.translate = {0.5, -1.0, 2.0};
    tf.rotateDegrees = 37.0;
    tf.rotateAxis = {1.0, 2.0, 0.5};
    tf.scale = {1.5, 0.8, 1.2};  // non-uniform, so normals need the inverse transpose
    return tf;
}

// The torus R1 = 2, R2 = 0.5 under tiltedTransform, alone in its scene.
struct TiltedTorus {
    double R1, R2;
    Transform tf;
    Case c;
};
TiltedTorus tiltedTorus() {
    const double R1 = 2.0, R2 = 0.5;
    const Transform tf = tiltedTransform();
    return {R1, R2, tf, sceneOf(torusObject(R1, R2, tf))};
}

// --- (a) Hits on a transformed torus lie on it, with the lecture's normal.

TEST(AnalyticTorus, RaysAimedAtTheSurfaceHitItOnTheImplicitEquationWithTheLectureNormal) {
    const auto [R1, R2, tf, c] = tiltedTorus();
    Random random(20240611);
    double worstResidual = 0.0, worstNormal = 0.0;
    for (int i = 0; i < 2000; ++i) {
        // From a random point 9 away (outside the scaled torus, whose points are at most
        // 1.5 (R1 + R2) = 3.75 from its center), toward a random point Q(phi, psi) of it.
        Vec3d from = tf.translate + normalize(Vec3d{random.uniform(-1, 1), random.uniform(-1, 1),
                                                    random.uniform(-1, 1)}) *
                                        9.0;
        double phi0 = random.uniform(0, 2 * kPi), psi0 = random.uniform(0, 2 * kPi);
        Vec3d q{(R1 + R2 * std::cos(psi0)) * std::cos(phi0), R2 * std::sin(psi0),
                (R1 + R2 * std::cos(psi0)) * std::sin(phi0)};
        Vec3d target = worldFrom(tf, q);
        Vec3d direction = (target - from) * random.uniform(0.1, 3.0);
        AnalyticHit hit = castRay(c, from, direction);
        // The target is on the surface, so the ray meets it there or earlier.
        ASSERT_TRUE(hit.hit) << "ray " << i;
        double tTarget = length(target - from) / length(direction);
        EXPECT_LE(hit.t, tTarget * (1.0 + 1e-9)) << "ray " << i;
        EXPECT_GT(hit.t, 0.0);

        // The world point is on the ray, and back in object space on the torus.
        Vec3d onRay = from + direction * hit.t;
        EXPECT_LT(length(hit.pWorld - onRay), 1e-9 * (1.0 + length(onRay))) << "ray " << i;
        Vec3d p = objectFrom(tf, hit.pWorld);
        double residual = std::max(std::abs(torusResidual(R1, R2, p)),
                                   std::abs(torusResidual(R1, R2, hit.pObject)));
        worstResidual = std::max(worstResidual, residual);
        EXPECT_LT(residual, 1e-9) << "ray " << i;

        // The normal is n(phi, psi) of the lecture, in object and (inverse transpose) world.
        double phi, psi;
        Vec3d n = lectureNormal(R1, p, phi, psi);
        double normalError = length(hit.nObject - n);
        worstNormal = std::max(worstNormal, normalError);
        EXPECT_LT(normalError, 1e-9) << "ray " << i;
        EXPECT_LT(length(hit.nWorld - worldNormalFrom(tf, n)), 1e-9) << "ray " << i;
        EXPECT_LT(circularDistance(hit.texcoord.x, phi / (2 * kPi) - std::floor(phi / (2 * kPi))),
                  1e-9);
        EXPECT_LT(circularDistance(hit.texcoord.y, psi / (2 * kPi) - std::floor(psi / (2 * kPi))),
                  1e-9);
        EXPECT_GE(hit.texcoord.x, 0.0);
        EXPECT_LT(hit.texcoord.x, 1.0);
        EXPECT_GE(hit.texcoord.y, 0.0);
        EXPECT_LT(hit.texcoord.y, 1.0);

        // Nothing nearer: the implicit function stays positive (outside) before the hit.
        for (int k = 0; k < 400; ++k) {
            Vec3d before = objectFrom(tf, from + direction * (hit.t * (k + 0.5) / 401.0));
            ASSERT_GT(torusResidual(R1, R2, before), 0.0) << "ray " << i << " passed through";
        }
    }
    RecordProperty("worst_relative_residual", scientific(worstResidual));
    RecordProperty("worst_normal_error", scientific(worstNormal));
}

TEST(AnalyticTorus, RandomRaysHitOrMissConsistentlyWithTheImplicitFunction) {
    const auto [R1, R2, tf, c] = tiltedTorus();
    Random random(7);
    int hits = 0, misses = 0;
    for (int i = 0; i < 2000; ++i) {
        Vec3d from = tf.translate +
                     Vec3d{random.uniform(-6, 6), random.uniform(-6, 6), random.uniform(-6, 6)};
        Vec3d direction{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
        AnalyticHit hit = castRay(c, from, direction);
        double tEnd = hit.hit ? hit.t : 30.0 / length(direction);  // well past the torus
        if (hit.hit) {
            ++hits;
            EXPECT_TRUE(finite(hit.pWorld) && finite(hit.nWorld) && std::isfinite(hit.t));
            EXPECT_LT(std::abs(torusResidual(R1, R2, objectFrom(tf, hit.pWorld))), 1e-9);
        } else {
            ++misses;
        }
        // A sample inside the tube (negative) before the hit, or anywhere on a miss, would
        // prove a missed intersection. (A start inside the tube hits at once: skip those.)
        if (torusResidual(R1, R2, objectFrom(tf, from)) <= 0.0) continue;
        for (int k = 1; k < 600; ++k) {
            Vec3d p = objectFrom(tf, from + direction * (tEnd * k / 600.0));
            ASSERT_GT(torusResidual(R1, R2, p), 0.0) << "ray " << i << " hit=" << hit.hit;
        }
    }
    EXPECT_GT(hits, 100);
    EXPECT_GT(misses, 100);
}

// --- (b) The hole, and grazing rays.

TEST(AnalyticTorus, RaysThroughTheHoleMiss) {
    Case c = sceneOf(torusObject(2.0, 0.5));
    EXPECT_FALSE(castRay(c, {0, 10, 0}, {0, -1, 0}).hit);            // down the axis
    EXPECT_FALSE(castRay(c, {0.7, 10, -0.6}, {0, -1, 0}).hit);       // 0.92 from it: < R1 - R2
    EXPECT_FALSE(castRay(c, {1.0, 10, 0.5}, {-0.1, -1, 0.05}).hit);  // slanted
    // ... and the same rays through a transformed torus.
    Transform tf = tiltedTransform();
    Case moved = sceneOf(torusObject(2.0, 0.5, tf));
    Vec3d from = worldFrom(tf, {0, 10, 0}), to = worldFrom(tf, {0, -10, 0});
    EXPECT_FALSE(castRay(moved, from, to - from).hit);
    // Just beyond R1 - R2 = 1.5 from the axis the ray meets the tube; just within, the hole.
    AnalyticHit inner = castRay(c, {1.51, 10, 0}, {0, -1, 0});
    ASSERT_TRUE(inner.hit);
    EXPECT_NEAR(std::abs(torusResidual(2.0, 0.5, inner.pObject)), 0.0, 1e-12);
    EXPECT_FALSE(castRay(c, {1.49, 10, 0}, {0, -1, 0}).hit);
}

TEST(AnalyticTorus, GrazingRaysTouchTheSurfaceWhereExpected) {
    const double R1 = 2.0, R2 = 0.5;
    Case c = sceneOf(torusObject(R1, R2));
    struct Graze {
        Vec3d from, direction, contact;
    };
    const Graze grazes[] = {
        {{-10, 0, R1 + R2}, {1, 0, 0}, {0, 0, R1 + R2}},  // the outer equator
        {{R1 + R2, 0, 10}, {0, 0, -1}, {R1 + R2, 0, 0}},  // the outer equator, elsewhere
        {{-10, R2, 0}, {1, 0, 0}, {-R1, R2, 0}},          // the top of the tube
        {{0, -R2, -10}, {0, 0, 1}, {0, -R2, -R1}},        // the bottom of the tube
    };
    int touched = 0;
    for (const Graze& g : grazes) {
        AnalyticHit hit = castRay(c, g.from, g.direction);
        EXPECT_TRUE(std::isfinite(hit.t));
        if (!hit.hit) continue;  // a consistent miss is allowed
        ++touched;
        EXPECT_TRUE(finite(hit.pObject) && finite(hit.nObject) && finite(hit.nWorld));
        EXPECT_LT(length(hit.pObject - g.contact), 1e-6);
        // The normal there is perpendicular to the ray.
        EXPECT_LT(std::abs(dot(hit.nObject, normalize(g.direction))), 1e-6);
    }
    RecordProperty("grazing_rays_touching", std::to_string(touched));

    // Just inside the outer equator hits (a chord of ~4e-4), just outside misses.
    EXPECT_TRUE(castRay(c, {-10, 0, R1 + R2 - 1e-8}, {1, 0, 0}).hit);
    EXPECT_FALSE(castRay(c, {-10, 0, R1 + R2 + 1e-8}, {1, 0, 0}).hit);
    EXPECT_TRUE(castRay(c, {-10, R2 - 1e-8, 0}, {1, 0, 0}).hit);
    EXPECT_FALSE(castRay(c, {-10, R2 + 1e-8, 0}, {1, 0, 0}).hit);
}

TEST(AnalyticTorus, DegenerateRaysMissWithoutNaN) {
    Case c = sceneOf(torusObject(2.0, 0.5));
    EXPECT_FALSE(castRay(c, {-10, 0, 0}, {0, 0, 0}).hit);
    EXPECT_FALSE(castRay(c, {-10, 0, 0}, {std::nan(""), 0, 0}).hit);
    // A spindle torus (R2 > R1) still gives finite, unit normals.
    Case spindle = sceneOf(torusObject(0.5, 1.0));
    AnalyticHit hit = castRay(spindle, {-10, 0.2, 0.1}, {1, 0, 0});
    ASSERT_TRUE(hit.hit);
    EXPECT_NEAR(length(hit.nObject), 1.0, 1e-12);
}

// --- (c) The sphere.

TEST(AnalyticSphere, ARayAtTheCenterHitsAtTheDistanceMinusTheRadius) {
    Object o;
    o.shape = Sphere{1.5, 32, 16};
    o.transform.translate = {1, -2, 0.5};
    Case c = sceneOf(o);
    Random random(99);
    for (int i = 0; i < 50; ++i) {
        Vec3d from{random.uniform(-20, 20), random.uniform(-20, 20), random.uniform(-20, 20)};
        Vec3d toCenter = o.transform.translate - from;
        double distance = length(toCenter);
        if (distance < 2.0) continue;
        Vec3d direction = toCenter * random.uniform(0.01, 5.0);
        AnalyticHit hit = castRay(c, from, direction);
        ASSERT_TRUE(hit.hit);
        EXPECT_NEAR(hit.t * length(direction), distance - 1.5, 1e-12 * distance);
        Vec3d outward = (from - o.transform.translate) * (1.0 / distance);
        EXPECT_LT(length(hit.nWorld - outward), 1e-12);
        EXPECT_LT(length(hit.pWorld - (o.transform.translate + outward * 1.5)), 1e-12 * distance);
    }
}

TEST(AnalyticSphere, TexcoordsFollowTheUvSphereOfTheTessellation) {
    // geometry.cpp: n = (sin theta cos phi, cos theta, -sin theta sin phi), u = phi / 2 pi,
    // v = 1 - theta / pi.
    Object o;
    o.shape = Sphere{2.0, 32, 16};
    Case c = sceneOf(o);
    AnalyticHit px = castRay(c, {10, 0, 0}, {-1, 0, 0});   // phi = 0, theta = pi / 2
    AnalyticHit mz = castRay(c, {0, 0, -10}, {0, 0, 1});   // phi = pi / 2
    AnalyticHit mx = castRay(c, {-10, 0, 0}, {1, 0, 0});   // phi = pi
    AnalyticHit top = castRay(c, {0, 10, 0}, {0, -1, 0});  // theta = 0
    ASSERT_TRUE(px.hit && mz.hit && mx.hit && top.hit);
    EXPECT_NEAR(px.texcoord.x, 0.0, 1e-12);
    EXPECT_NEAR(px.texcoord.y, 0.5, 1e-12);
    EXPECT_NEAR(mz.texcoord.x, 0.25, 1e-12);
    EXPECT_NEAR(mx.texcoord.x, 0.5, 1e-12);
    EXPECT_NEAR(top.texcoord.y, 1.0, 1e-12);
    Vec3d up = top.nObject;
    EXPECT_NEAR(up.y, 1.0, 1e-12);
}

}  // namespace
}  // namespace shadecheck
