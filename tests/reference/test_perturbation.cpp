#include <gtest/gtest.h>

#include "scenes.h"

#include <cmath>

#include "case_parser.h"
#include "geometry.h"
#include "perturbation.h"

namespace shadecheck {
namespace {

using test::litQuad;

Perturbation number(const std::string& key, double v) {
    return Perturbation{key, v, {"t.toml", 1, 1}};
}
Perturbation name(const std::string& key, const std::string& v) {
    return Perturbation{key, v, {"t.toml", 1, 1}};
}

TEST(Perturbation, SetsTheNamedParameterAndDescribesTheChange) {
    Case c = litQuad();
    c.objects[0].material.shininess = 32;
    c.expect = Expectation::fail;
    c.perturbations = {number("objects.0.material.shininess", 33),
                       number("lights.0.spot_cutoff", 31), number("lights.0.position_scale", 1.01),
                       number("lights.0.quadratic_attenuation", 0.5)};
    Case p = perturbedReference(c);
    EXPECT_DOUBLE_EQ(p.objects[0].material.shininess, 33);
    EXPECT_DOUBLE_EQ(p.lights[0].spotCutoff, 31);
    EXPECT_DOUBLE_EQ(p.lights[0].position.z, -1.01);
    EXPECT_DOUBLE_EQ(p.lights[0].position.w, 1);  // only x, y, z scale
    EXPECT_DOUBLE_EQ(p.lights[0].quadraticAttenuation, 0.5);
    EXPECT_TRUE(p.perturbations.empty());
    EXPECT_DOUBLE_EQ(c.objects[0].material.shininess, 32);  // the case itself is unchanged
    EXPECT_EQ(perturbationDescription(c),
              "objects.0.material.shininess 32 -> 33; lights.0.spot_cutoff 180 -> 31; "
              "lights.0.position (0, 0, -1, 1) x 1.01; lights.0.quadratic_attenuation 1 -> 0.5");
}

TEST(Perturbation, ProvokingVertexChangesTheProfileNotTheCase) {
    Case c = litQuad();
    c.perturbations = {name("provoking_vertex", "first")};
    PrecisionProfile gl;
    EXPECT_EQ(perturbedPrecision(c, gl).provokingVertex, PrecisionProfile::ProvokingVertex::first);
    EXPECT_EQ(perturbationDescription(c), "provoking_vertex last -> first");
}

TEST(Perturbation, FilterOfATexture) {
    Case c = litQuad();
    c.objects[0].texture = Texture{};
    c.perturbations = {name("objects.0.texture.min_filter", "nearest")};
    EXPECT_EQ(perturbedReference(c).objects[0].texture->minFilter, TextureFilter::nearest);
    EXPECT_EQ(perturbationDescription(c), "objects.0.texture.min_filter linear -> nearest");
}

TEST(Perturbation, RejectsWhatTheCaseCannotMean) {
    Case c = litQuad();
    PrecisionProfile profile;
    auto fails = [&](const Perturbation& p) {
        Case copy = c;
        return !applyPerturbation(p, copy, profile).ok();
    };
    EXPECT_TRUE(fails(number("lights.1.spot_cutoff", 30)));         // one light only
    EXPECT_TRUE(fails(number("lights.x.spot_cutoff", 30)));         // not an index
    EXPECT_TRUE(fails(number("lights.0.spot_cutoff", 91)));         // [0, 90] or 180
    EXPECT_TRUE(fails(number("lights.0.spot_exponent", 129)));      // [0, 128]
    EXPECT_TRUE(fails(name("lights.0.spot_cutoff", "wide")));       // a number
    EXPECT_TRUE(fails(number("lights.0.colour", 1)));               // no such key
    EXPECT_TRUE(fails(number("objects.0.texture.min_filter", 1)));  // the quad has no texture
    EXPECT_TRUE(fails(name("provoking_vertex", "middle")));
    EXPECT_TRUE(fails(number("camera.fovy", 30)));
    // A positional light with every coefficient 0 has no attenuation (k_c = 1 keeps one).
    EXPECT_FALSE(fails(number("lights.0.quadratic_attenuation", 0)));
    c.lights[0].constantAttenuation = 0.0;
    EXPECT_TRUE(fails(number("lights.0.quadratic_attenuation", 0)));
    EXPECT_FALSE(fails(number("lights.0.spot_cutoff", 180)));
}

TEST(Perturbation, StateKeysChangeTheirStateAndNeedItToMeanSomething) {
    Case c = litQuad();
    PrecisionProfile profile;
    auto apply = [&](Case& target, Perturbation p) {
        return applyPerturbation(p, target, profile);
    };
    Perturbation lequal = name("depth_func", "lequal");
    EXPECT_FALSE(apply(c, lequal).ok());  // the depth test is off
    c.render.depthTest = true;
    Result<std::string> text = apply(c, lequal);
    ASSERT_TRUE(text.ok()) << text.error().message;
    EXPECT_EQ(*text, "depth_func less -> lequal");
    EXPECT_EQ(c.render.depthFunc, DepthFunc::lequal);
    EXPECT_FALSE(apply(c, name("front_face", "cw")).ok());  // one-sided lighting
    c.lightModel.twoSide = true;
    EXPECT_TRUE(apply(c, name("front_face", "cw")).ok());
    EXPECT_EQ(c.render.frontFace, FrontFace::cw);
    // A back material key gives the object a back material of its own, the front's changed.
    Perturbation back{
        "objects.0.back_material.diffuse", std::vector<double>{0.1, 0.2, 0.3}, {"t.toml", 1, 1}};
    text = apply(c, back);
    ASSERT_TRUE(text.ok()) << text.error().message;
    EXPECT_EQ(*text, "objects.0.back_material.diffuse (0.5, 0.5, 0.5, 1) -> (0.1, 0.2, 0.3, 1)");
    ASSERT_TRUE(c.objects[0].backMaterial.has_value());
    EXPECT_DOUBLE_EQ(c.objects[0].backMaterial->diffuse.z, 0.3);
    EXPECT_DOUBLE_EQ(c.objects[0].material.diffuse.z, 0.5);
    EXPECT_FALSE(apply(c, Perturbation{"lights.0.diffuse", true, {"t.toml", 1, 1}}).ok());
    EXPECT_TRUE(apply(c, Perturbation{"light_model.local_viewer", true, {"t.toml", 1, 1}}).ok());
    EXPECT_TRUE(c.lightModel.localViewer);
    EXPECT_EQ(keyPattern("lights.3.spot_cutoff"), "lights.<i>.spot_cutoff");
    EXPECT_EQ(keyPattern("depth_func"), "depth_func");
}

TEST(Perturbation, UnpackAlignmentRereadsTheClientsRows) {
    // A 2x2 RGB texture packed with alignment 1: rows of 6 bytes, 12 in all. Read with
    // alignment 4, row 1 starts at byte 8: the last byte of row 1's first texel, row 1's
    // second texel, then 2 bytes past the client's memory (0).
    Case c = litQuad();
    Texture t;
    t.format = TexelFormat::rgb;
    t.unpackAlignment = 1;
    t.image = {2, 2, TexelFormat::rgb, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}};
    c.objects[0].texture = t;
    PrecisionProfile profile;
    Result<std::string> text =
        applyPerturbation(number("objects.0.texture.unpack_alignment", 4), c, profile);
    ASSERT_TRUE(text.ok()) << text.error().message;
    EXPECT_EQ(*text, "objects.0.texture.unpack_alignment 1 -> 4");
    EXPECT_EQ(c.objects[0].texture->image.texels,
              (std::vector<std::uint8_t>{1, 2, 3, 4, 5, 6, 9, 10, 11, 12, 0, 0}));
    EXPECT_FALSE(
        applyPerturbation(number("objects.0.texture.unpack_alignment", 3), c, profile).ok());
}

TEST(Parser, ReadsAPerturbTableOfANegativeCase) {
    Result<Case> r = parseCaseText(R"(expect = "fail"
[render]
lighting = true
[[lights]]
spot_cutoff = 30
[[objects]]
shape = "quad"
[objects.material]
shininess = 32
[perturb]
"objects.0.material.shininess" = 33
"lights.0.spot_cutoff" = 31.5
provoking_vertex = "first"
)",
                                   "cases/n.toml", "n");
    ASSERT_TRUE(r.ok()) << formatError(r.error());
    ASSERT_EQ(r->perturbations.size(), 3u);
    EXPECT_NE(perturbationDescription(*r).find("objects.0.material.shininess 32 -> 33"),
              std::string::npos);
    EXPECT_NE(perturbationDescription(*r).find("lights.0.spot_cutoff 30 -> 31.5"),
              std::string::npos);
    // Each entry keeps its place in the file, for messages: line 11, column 1 here.
    for (const Perturbation& p : r->perturbations) {
        EXPECT_EQ(p.where.file, "cases/n.toml");
        if (p.key == "objects.0.material.shininess") {
            EXPECT_EQ(p.where.line, 11);
            EXPECT_EQ(p.where.column, 1);
        }
    }
}

}  // namespace
}  // namespace shadecheck
