#include <gtest/gtest.h>

#include "scenes.h"

#include <cmath>

#include "geometry.h"
#include "pipeline.h"

namespace shadecheck {
namespace {

using test::litQuad;
using test::orthoCase;
using test::quad;

TEST(Pipeline, PerturbedReferenceOfAttenuationAgainstNoneByHand) {
    // Gouraud: the quad's four corners (+-1, +-1) are all at d^2 = 1 + 1 + 1 = 3 from the
    // light, with n . l = 1 / sqrt(3), so every pixel has the corners' color. k_c = 1,
    // k_q = 1: 0.5 / sqrt(3) / (1 + 3); k_q perturbed to 0: 0.5 / sqrt(3).
    Case c = litQuad();
    c.lights[0].constantAttenuation = 1.0;
    c.lights[0].quadraticAttenuation = 1.0;
    c.expect = Expectation::fail;
    SceneGeometry g = buildGeometry(c);
    const double unattenuated = 0.5 / std::sqrt(3.0);
    BandImage asWritten = renderPerturbedReference(c, g, PrecisionProfile{});
    c.perturbations = {Perturbation{"lights.0.quadratic_attenuation", 0.0, {"t.toml", 1, 1}}};
    BandImage perturbed = renderPerturbedReference(c, g, PrecisionProfile{});
    for (int y : {0, 4, 7})
        for (int x : {0, 3, 7}) {
            std::size_t i = asWritten.index(x, y) * 4;
            EXPECT_NEAR(asWritten.nominal[i], unattenuated / 4.0, 1e-5);
            EXPECT_NEAR(perturbed.nominal[i], unattenuated, 1e-5);
        }
}

TEST(Pipeline, PerturbedReferenceUnderViewportFlipIsMirroredTopToBottom) {
    // An unlit quad over the upper half of the view: flipped, it covers the lower half.
    Case c = orthoCase(4, 4);
    c.objects.push_back(quad({2, 1}, {0, 0.5, 0}, {1, 0, 0, 1}));
    c.expect = Expectation::fail;
    SceneGeometry g = buildGeometry(c);
    Image asWritten = renderPerturbedReference(c, g, PrecisionProfile{}).nominalImage();
    c.perturbations = {Perturbation{"viewport_flip_y", true, {"t.toml", 1, 1}}};
    Image flipped = renderPerturbedReference(c, g, PrecisionProfile{}).nominalImage();
    for (int y = 0; y < 4; ++y) {
        EXPECT_EQ(asWritten.pixel(1, y)[0], y < 2 ? 255 : 0) << y;
        EXPECT_EQ(flipped.pixel(1, y)[0], y < 2 ? 0 : 255) << y;
    }
}

}  // namespace
}  // namespace shadecheck
