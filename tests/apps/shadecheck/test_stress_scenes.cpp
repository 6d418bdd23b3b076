// The stress scenes (stress_scenes.h) as case files (stress_toml.h): reproducible, accepted
// by the parser within the limits, every extreme family really produced, and the reference
// finite on them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "case_limits.h"
#include "case_loader.h"
#include "case_parser.h"
#include "geometry.h"
#include "pipeline.h"
#include "stress_random.h"
#include "stress_scenes.h"
#include "stress_toml.h"

namespace shadecheck {
namespace {

const std::vector<std::string> kTextures = {"textures/texture_image_5x4.png"};

std::string sceneText(std::uint64_t seed, std::size_t index) {
    return caseToml(stressScene(seed, index, kTextures).c);
}

Case parsed(std::uint64_t seed, std::size_t index) {
    const StressScene s = stressScene(seed, index, kTextures);
    Result<Case> c = parseCaseText(caseToml(s.c), s.id + ".toml", s.id);
    EXPECT_TRUE(c.ok()) << (c ? "" : formatError(c.error()));
    return c ? *c : Case{};
}

// The engine is the standard's: its 10000th output from the default seed is fixed by
// [rand.predef] (9981545732273789042), so the scenes do not depend on the library.
TEST(StressRandom, TheEngineIsTheStandardMt19937_64) {
    std::mt19937_64 e;
    e.discard(9999);
    EXPECT_EQ(e(), 9981545732273789042ull);
}

TEST(StressRandom, RangesAndGridsKeepTheirBounds) {
    SceneRandom r(5, 7);
    for (int i = 0; i < 10000; ++i) {
        const double u = r.unit();
        EXPECT_TRUE(u >= 0.0 && u < 1.0);
        const int k = r.integer(-3, 4);
        EXPECT_TRUE(k >= -3 && k <= 4);
        const double g = r.grid(0.25, 1.5, 1.0 / 16);
        EXPECT_TRUE(g >= 0.25 && g <= 1.5);
        EXPECT_EQ(std::fmod(g * 16, 1.0), 0.0);
    }
}

TEST(StressScenes, TheSameSeedGivesByteIdenticalFilesAndAnotherSeedOthers) {
    for (std::size_t i = 0; i < 36; ++i) {
        EXPECT_EQ(sceneText(11, i), sceneText(11, i)) << i;
        EXPECT_NE(sceneText(11, i), sceneText(12, i)) << i;
        EXPECT_NE(sceneText(11, i), sceneText(11, i + 36)) << i;
    }
}

TEST(StressScenes, IdsNameSeedIndexAndFamily) {
    EXPECT_EQ(stressScene(3, 7, {}).id, "s3_0007_sliver");
    EXPECT_EQ(stressScene(3, 11, {}).id, "s3_0011_ordinary");
    EXPECT_EQ(stressScene(3, 12, {}).family, StressFamily::ordinary);
    EXPECT_EQ(stressScene(3, 13, {}).family, StressFamily::grazing);
}

// Parse only (fast): several seeds, a few hundred scenes, each accepted and within limits,
// and its text written back from the parsed case unchanged (no key lost or altered).
TEST(StressScenes, EverySceneParsesWithinTheLimits) {
    for (std::uint64_t seed : {1u, 2u, 3u, 1234567u})
        for (std::size_t i = 0; i < 100; ++i) {
            const StressScene s = stressScene(seed, i, kTextures);
            const std::string text = caseToml(s.c);
            Result<Case> c = parseCaseText(text, s.id + ".toml", s.id);
            ASSERT_TRUE(c.ok()) << formatError(c.error()) << "\n" << text;
            EXPECT_TRUE(limitBreaches(*c).empty()) << s.id;
            EXPECT_EQ(caseToml(*c), text) << s.id;
        }
}

// Largest |coordinate| of the scene's world-space vertices.
double largestCoordinate(const SceneGeometry& g) {
    double m = 0.0;
    for (const Vertex& v : g.vertices)
        for (float p : v.position) m = std::max(m, static_cast<double>(std::abs(p)));
    return m;
}

double triangleArea(const Vertex* v) {
    const Vec3d a{v[0].position[0], v[0].position[1], v[0].position[2]};
    const Vec3d b{v[1].position[0], v[1].position[1], v[1].position[2]};
    const Vec3d c{v[2].position[0], v[2].position[1], v[2].position[2]};
    return length(cross(b - a, c - a)) / 2;
}

// The longest edge squared over the area: 4 / sqrt(3) ~ 2.3 for an equilateral triangle.
double slimness(const Vertex* v) {
    double longest = 0.0;
    for (int k = 0; k < 3; ++k) {
        const Vertex& a = v[k];
        const Vertex& b = v[(k + 1) % 3];
        double d2 = 0.0;
        for (int i = 0; i < 3; ++i) d2 += std::pow(double(a.position[i]) - b.position[i], 2);
        longest = std::max(longest, d2);
    }
    const double area = triangleArea(v);
    return area > 0.0 ? longest / area : std::numeric_limits<double>::infinity();
}

// What each family is for, asserted on the parsed scenes' data and geometry.
TEST(StressScenes, EveryExtremeFamilyIsProduced) {
    std::set<std::string> seen;
    for (std::uint64_t seed : {1u, 2u})
        for (std::size_t i = 0; i < 96; ++i) {
            const Case c = parsed(seed, i);
            const SceneGeometry g = buildGeometry(c);
            const Vec3d view = normalize(c.camera.center - c.camera.eye);
            switch (stressFamily(i)) {
                case StressFamily::grazing:
                    // The eye within 4 degrees of the plane z = 0, the light within 2.
                    if (std::abs(view.z) <= std::sin(4.01 * 3.14159265 / 180) &&
                        std::abs(c.lights.at(0).position.z) <= std::sin(2.01 * 3.14159265 / 180))
                        seen.insert("grazing");
                    if (c.lights.at(0).position.z == 0.0) seen.insert("light in the plane");
                    break;
                case StressFamily::tiny:
                    if (largestCoordinate(g) < 1e-3 && largestCoordinate(g) > 0)
                        seen.insert("tiny");
                    break;
                case StressFamily::huge:
                    if (largestCoordinate(g) >= 1e4) seen.insert("huge");
                    break;
                case StressFamily::shininess:
                    for (const Object& o : c.objects) {
                        if (o.material.shininess > 128) seen.insert("shininess > 128");
                        if (o.material.shininess == 128) seen.insert("shininess 128");
                    }
                    break;
                case StressFamily::repeat:
                    for (const Vertex& v : g.vertices)
                        if (std::max(v.texcoord[0], v.texcoord[1]) >= 1000 &&
                            c.objects[0].texture->wrapS != TextureWrap::clampToEdge)
                            seen.insert("repeat >= 1000");
                    break;
                case StressFamily::nearPlane: {
                    const double near = std::get<Perspective>(c.camera.projection).near;
                    for (std::size_t t = 0; t < g.vertices.size(); t += 3) {
                        double lo = 1e300, hi = -1e300;
                        for (std::size_t k = t; k < t + 3; ++k) {
                            const Vertex& v = g.vertices[k];
                            const Vec3d p{v.position[0], v.position[1], v.position[2]};
                            const double d = dot(p - c.camera.eye, view);
                            lo = std::min(lo, d);
                            hi = std::max(hi, d);
                        }
                        if (lo < near && hi > near) seen.insert("crosses the near plane");
                        if (lo >= near && lo <= near * (1 + 0x1.0p-9)) seen.insert("touches it");
                    }
                    break;
                }
                case StressFamily::sliver:
                    for (std::size_t t = 0; t < g.vertices.size(); t += 3)
                        if (slimness(&g.vertices[t]) >= 1000 && triangleArea(&g.vertices[t]) > 0)
                            seen.insert("sliver");
                    break;
                case StressFamily::degenerate:
                    for (std::size_t t = 0; t < g.vertices.size(); t += 3)
                        if (triangleArea(&g.vertices[t]) == 0.0) seen.insert("zero area");
                    break;
                case StressFamily::lightOnSurface:
                    for (const Light& l : c.lights) {
                        if (l.position.w == 0.0 || l.space != LightSpace::world) continue;
                        for (const Vertex& v : g.vertices)
                            if (v.position[0] == l.position.x && v.position[1] == l.position.y &&
                                v.position[2] == l.position.z)
                                seen.insert("light at a vertex");
                        if (l.position.z == 0.0 && std::holds_alternative<Quad>(c.objects[0].shape))
                            seen.insert("light on a quad");
                    }
                    break;
                case StressFamily::saturatingLights:
                    if (c.lights.size() == 8 &&
                        std::all_of(c.lights.begin(), c.lights.end(),
                                    [](const Light& l) { return l.diffuse.x >= 0.75; }))
                        seen.insert("8 lights");
                    break;
                case StressFamily::ordinary:
                    seen.insert("ordinary");
                    for (const Object& o : c.objects)
                        if (o.texture && std::holds_alternative<FileImage>(o.texture->source))
                            seen.insert("file texture");
                    break;
            }
        }
    for (const char* what :
         {"grazing", "light in the plane", "tiny", "huge", "shininess > 128", "shininess 128",
          "repeat >= 1000", "crosses the near plane", "touches it", "sliver", "zero area",
          "light at a vertex", "light on a quad", "8 lights", "ordinary", "file texture"})
        EXPECT_TRUE(seen.count(what)) << what;
}

// The reference's nominal image and band are finite on every scene of seed 1's first 48
// (generated textures only: the test reads no file).
TEST(StressScenes, TheReferenceIsFiniteOnTheScenes) {
    for (std::size_t i = 0; i < 48; ++i) {
        const StressScene s = stressScene(1, i, {});
        Result<Case> c = parseCaseText(caseToml(s.c), s.id + ".toml", s.id);
        ASSERT_TRUE(c.ok());
        ASSERT_TRUE(loadTextures(*c).ok()) << s.id;
        const BandImage band = renderReference(*c, buildGeometry(*c), PrecisionProfile{});
        std::optional<NonFiniteValue> bad = firstNonFinite(band);
        EXPECT_FALSE(bad.has_value()) << s.id << ": " << (bad ? describe(*bad) : "");
    }
}

}  // namespace
}  // namespace shadecheck
