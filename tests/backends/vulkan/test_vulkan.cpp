// The Vulkan backend on lavapipe: the device, exact unlit and textured colors, the lighting
// equation, and flat shading's provoking vertex. Every test is skipped, with the reason,
// where no Vulkan device can start (machines without Vulkan pass).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <string>

#include "geometry.h"
#include "image.h"
#include "texture.h"
#include "vulkan_backend.h"

namespace shadecheck {
namespace {

class VulkanTest : public ::testing::Test {
  protected:
    void SetUp() override {
        Result<std::unique_ptr<Backend>> b = createVulkanBackend("vk-lavapipe");
        if (!b) GTEST_SKIP() << "no Vulkan device: " << b.error().message;
        backend_ = std::move(*b);
    }

    // A 2x2 quad filling the default orthographic view.
    static Case quadCase(int size) {
        Case c;
        c.id = "test.quad";
        c.width = c.height = size;
        c.objects.push_back(Object{});
        c.objects[0].shape = Quad{};
        return c;
    }

    Image render(const Case& c, const SceneGeometry& g) {
        Result<Image> image = backend_->render(c, g);
        EXPECT_TRUE(image.ok()) << (image ? "" : image.error().message);
        return image ? *image : Image(c.width, c.height);
    }

    std::unique_ptr<Backend> backend_;
};

void expectPixel(const Image& image, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                 std::uint8_t a, int tolerance = 0) {
    const std::uint8_t* p = image.pixel(x, y);
    const std::uint8_t want[4] = {r, g, b, a};
    for (int ch = 0; ch < 4; ++ch)
        EXPECT_LE(std::abs(int{p[ch]} - int{want[ch]}), tolerance)
            << "pixel (" << x << ", " << y << ") channel " << ch << ": " << int{p[ch]}
            << ", expected " << int{want[ch]};
}

TEST_F(VulkanTest, DeviceIsLlvmpipe) {
    const BackendInfo& info = backend_->describe();
    EXPECT_EQ(info.name, "vk-lavapipe");
    EXPECT_EQ(info.api, "vulkan");
    EXPECT_NE(info.renderer.find("llvmpipe"), std::string::npos) << info.renderer;
    EXPECT_GE(info.precision.subpixelBits, 4);
    EXPECT_EQ(info.precision.colorBits, 8);
    EXPECT_EQ(info.precision.filteredValueBits, 8);
    const PrecisionProfile::Reasons& r = info.precision.reasons;
    for (const std::string* reason : {&r.subpixel, &r.subtexel, &r.filteredValue, &r.color,
                                      &r.relativeError, &r.provokingVertex})
        EXPECT_FALSE(reason->empty());
    EXPECT_NE(r.subtexel.find("subTexelPrecisionBits"), std::string::npos) << r.subtexel;
}

TEST_F(VulkanTest, UnlitQuadIsTheExactColor) {
    Case c = quadCase(8);
    c.objects[0].color = {0.2, 0.4, 0.6, 1.0};
    const Image image = render(c, buildGeometry(c));
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x)
            expectPixel(image, x, y, toUnorm8(0.2), toUnorm8(0.4), toUnorm8(0.6), 255);
}

TEST_F(VulkanTest, LitQuadUnderDirectionalLightMatchesTheEquation) {
    Case c = quadCase(8);
    c.render.lighting = true;
    Light light = Light::defaults(0);
    light.position = {0.0, 1.0, 1.0, 0.0};  // 45 degrees from the normal
    c.lights.push_back(light);
    // e + a_cm a_cs + d_cm d_cl (n . l): 0 + 0.2 * 0.2 + 0.8 * 1 * cos(45 degrees); the
    // specular material is black.
    const double expected = 0.2 * 0.2 + 0.8 * std::sqrt(0.5);
    const std::uint8_t v = toUnorm8(expected);
    const Image image = render(c, buildGeometry(c));
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) expectPixel(image, x, y, v, v, v, 255, 1);
}

TEST_F(VulkanTest, FlatShadingTakesTheProvokingVertex) {
    Case c = quadCase(16);
    c.render.shadeModel = ShadeModel::flat;
    // One counter-clockwise triangle: red, green, blue.
    SceneGeometry g;
    const float colors[3][4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 1}};
    const float positions[3][3] = {{-1, -1, 0}, {1, -1, 0}, {-1, 1, 0}};
    for (int i = 0; i < 3; ++i) {
        Vertex v{};
        for (int k = 0; k < 3; ++k) v.position[k] = positions[i][k];
        v.normal[2] = 1.0f;
        for (int k = 0; k < 4; ++k) v.color[k] = colors[i][k];
        g.vertices.push_back(v);
    }
    g.draws.push_back(Draw{0, 3, 0});
    const Image image = render(c, g);
    const bool last =
        backend_->describe().precision.provokingVertex == PrecisionProfile::ProvokingVertex::last;
    // A pixel well inside the triangle (lower left; row 0 is the top).
    if (last)
        expectPixel(image, 3, 12, 0, 0, 255, 255);
    else
        expectPixel(image, 3, 12, 255, 0, 0, 255);
    // lavapipe has VK_EXT_provoking_vertex: GL's last vertex.
    EXPECT_TRUE(last) << backend_->describe().precision.reasons.provokingVertex;
}

