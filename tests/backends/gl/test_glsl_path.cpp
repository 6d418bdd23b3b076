// The GLSL path of the GL backends (glsl_path.h) on llvmpipe, softpipe and zink: the cases
// fixed function cannot express drawn within the reference's band, the same verdict as the
// fixed-function path where both can draw a case, one program per context and no objects
// left behind by a case, and a shader that does not compile as an Error.
//
// Mesa loads one Gallium driver per process: ctest runs each test in its own process. By
// hand, filter to one driver a run (test_gl_glsl --gtest_filter='*llvmpipe*').
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "case_loader.h"
#include "gl_driver_fixture.h"
#include "glsl_path.h"
#include "judge.h"
#include "pipeline.h"

namespace shadecheck {
namespace {

// A case of the suite, by id (cases/<id>.toml), with its textures.
Case suiteCase(const std::string& id) {
    Result<Case> c = loadCase(std::string(SHADECHECK_SOURCE_CASES) + "/" + id + ".toml", id);
    EXPECT_TRUE(c.ok()) << (c ? "" : c.error().message);
    return c ? std::move(*c) : Case{};
}

// The GL backend of the test's driver (gl_driver_fixture.h), judged as `shadecheck run` does.
class GlslDriver : public gl_test::GlDriver {
  protected:
    // `c` drawn on `path` and judged against the reference's band under the backend's
    // precision profile, as `shadecheck run` judges it; nullopt (with a failure) when the
    // render or the judge fails.
    std::optional<PixelJudgement> judged(const Case& c, const std::string& path) {
        const SceneGeometry geometry = buildGeometry(c);
        Result<Image> image = backend_->render(c, geometry, path);
        EXPECT_TRUE(image.ok()) << c.id << " on " << path << ": "
                                << (image ? "" : image.error().message);
        if (!image) return std::nullopt;
        const BandImage band = renderReference(c, geometry, backend_->describe().precision);
        Result<PixelJudgement> j = judge(band, *image, JudgeMode::band);
        EXPECT_TRUE(j.ok()) << (j ? "" : j.error().message);
        if (!j) return std::nullopt;
        return std::move(*j);
    }

