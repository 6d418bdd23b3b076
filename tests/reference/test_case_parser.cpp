#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "case_parser.h"

namespace shadecheck {
namespace {

Result<Case> parse(const std::string& text) {
    return parseCaseText(text, "cases/t.toml", "t");
}

std::string errorOf(const std::string& text) {
    Result<Case> r = parse(text);
    EXPECT_FALSE(r.ok()) << "expected an error for:\n" << text;
    return r.ok() ? "" : formatError(r.error());
}

const char* kMinimal = R"([[objects]]
shape = "quad"
)";

TEST(CaseParser, DefaultsAreOpenGLs) {
    Result<Case> r = parse(R"(
[render]
lighting = true
[[lights]]
[[lights]]
[[objects]]
shape = "torus"
)");
    ASSERT_TRUE(r.ok()) << formatError(r.error());
    const Case& c = *r;
    EXPECT_FALSE(c.render.depthTest);
    EXPECT_EQ(c.render.shadeModel, ShadeModel::smooth);
    EXPECT_DOUBLE_EQ(c.lightModel.ambient.x, 0.2);
    ASSERT_EQ(c.lights.size(), 2u);
    EXPECT_DOUBLE_EQ(c.lights[0].diffuse.x, 1.0);  // light 0 is white
    EXPECT_DOUBLE_EQ(c.lights[1].diffuse.x, 0.0);  // the others black
    EXPECT_DOUBLE_EQ(c.lights[0].position.z, 1.0);
    EXPECT_DOUBLE_EQ(c.lights[0].position.w, 0.0);
    EXPECT_DOUBLE_EQ(c.lights[0].spotCutoff, 180.0);
    EXPECT_DOUBLE_EQ(c.objects[0].material.diffuse.y, 0.8);
    EXPECT_DOUBLE_EQ(c.objects[0].material.ambient.y, 0.2);
    EXPECT_DOUBLE_EQ(c.objects[0].material.shininess, 0.0);
    EXPECT_EQ(c.id, "t");
}

TEST(CaseParser, ReadsEveryKindOfValue) {
    Result<Case> r = parse(R"(summary = "a torus"
expect = "fail"
[image]
width = 32
height = 16
background = [0.1, 0.2, 0.3]
[camera]
projection = "perspective"
fovy = 30
near = 1
far = 20
eye = [0, 1, 5]
[render]
lighting = true
shade_model = "flat"
depth_test = true
[light_model]
two_side = true
color_control = "separate_specular"
[[lights]]
space = "world"
position = [1, 2, 3, 1]
spot_cutoff = 45.5
quadratic_attenuation = 0.5
[[objects]]
shape = "torus"
R1 = 2
R2 = 0.5
N1 = 48
N2 = 3
rotate = [30, 1, 0, 0]
[objects.material]
shininess = 128
specular = [1, 1, 1, 0.5]
[objects.back_material]
diffuse = [1, 0, 0]
)");
    ASSERT_TRUE(r.ok()) << formatError(r.error());
    const Case& c = *r;
    EXPECT_EQ(c.summary, "a torus");
    EXPECT_EQ(c.expect, Expectation::fail);
    EXPECT_EQ(c.width, 32);
    EXPECT_DOUBLE_EQ(c.background.w, 1.0);  // RGB: alpha 1
    ASSERT_TRUE(std::holds_alternative<Perspective>(c.camera.projection));
    EXPECT_DOUBLE_EQ(std::get<Perspective>(c.camera.projection).fovyDegrees, 30.0);
    EXPECT_EQ(c.lights[0].space, LightSpace::world);
    EXPECT_DOUBLE_EQ(c.lights[0].spotCutoff, 45.5);
    EXPECT_TRUE(c.lightModel.twoSide);
    const Torus& t = std::get<Torus>(c.objects[0].shape);
    EXPECT_EQ(t.N1, 48);
    EXPECT_DOUBLE_EQ(t.R2, 0.5);
    EXPECT_DOUBLE_EQ(c.objects[0].material.specular.w, 0.5);
    ASSERT_TRUE(c.objects[0].backMaterial.has_value());
    EXPECT_DOUBLE_EQ(c.objects[0].backMaterial->diffuse.x, 1.0);
}

TEST(CaseParser, SyntaxErrorGivesFileLineColumn) {
    std::string e = errorOf("[image]\nwidth = = 3\n");
    EXPECT_EQ(e.rfind("cases/t.toml:2:", 0), 0u) << e;
    EXPECT_NE(e.find("syntax"), std::string::npos) << e;
}

// Found by fuzzing (tests/fuzz): toml++ places an error at the end of a text that ends in a
// newline past the end of its last line ("a = [1\n": 1:8, with "\r\n": 1:9). The place is
// on the line, just after its last character (6 code points: column 7).
TEST(CaseParser, SyntaxErrorAtTheEndIsPlacedOnTheLastLine) {
    EXPECT_EQ(errorOf("a = [1").rfind("cases/t.toml:1:7: ", 0), 0u);
    EXPECT_EQ(errorOf("a = [1\n").rfind("cases/t.toml:1:7: ", 0), 0u) << errorOf("a = [1\n");
    EXPECT_EQ(errorOf("a = [1\r\n").rfind("cases/t.toml:1:7: ", 0), 0u) << errorOf("a = [1\r\n");
    // Columns count code points: "\xC3\xA9" is one.
    std::string e = errorOf("x = 1\na = [\"\xC3\xA9\",\n");
    EXPECT_EQ(e.rfind("cases/t.toml:2:10: ", 0), 0u) << e;
}

TEST(CaseParser, UnknownKeyIsReportedWhereItStands) {
    std::string e = errorOf("[image]\nwidth = 8\n  colour = 3\n[[objects]]\nshape = \"quad\"\n");
    EXPECT_EQ(e, "cases/t.toml:3:3: unknown key 'image.colour'") << e;
}

TEST(CaseParser, NegativeShininessIsOutOfRange) {
    std::string e = errorOf(R"([render]
lighting = true
[[objects]]
shape = "sphere"
[objects.material]
shininess = -1
)");
    EXPECT_EQ(e.rfind("cases/t.toml:6:13: 'objects[0].material.shininess' = -1 is out of range", 0),
              0u)
        << e;
}

TEST(CaseParser, OutOfRangeValues) {
    EXPECT_NE(errorOf("[[objects]]\nshape = \"torus\"\nN1 = 2\n")
                  .find("cases/t.toml:3:6: 'objects[0].N1' = 2 is out of range"),
              std::string::npos);
    EXPECT_NE(errorOf(std::string("[image]\nwidth = 0\n") + kMinimal)
                  .find("cases/t.toml:2:9: 'image.width' = 0"),
              std::string::npos);
    std::string spot = errorOf(
        std::string("[render]\nlighting = true\n[[lights]]\nspot_cutoff = 95\n") + kMinimal);
    EXPECT_NE(spot.find("4:15:"), std::string::npos) << spot;
    EXPECT_NE(spot.find("[0, 90], or 180"), std::string::npos) << spot;
    EXPECT_TRUE(
        parse(std::string("[render]\nlighting = true\n[[lights]]\nspot_cutoff = 180\n") + kMinimal)
            .ok());
    EXPECT_NE(errorOf(std::string("[render]\nlighting = true\n[[lights]]\nspot_exponent = 200\n") +
                      kMinimal)
                  .find("out of range"),
              std::string::npos);
}

TEST(CaseParser, WrongTypes) {
    EXPECT_NE(
        errorOf(std::string("[image]\nwidth = \"wide\"\n") + kMinimal).find("must be an integer"),
        std::string::npos);
    EXPECT_NE(
        errorOf(std::string("[render]\nlighting = 1\n") + kMinimal).find("must be true or false"),
        std::string::npos);
    EXPECT_NE(errorOf(std::string("[image]\nbackground = [1, 2]\n") + kMinimal)
                  .find("array of 4 or 3 numbers"),
              std::string::npos);
    EXPECT_NE(errorOf("[[objects]]\nshape = \"cube\"\n").find("must be one of"), std::string::npos);
}

// Found by fuzzing (tests/fuzz): an empty array was taken for a vector of no alternative
// length, and reading its first number crashed the run (SIGSEGV).
TEST(CaseParser, AnEmptyArrayIsNotAVector) {
    const std::string lit = "[render]\nlighting = true\n";
    for (const std::string& text :
         {std::string("[camera]\neye = []\n") + kMinimal,
          std::string("[image]\nbackground = []\n") + kMinimal,
          lit + "[[lights]]\nposition = []\n" + kMinimal,
          std::string("[[objects]]\nshape = \"quad\"\ntranslate = []\n"),
          std::string("[[objects]]\nshape = \"quad\"\nrotate = []\n"),
          std::string("[[objects]]\nshape = \"quad\"\nsize = []\n"),
          std::string("[[objects]]\nshape = \"quad\"\ntexcoord_scale = []\n")}) {
        const std::string e = errorOf(text);
        EXPECT_NE(e.find("must be an array of"), std::string::npos) << text << "\n" << e;
    }
    const std::string e = errorOf(std::string("[camera]\neye = []\n") + kMinimal);
    EXPECT_EQ(e.rfind("cases/t.toml:2:7: 'camera.eye' must be an array of 3 numbers", 0), 0u) << e;
}

TEST(CaseParser, UnusedParametersAreErrors) {
    std::string e = errorOf("[[lights]]\n[[objects]]\nshape = \"quad\"\n");
    EXPECT_NE(e.find("cases/t.toml:1:1: 'lights' is unused: lighting is off"), std::string::npos)
        << e;
    std::string color =
        errorOf("[render]\nlighting = true\n[[objects]]\nshape = \"quad\"\ncolor = [1, 0, 0]\n");
    EXPECT_NE(color.find("'objects[0].color' is unused"), std::string::npos) << color;
    std::string fovy = errorOf(std::string("[camera]\nfovy = 40\n") + kMinimal);
    EXPECT_NE(fovy.find("'camera.fovy' is unused: it belongs to a perspective camera"),
              std::string::npos)
        << fovy;
}

TEST(CaseParser, EveryProblemOfAFileIsReported) {
    std::string e =
        errorOf("[image]\nwidth = -1\nheight = 0\nbogus = 1\n[[objects]]\nshape = \"quad\"\n");
    EXPECT_NE(e.find(":2:"), std::string::npos) << e;
    EXPECT_NE(e.find(":3:"), std::string::npos) << e;
    EXPECT_NE(e.find(":4:"), std::string::npos) << e;
}

TEST(CaseParser, TexturesAndShadingVariants) {
    Result<Case> r = parse(R"([render]
lighting = true
shade_model = "phong"
texcoord_interpolation = "affine"
specular_model = "phong"
diffuse_falloff = "inverse-distance"
spot_factor = "lecture"
[[objects]]
shape = "plane"
[objects.texture]
source = "checker"
squares = [4, 2]
width = 2
height = 3
format = "rgb"
unpack_alignment = 1
min_filter = "nearest"
wrap_s = "clamp_to_edge"
wrap_t = "mirrored_repeat"
env_mode = "replace"
[objects.normal_map]
source = "file"
path = "bumps.png"
)");
    ASSERT_TRUE(r.ok()) << formatError(r.error());
    const Case& c = *r;
    EXPECT_EQ(c.render.shadeModel, ShadeModel::phong);
    EXPECT_EQ(c.render.texcoordInterpolation, TexcoordInterpolation::affine);
    EXPECT_EQ(c.render.specularModel, SpecularModel::phong);
    EXPECT_EQ(c.render.diffuseFalloff, DiffuseFalloff::inverseDistance);
    EXPECT_EQ(c.render.spotFactor, SpotFactor::lecture);
    ASSERT_TRUE(c.objects[0].texture.has_value());
    const Texture& t = *c.objects[0].texture;
    EXPECT_EQ(std::get<CheckerImage>(t.source).squaresX, 4);
    EXPECT_EQ(t.width, 2);
    EXPECT_EQ(t.format, TexelFormat::rgb);
    EXPECT_EQ(t.unpackAlignment, 1);
    EXPECT_EQ(t.minFilter, TextureFilter::nearest);
    EXPECT_EQ(t.magFilter, TextureFilter::linear);  // documented default
    EXPECT_EQ(t.wrapS, TextureWrap::clampToEdge);
    EXPECT_EQ(t.wrapT, TextureWrap::mirroredRepeat);
    EXPECT_EQ(t.envMode, TextureEnvMode::replace);
    ASSERT_TRUE(c.objects[0].normalMap.has_value());
    EXPECT_EQ(std::get<FileImage>(c.objects[0].normalMap->source).path, "bumps.png");
}

TEST(CaseParser, TextureMistakes) {
    std::string align =
        errorOf(std::string(kMinimal) + "[objects.texture]\nunpack_alignment = 3\n");
    EXPECT_NE(align.find("must be 1, 2, 4 or 8"), std::string::npos) << align;
    std::string size =
        errorOf(std::string(kMinimal) +
                "[objects.texture]\nsource = \"file\"\npath = \"a.png\"\nwidth = 4\n");
    EXPECT_NE(
        size.find(
            "'objects[0].texture.width' is unused: a file texture takes the size of its image"),
        std::string::npos)
        << size;
    std::string zero = errorOf(std::string(kMinimal) + "[objects.texture]\nwidth = 0\n");
    EXPECT_NE(zero.find("'objects[0].texture.width' = 0 is out of range"), std::string::npos)
        << zero;
    std::string nm = errorOf(std::string(kMinimal) + "[objects.normal_map]\n");
    EXPECT_NE(nm.find("'objects[0].normal_map' is unused"), std::string::npos) << nm;
    std::string variant = errorOf(std::string("[render]\nspecular_model = \"phong\"\n") + kMinimal);
    EXPECT_NE(variant.find("'render.specular_model' is unused: lighting is off"), std::string::npos)
        << variant;
}

TEST(CaseParser, PerturbErrorsNameTheirLineAndColumn) {
    const std::string lit = R"([render]
lighting = true
[[lights]]
position = [0, 0, 1, 1]
quadratic_attenuation = 1
constant_attenuation = 0
[[objects]]
shape = "quad"
)";
    // Only a negative case may change its reference.
    std::string e = errorOf(lit + "[perturb]\n\"lights.0.spot_cutoff\" = 31\n");
    EXPECT_NE(e.find("cases/t.toml:9:1: 'perturb' is unused"), std::string::npos) << e;
    const std::string negative = "expect = \"fail\"\n" + lit + "[perturb]\n";
    // Line 11, column 1 is the entry's key: 1 expect, 2-9 the scene, 10 [perturb].
    e = errorOf(negative + "\"lights.1.spot_cutoff\" = 31\n");
    EXPECT_NE(e.find("cases/t.toml:11:1: perturb: index 1 is past the case's 1 lights"),
              std::string::npos)
        << e;
    e = errorOf(negative + "\"lights.0.spot_cutoff\" = 95\n");
    EXPECT_NE(e.find(":11:1: perturb: 'lights.0.spot_cutoff' = 95 is out of range"),
              std::string::npos)
        << e;
    e = errorOf(negative + "\"lights.0.quadratic_attenuation\" = 0\n");
    EXPECT_NE(e.find("every attenuation coefficient"), std::string::npos) << e;
    e = errorOf(negative + "\"objects.0.material.gloss\" = 3\n");
    EXPECT_NE(e.find("unknown perturbation key 'objects.0.material.gloss'"), std::string::npos)
        << e;
    e = errorOf(negative + "provoking_vertex = 1\n");
    EXPECT_NE(e.find("'provoking_vertex' takes one of \"first\", \"last\""), std::string::npos)
        << e;
    // An unquoted dotted key is a TOML table: the message says how to write it.
    e = errorOf(negative + "lights.0.spot_cutoff = 31\n");
    EXPECT_NE(e.find("write a dotted key in quotes"), std::string::npos) << e;
    e = errorOf(negative);
    EXPECT_NE(e.find("'perturb' is empty"), std::string::npos) << e;
    EXPECT_TRUE(parse(negative + "\"lights.0.position_scale\" = 1.01\n").ok());
}

