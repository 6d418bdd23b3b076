// Every negative case in cases/ is detected by the suite's own judge, without a driver: the
// reference's image of the case as written (what a perfect driver would draw) falls inside
// the case's own band, and outside the band of the perturbed reference.
#include <gtest/gtest.h>

#include "case_loader.h"
#include "case_parser.h"
#include "geometry.h"
#include "judge.h"
#include "perturbation.h"
#include "pipeline.h"

namespace shadecheck {
namespace {

TEST(NegativeCases, EachIsDetectedAgainstTheReferencesOwnImage) {
    Result<std::vector<CaseFile>> files =
        findCaseFiles(std::string(SHADECHECK_SOURCE_DIR) + "/cases");
    ASSERT_TRUE(files.ok()) << formatError(files.error());
    std::size_t negatives = 0;
    for (const CaseFile& f : *files) {
        Result<Case> c = loadCase(f.path, f.id);
        ASSERT_TRUE(c.ok()) << formatError(c.error());
        if (c->expect != Expectation::fail || c->perturbations.empty()) continue;
        ++negatives;
        const PrecisionProfile profile;
        SceneGeometry g = buildGeometry(*c);
        Image asWritten = renderReference(*c, g, profile).nominalImage();
        Result<PixelJudgement> own =
            judge(renderReference(*c, g, profile), asWritten, JudgeMode::band);
        Result<PixelJudgement> perturbed =
            judge(renderPerturbedReference(*c, g, profile), asWritten, JudgeMode::band);
        ASSERT_TRUE(own.ok() && perturbed.ok()) << f.id;
        EXPECT_TRUE(own->pass()) << f.id << ": the unperturbed image is outside its own band";
        EXPECT_FALSE(perturbed->pass())
            << f.id << ": " << perturbationDescription(*c) << " is not detected";
    }
    EXPECT_GE(negatives, 6u);
}

}  // namespace
}  // namespace shadecheck
