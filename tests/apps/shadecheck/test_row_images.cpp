// A row's images: every row gets its driver image and heatmap; only a row outside its band
// also gets the cause mask, the band's width, the float error maps and the magnified worst
// region.
#include "row_images.h"

#include <gtest/gtest.h>

#include "run_fixture.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using harness_test::quadCase;
using RowImages = harness_test::RunFixture;

TEST_F(RowImages, OnlyAFailingRowGetsTheMaskBandZoomAndFloatMaps) {
    writeCase("bad.toml", quadCase("wrong"));
    writeCase("good.toml", quadCase("fine"));
    EXPECT_EQ(run(options({"provoking"})), 1) << out_.str() << err_.str();
    RunReport r = results();
    const CaseResult* bad = row(r, "bad", "provoking");
    const CaseResult* good = row(r, "good", "provoking");
    ASSERT_NE(bad, nullptr);
    ASSERT_NE(good, nullptr);
    ASSERT_EQ(bad->status, Status::fail);
    ASSERT_EQ(good->status, Status::pass);
    const fs::path out = dir_ / "out";
    for (const std::string* rel :
         {&bad->driverImage, &bad->heatmapImage, &bad->maskImage, &bad->bandWidthImage,
          &bad->errorExr, &bad->zoomReferenceImage, &bad->zoomDriverImage, &bad->zoomHeatmapImage,
          &good->driverImage, &good->heatmapImage}) {
        ASSERT_FALSE(rel->empty());
        EXPECT_TRUE(fs::exists(out / *rel)) << *rel;
    }
    for (const std::string* rel :
         {&good->maskImage, &good->bandWidthImage, &good->errorExr, &good->zoomReferenceImage,
          &good->zoomDriverImage, &good->zoomHeatmapImage})
        EXPECT_TRUE(rel->empty()) << *rel;
    // A mask with no pixel outside the band would be the driver image dimmed (issue 13).
    for (const char* f : {"provoking-cpu-mask.png", "provoking-cpu-band.png",
                          "provoking-cpu-error.exr", "provoking-cpu-zoom-driver.png"})
        EXPECT_FALSE(fs::exists(out / "images" / "good" / f)) << f;
}

}  // namespace
}  // namespace shadecheck