TEST(CaseParser, DepthFunctionAndFrontFace) {
    // GL's initial values: GL_LESS, GL_CCW.
    Result<Case> r = parse(kMinimal);
    ASSERT_TRUE(r.ok()) << formatError(r.error());
    EXPECT_EQ(r->render.depthFunc, DepthFunc::less);
    EXPECT_EQ(r->render.frontFace, FrontFace::ccw);
    for (const auto& [name, f] : depthFuncNames()) {
        r = parse("[render]\ndepth_test = true\ndepth_func = \"" + name + "\"\n" + kMinimal);
        ASSERT_TRUE(r.ok()) << formatError(r.error());
        EXPECT_EQ(r->render.depthFunc, f) << name;
    }
    r = parse(R"([render]
lighting = true
front_face = "cw"
[light_model]
two_side = true
[[objects]]
shape = "quad"
)");
    ASSERT_TRUE(r.ok()) << formatError(r.error());
    EXPECT_EQ(r->render.frontFace, FrontFace::cw);
    std::string e = errorOf("[render]\ndepth_func = \"lequal\"\n" + std::string(kMinimal));
    EXPECT_NE(e.find("cases/t.toml:2:14: 'render.depth_func' is unused: the depth test is off"),
              std::string::npos)
        << e;
    e = errorOf("[render]\ndepth_test = true\ndepth_func = \"le\"\n" + std::string(kMinimal));
    EXPECT_NE(e.find("'render.depth_func' must be one of \"never\", \"less\""), std::string::npos)
        << e;
    // The suite never culls: without two-sided lighting the front face means nothing.
    e = errorOf("[render]\nlighting = true\nfront_face = \"cw\"\n" + std::string(kMinimal));
    EXPECT_NE(e.find("cases/t.toml:3:14: 'render.front_face' is unused"), std::string::npos) << e;
}