TEST_F(VulkanTest, TexturedQuadNearest2x2IsExact) {
    Case c = quadCase(4);
    Texture tex;
    tex.source = CheckerImage{2, 2, {0.0, 0.0, 0.0, 1.0}, {1.0, 1.0, 1.0, 1.0}};
    tex.width = tex.height = 2;
    tex.minFilter = tex.magFilter = TextureFilter::nearest;
    tex.image = generateTexels(tex);
    c.objects[0].texture = tex;
    const Image image = render(c, buildGeometry(c));
    // Texel (0, 0), black, is at s, t < 1/2: the bottom left; row 0 of the image is the top.
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 4; ++x) {
            const bool bottom = y >= 2, left = x < 2;
            const std::uint8_t v = bottom == left ? 0 : 255;
            expectPixel(image, x, y, v, v, v, 255);
        }
}

// A case the device cannot draw as given is an Error naming the backend, the case and the
// cause, from the check every driver backend shares (drawability.h), with Vulkan's limit
// names; the next case still renders.
TEST_F(VulkanTest, MalformedCasesAreErrorsAndTheNextCaseRenders) {
    const Case c = quadCase(4);
    const SceneGeometry g = buildGeometry(c);
    const auto message = [&](const Case& bad, const SceneGeometry& geometry) {
        Result<Image> image = backend_->render(bad, geometry);
        return image ? std::string("(rendered)") : image.error().message;
    };
    Case huge = c;
    huge.objects[0].texture = Texture{};
    huge.objects[0].texture->image.width = huge.objects[0].texture->image.height = 1 << 20;
    EXPECT_NE(message(huge, g).find("vk-lavapipe: case test.quad: object 0: texture size "
                                    "1048576x1048576 exceeds maxImageDimension2D"),
              std::string::npos)
        << message(huge, g);
    Case empty = c;
    empty.objects[0].texture = Texture{};
    EXPECT_NE(message(empty, g).find("no texels"), std::string::npos) << message(empty, g);
    SceneGeometry partial = g;
    partial.draws[0].vertexCount = 4;
    EXPECT_NE(message(c, partial).find("not whole triangles"), std::string::npos)
        << message(c, partial);
    Case lights = c;
    lights.lights.resize(kMaxLights + 1);
    EXPECT_NE(message(lights, g).find("more than the shaders' 8"), std::string::npos)
        << message(lights, g);
    expectPixel(render(c, g), 1, 1, 255, 255, 255, 255);
}

// renderFloat: the color as float (not its 8-bit value), depth as window z, row 0 the top.
TEST_F(VulkanTest, FloatTargetReadsColorAndDepthBack) {
    Case c = quadCase(8);
    c.render.depthTest = true;
    c.objects[0].shape = Quad{{2.0, 1.0}, Diagonal::bottomLeftToTopRight};
    c.objects[0].transform.translate = {0.0, -0.5, -0.5};  // the lower half, window z 0.75
    c.objects[0].color = {0.31, 0.12, 0.69, 0.55};         // 79.05, 30.6, 175.95, 140.25 LSB
    const SceneGeometry g = buildGeometry(c);
    Result<FloatReadback> image = backend_->renderFloat(c, g, kGlslPath);
    ASSERT_TRUE(image.ok()) << image.error().message;
    ASSERT_EQ(image->depth.size(), 64u);
    const float want[4] = {0.31f, 0.12f, 0.69f, 0.55f};
    for (int ch = 0; ch < 4; ++ch) {
        EXPECT_NEAR(image->pixel(3, 7)[ch], want[ch], 1e-6) << ch;
        EXPECT_EQ(image->pixel(3, 0)[ch], 0.0f) << ch;
    }
    EXPECT_NEAR(image->depth[image->index(3, 7)], 0.75f, 1e-7);
    EXPECT_EQ(image->depth[image->index(3, 0)], 1.0f);
    expectPixel(render(c, g), 3, 7, 79, 31, 176, 140);  // the RGBA8 target is untouched
}

TEST(VulkanNames, LavapipeIsListedWhereVulkanWorks) {
    const std::vector<std::string> names = vulkanBackendNames();
    if (names.empty()) GTEST_SKIP() << "no Vulkan instance or device on this machine";
    EXPECT_EQ(names.front(), "vk-lavapipe");
    for (const std::string& n : names) EXPECT_EQ(n.rfind("vk-", 0), 0u) << n;
}

}  // namespace
}  // namespace shadecheck