    // The suite's case `id` passes on the GLSL path.
    void expectGlslPasses(const std::string& id) { expectGlslPasses(suiteCase(id)); }
    void expectGlslPasses(const Case& c) {
        const std::string& id = c.id;
        ASSERT_EQ(backend_->unsupportedReason(c, kGlslPath), std::nullopt) << id;
        std::optional<PixelJudgement> j = judged(c, kGlslPath);
        ASSERT_TRUE(j.has_value()) << id;
        EXPECT_TRUE(j->pass()) << id << ": " << j->pixelsOutsideBand << " of " << j->pixels
                               << " pixels outside the band, worst at (" << j->worst.x << ", "
                               << j->worst.y << ")";
        EXPECT_GT(j->pixels, 0u) << id;
    }
};

// Every GL backend has both paths, fixed function first; fixed function vetoes what it cannot
// express, the GLSL path nothing; a path the backend lacks is a reason and an Error.
TEST_P(GlslDriver, HasBothPaths) {
    const BackendInfo& info = backend_->describe();
    EXPECT_EQ(info.paths, (std::vector<std::string>{"fixed-function", "glsl"}));
    const Case phong = suiteCase("shading/torus_phong");
    EXPECT_NE(backend_->unsupportedReason(phong, kFixedFunctionPath), std::nullopt);
    EXPECT_EQ(backend_->unsupportedReason(phong, kGlslPath), std::nullopt);
    const auto reason = backend_->unsupportedReason(phong, "vulkan");
    ASSERT_TRUE(reason.has_value());
    EXPECT_NE(reason->find("no path \"vulkan\""), std::string::npos) << *reason;
    Result<Image> image = backend_->render(phong, buildGeometry(phong), "vulkan");
    ASSERT_FALSE(image.ok());
    EXPECT_NE(image.error().message.find("no path"), std::string::npos) << image.error().message;
}

// Per-pixel lighting (lecture section 8).
TEST_P(GlslDriver, PhongShadingWithinTheBand) {
    expectGlslPasses("shading/torus_phong");
}

// A tangent-space normal map under Phong shading, as the suite's case has it (LINEAR) and
// sampled NEAREST, so that each pixel's normal is one texel's exactly. Under LINEAR llvmpipe's
// (and so zink's and lavapipe's) AoS sampler returns the filtered value rounded to 8 bits,
// which the band allows (PrecisionProfile::filteredValueBits) and the normal map amplifies.
TEST_P(GlslDriver, NormalMapWithinTheBand) {
    Case c = suiteCase("shading/phong_normal_map");
    ASSERT_TRUE(c.objects.at(0).normalMap.has_value());
    expectGlslPasses(c);
    c.objects[0].normalMap->minFilter = TextureFilter::nearest;
    c.objects[0].normalMap->magFilter = TextureFilter::nearest;
    expectGlslPasses(c);
    // The map tilts the lighting: the same case without it is a different image.
    const SceneGeometry geometry = buildGeometry(c);
    Result<Image> mapped = backend_->render(c, geometry, kGlslPath);
    c.objects[0].normalMap.reset();
    Result<Image> flat = backend_->render(c, geometry, kGlslPath);
    ASSERT_TRUE(mapped.ok() && flat.ok());
    EXPECT_NE(mapped->rgba, flat->rgba);
}

// noperspective texture coordinates on a receding plane.
TEST_P(GlslDriver, AffineTexturingWithinTheBand) {
    expectGlslPasses("texture/affine_receding_plane");
}

// The lecture's variants of the lighting equation, and a shininess GL_SHININESS refuses.
TEST_P(GlslDriver, LectureVariantsWithinTheBand) {
    expectGlslPasses("lighting/variant_classic_phong_specular");
    expectGlslPasses("lighting/variant_inverse_distance_diffuse");
    expectGlslPasses("lighting/variant_spot_without_exponent");
    expectGlslPasses("robustness/shininess_1024_extension");
}

// Where fixed function can draw a case, both paths pass it: flat shading (the last vertex's
// color on both), Gouraud with a spot light, a lit texture, two-sided lighting, separate
// specular after the texture, and a perspective-correct texture.
TEST_P(GlslDriver, BothPathsGiveTheSameVerdict) {
    for (const char* id :
         {"shading/torus_flat", "lighting/spot_cutoff_30_exponent_16", "texture/modulate_lit_torus",
          "lighting/two_sided", "texture/separate_specular_after_texture",
          "texture/perspective_receding_plane"}) {
        const Case c = suiteCase(id);
        ASSERT_EQ(backend_->unsupportedReason(c, kFixedFunctionPath), std::nullopt) << id;
        std::optional<PixelJudgement> fixed = judged(c, kFixedFunctionPath);
        std::optional<PixelJudgement> glsl = judged(c, kGlslPath);
        ASSERT_TRUE(fixed.has_value() && glsl.has_value()) << id;
        EXPECT_TRUE(fixed->pass()) << id << " fixed function: " << fixed->pixelsOutsideBand;
        EXPECT_TRUE(glsl->pass()) << id << " GLSL: " << glsl->pixelsOutsideBand;
    }
}

// Names 1..kScan: Mesa gives out the lowest free names, so a leaked object of a case is
// among the first few.
constexpr GLuint kScan = 256;

std::vector<GLuint> liveNames(GLboolean (*isObject)(GLuint)) {
    std::vector<GLuint> names;
    for (GLuint n = 1; n <= kScan; ++n)
        if (isObject(n)) names.push_back(n);
    return names;
}

GLboolean isProgram(GLuint n) {
    return glIsProgram(n);
}
GLboolean isTexture(GLuint n) {
    return glIsTexture(n);
}
GLboolean isBuffer(GLuint n) {
    return glIsBuffer(n);
}
GLboolean isVertexArray(GLuint n) {
    return glIsVertexArray(n);
}

// The program is made once per context and kept; a case's buffers, vertex array and textures
// (here a color texture and a normal map) are gone after it, nothing is left bound, and the
// fixed-function path draws correctly after it on the same context.
TEST_P(GlslDriver, ProgramsPersistAndCaseObjectsDoNotLeak) {
    const Case mapped = suiteCase("shading/phong_normal_map");
    const Case textured = suiteCase("texture/modulate_lit_torus");
    ASSERT_TRUE(mapped.objects.at(0).normalMap.has_value());
    ASSERT_TRUE(textured.objects.at(0).texture.has_value());
    std::optional<std::vector<GLuint>> programs;
    for (const Case* c : {&mapped, &textured, &mapped}) {
        ASSERT_TRUE(backend_->render(*c, buildGeometry(*c), kGlslPath).ok()) << c->id;
        // The backend's context is still current.
        const std::vector<GLuint> now = liveNames(isProgram);
        EXPECT_EQ(now.size(), 1u) << c->id;
        if (programs) {
            EXPECT_EQ(now, *programs) << c->id << ": the program was made again";
        }
        programs = now;
        EXPECT_EQ(liveNames(isTexture), std::vector<GLuint>{}) << c->id;
        EXPECT_EQ(liveNames(isBuffer), std::vector<GLuint>{}) << c->id;
        EXPECT_EQ(liveNames(isVertexArray), std::vector<GLuint>{}) << c->id;
        GLint current = -1, vertexArray = -1, arrayBuffer = -1, uniformBuffer = -1;
        glGetIntegerv(GL_CURRENT_PROGRAM, &current);
        glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray);
        glGetIntegerv(GL_ARRAY_BUFFER_BINDING, &arrayBuffer);
        glGetIntegerv(GL_UNIFORM_BUFFER_BINDING, &uniformBuffer);
        EXPECT_EQ(current, 0);
        EXPECT_EQ(vertexArray, 0);
        EXPECT_EQ(arrayBuffer, 0);
        EXPECT_EQ(uniformBuffer, 0);
        EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    }
    std::optional<PixelJudgement> fixed = judged(textured, kFixedFunctionPath);
    ASSERT_TRUE(fixed.has_value());
    EXPECT_TRUE(fixed->pass()) << fixed->pixelsOutsideBand << " pixels outside the band";
}

// A shader that does not compile, or a program that does not link, is an Error with the
// stage and the driver's info log, and leaves no object behind; the path's own program
// still compiles on the same context afterwards.
TEST_P(GlslDriver, CompileAndLinkErrorsAreErrors) {
    const Case c = suiteCase("shading/torus_gouraud");
    ASSERT_TRUE(backend_->render(c, buildGeometry(c), kFixedFunctionPath).ok());  // current now
    const std::vector<GLuint> before = liveNames(isProgram);

    std::vector<std::string> broken = glslVertexSources();
    broken.push_back("void main() { this is not GLSL; }\n");
    Result<GlslProgram> vertex = compileGlslProgram(broken, glslFragmentSources());
    ASSERT_FALSE(vertex.ok());
    EXPECT_NE(vertex.error().message.find("vertex shader did not compile"), std::string::npos)
        << vertex.error().message;
    EXPECT_NE(vertex.error().message.find("rror"), std::string::npos)  // the driver's log
        << vertex.error().message;

    Result<GlslProgram> fragment = compileGlslProgram(
        glslVertexSources(), {"#version 330\nout vec4 color;\nvoid main() { color = 1; }\n"});
    ASSERT_FALSE(fragment.ok());
    EXPECT_NE(fragment.error().message.find("fragment shader did not compile"), std::string::npos)
        << fragment.error().message;

    // Both stages compile, but the vertex stage has no main: a link error (GLSL 3.30 2.1).
    Result<GlslProgram> link = compileGlslProgram(
        {"#version 330\nvoid notMain() { gl_Position = vec4(0.0); }\n"}, glslFragmentSources());
    ASSERT_FALSE(link.ok());
    EXPECT_NE(link.error().message.find("did not link"), std::string::npos) << link.error().message;

    // A program that links but lacks the block the path feeds.
    Result<GlslProgram> blockless =
        compileGlslProgram({"#version 330\nvoid main() { gl_Position = vec4(0.0); }\n"},
                           {"#version 330\nout vec4 color;\nvoid main() { color = vec4(1.0); }\n"});
    ASSERT_FALSE(blockless.ok());
    EXPECT_NE(blockless.error().message.find("no uniform block Scene"), std::string::npos)
        << blockless.error().message;

    EXPECT_EQ(liveNames(isProgram), before);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
    Result<GlslProgram> good = compileGlslProgram(glslVertexSources(), glslFragmentSources());
    ASSERT_TRUE(good.ok()) << good.error().message;
    glDeleteProgram(good->name);
}

INSTANTIATE_TEST_SUITE_P(Gallium, GlslDriver, ::testing::Values("llvmpipe", "softpipe", "zink"),
                         [](const ::testing::TestParamInfo<std::string>& driver) {
                             return driver.param;
                         });

}  // namespace
}  // namespace shadecheck