TEST(CaseParser, PerturbValuesOfEveryKind) {
    Result<Case> r = parse(R"(expect = "fail"
[render]
lighting = true
depth_test = true
[light_model]
two_side = true
[[lights]]
[[objects]]
shape = "quad"
[perturb]
depth_func = "lequal"
front_face = "cw"
"light_model.local_viewer" = true
"lights.0.diffuse" = [0.5, 0.25, 1]
"objects.0.back_material.emission" = [0.1, 0.2, 0.3, 1]
viewport_flip_y = true
)");
    ASSERT_TRUE(r.ok()) << formatError(r.error());
    ASSERT_EQ(r->perturbations.size(), 6u);
    std::string e = errorOf(R"(expect = "fail"
[render]
lighting = true
[[objects]]
shape = "quad"
[perturb]
"lights.0.diffuse" = [0.5, "red", 1]
)");
    EXPECT_NE(e.find("cases/t.toml:7:1: 'perturb.lights.0.diffuse' must be a number"),
              std::string::npos)
        << e;
}

TEST(CaseParser, CaseIdsAreDottedPaths) {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / "shadecheck-test-ids";
    fs::remove_all(dir);
    fs::create_directories(dir / "lighting" / "spot");
    std::ofstream(dir / "lighting" / "spot" / "cutoff.toml") << kMinimal;
    std::ofstream(dir / "quad.toml") << kMinimal;
    std::ofstream(dir / "notes.txt") << "not a case";
    Result<std::vector<CaseFile>> files = findCaseFiles(dir.string());
    ASSERT_TRUE(files.ok());
    ASSERT_EQ(files->size(), 2u);
    EXPECT_EQ((*files)[0].id, "lighting.spot.cutoff");
    EXPECT_EQ((*files)[1].id, "quad");
    EXPECT_TRUE(parseCaseFile((*files)[0].path, (*files)[0].id).ok());
    fs::remove_all(dir);
    EXPECT_FALSE(findCaseFiles(dir.string()).ok());
}

