// The GL backends' float target (renderFloat): on every driver and both paths, a color that
// is no whole 8-bit step comes back as the float it was, depth comes back as window z, and
// row 0 is the top row. Each test runs in a process of its own (one Gallium driver each).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "egl_backend.h"
#include "geometry.h"
#include "osmesa_backend.h"

namespace shadecheck {
namespace {

class GlFloatTarget : public ::testing::TestWithParam<std::string> {
  protected:
    void SetUp() override {
        const std::string driver = GetParam().substr(0, GetParam().find('/'));
        auto started = driver == "zink" ? createEglZinkBackend() : createOsmesaBackend(driver);
        if (!started) GTEST_SKIP() << driver << " cannot start: " << started.error().message;
        backend_ = std::move(*started);
        path_ = GetParam().substr(GetParam().find('/') + 1);
    }
    std::unique_ptr<Backend> backend_;
    std::string path_;
};

// The lower half of the default orthographic view, at eye z -0.5: window z (0.5 + 1) / 2.
Case lowerHalf() {
    Case c;
    c.id = "test.float";
    c.width = 8;
    c.height = 8;
    c.background = {0.0, 0.0, 0.0, 0.0};
    c.render.depthTest = true;
    Object quad;
    quad.shape = Quad{{2.0, 1.0}, Diagonal::bottomLeftToTopRight};
    quad.transform.translate = {0.0, -0.5, -0.5};
    quad.color = {0.31, 0.12, 0.69, 0.55};  // 79.05, 30.6, 175.95, 140.25 in LSB
    c.objects.push_back(quad);
    return c;
}

TEST_P(GlFloatTarget, ReadsColorAndDepthBackAsFloat) {
    const Case c = lowerHalf();
    Result<FloatReadback> image = backend_->renderFloat(c, buildGeometry(c), path_);
    ASSERT_TRUE(image.ok()) << image.error().message;
    ASSERT_EQ(image->width, 8);
    ASSERT_EQ(image->depth.size(), 64u);
    const float want[4] = {0.31f, 0.12f, 0.69f, 0.55f};
    for (int ch = 0; ch < 4; ++ch) {
        // Bottom row: the quad's color as float, not the nearest 8-bit value (79/255 for 0.31).
        EXPECT_NEAR(image->pixel(3, 7)[ch], want[ch], 1e-6) << ch;
        EXPECT_EQ(image->pixel(3, 0)[ch], 0.0f) << ch;  // top row: the background
    }
    EXPECT_NEAR(image->depth[image->index(3, 7)], 0.75f, 1e-7);
    EXPECT_EQ(image->depth[image->index(3, 0)], 1.0f);  // cleared to glClearDepth's 1
    // The RGBA8 path afterwards still draws into its own buffer.
    Result<Image> eight = backend_->render(c, buildGeometry(c), path_);
    ASSERT_TRUE(eight.ok()) << eight.error().message;
    EXPECT_EQ(eight->pixel(3, 7)[0], 79);
}

INSTANTIATE_TEST_SUITE_P(Drivers, GlFloatTarget,
                         ::testing::Values("llvmpipe/fixed-function", "llvmpipe/glsl",
                                           "softpipe/fixed-function", "softpipe/glsl",
                                           "zink/fixed-function", "zink/glsl"),
                         [](const auto& param) {
                             std::string name = param.param;
                             for (char& ch : name)
                                 if (ch == '/' || ch == '-') ch = '_';
                             return name;
                         });

}  // namespace
}  // namespace shadecheck