// A symbolic link to itself (ELOOP) or to nothing is a case file that cannot be read: listed,
// and its reading fails with its path, while the walk and the other cases go on.
TEST(CaseParser, ALinkThatCannotBeFollowedIsACaseFileThatCannotBeRead) {
    namespace fs = std::filesystem;
    fs::path dir = fs::temp_directory_path() / "shadecheck-test-links";
    fs::remove_all(dir);
    fs::create_directories(dir / "x");
    std::ofstream(dir / "good.toml") << kMinimal;
    fs::create_symlink("self.toml", dir / "x" / "self.toml");
    fs::create_symlink("nowhere.toml", dir / "x" / "dangling.toml");
    fs::create_directory_symlink("..", dir / "x" / "up");  // a folder loop, not followed
    Result<std::vector<CaseFile>> files = findCaseFiles(dir.string());
    ASSERT_TRUE(files.ok()) << formatError(files.error());
    ASSERT_EQ(files->size(), 3u);
    EXPECT_EQ((*files)[0].id, "good");
    EXPECT_EQ((*files)[1].id, "x.dangling");
    EXPECT_EQ((*files)[2].id, "x.self");
    EXPECT_TRUE(parseCaseFile((*files)[0].path, (*files)[0].id).ok());
    for (std::size_t i = 1; i < 3; ++i) {
        Result<Case> c = parseCaseFile((*files)[i].path, (*files)[i].id);
        ASSERT_FALSE(c.ok());
        EXPECT_EQ(formatError(c.error()), (*files)[i].path + ":1:1: cannot open the file");
    }
    fs::remove_all(dir);
}

}  // namespace
}  // namespace shadecheck
