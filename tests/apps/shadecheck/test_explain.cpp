#include "explain.h"

#include <gtest/gtest.h>

#include "run_fixture.h"

namespace shadecheck::harness_test {
namespace {

class Explain : public RunFixture {
  protected:
    ExplainOptions explain(const std::string& caseArg, const std::string& backend,
                           const std::string& pixel) {
        RunOptions run = options({backend});
        ExplainOptions o;
        o.casesDir = run.casesDir;
        o.caseArg = caseArg;
        o.backend = backend;
        o.pixel = pixel;
        o.timeoutSeconds = 20;
        o.makeBackend = run.makeBackend;
        o.backendNames.push_back("provoking");
        return o;
    }
    int explainPixel(const ExplainOptions& o) {
        out_.str("");
        err_.str("");
        return shadecheck::explainPixel(o, out_, err_);
    }
};

TEST(ExplainPixel, ParsesXCommaY) {
    Result<std::pair<int, int>> p = parsePixel("12,3");
    ASSERT_TRUE(p.ok());
    EXPECT_EQ(p->first, 12);
    EXPECT_EQ(p->second, 3);
    for (const char* bad : {"", "12", "12,", ",3", "a,b", "-1,2", "1,2,3", "1.5,2", "1, 2"})
        EXPECT_FALSE(parsePixel(bad).ok()) << bad;
}

TEST_F(Explain, BadUsageIsExitTwoWithAClearMessage) {
    writeCase("t/quad.toml", quadCase("a quad"));
    EXPECT_EQ(explainPixel(explain("t.quad", "provoking", "3")), 2);
    EXPECT_NE(err_.str().find("--pixel '3': takes X,Y"), std::string::npos) << err_.str();
    EXPECT_EQ(explainPixel(explain("t.quad", "provoking", "8,0")), 2);
    EXPECT_NE(err_.str().find("outside the 8x8 image of t.quad"), std::string::npos) << err_.str();
    EXPECT_EQ(explainPixel(explain("t.quad", "provoking", "0,8")), 2);
    EXPECT_EQ(explainPixel(explain("t.quad", "gl-nonesuch", "1,1")), 2);
    EXPECT_NE(err_.str().find("unknown backend 'gl-nonesuch'"), std::string::npos) << err_.str();
    EXPECT_EQ(explainPixel(explain("t.nonesuch", "provoking", "1,1")), 2);
    EXPECT_NE(err_.str().find("no such case"), std::string::npos) << err_.str();
    ExplainOptions path = explain("t.quad", "provoking", "1,1");
    path.path = "glsl";
    EXPECT_EQ(explainPixel(path), 2);
    EXPECT_NE(err_.str().find("has no path \"glsl\""), std::string::npos) << err_.str();
}

TEST_F(Explain, TracesThePixelAndJudgesTheDriversValue) {
    writeCase("t/quad.toml", quadCase("wrong"));  // the driver inverts every pixel
    EXPECT_EQ(explainPixel(explain("t.quad", "provoking", "5,5")), 0) << err_.str();
    const std::string text = out_.str();
    // Color (0.25, 0.5, 0.75, 1): the driver's 255 - round(255 c) = (191, 127, 64, 0), alpha
    // 255 LSB beyond its band.
    EXPECT_NE(text.find("Pixel (5, 5) of t.quad"), std::string::npos) << text;
    EXPECT_NE(text.find("GL window pixel (5, 2)"), std::string::npos) << text;
    EXPECT_NE(text.find("Driver provoking cpu: R 191  G 127  B 64  A 0"), std::string::npos)
        << text;
    EXPECT_NE(text.find("OUTSIDE the band by 255.00 LSB (cause color)"), std::string::npos) << text;

    // A case file path works as well as its id; a conformant driver is inside.
    writeCase("t/good.toml", quadCase("a quad"));
    EXPECT_EQ(explainPixel(explain((dir_ / "cases/t/good.toml").string(), "provoking", "0,0")), 0);
    EXPECT_NE(out_.str().find("of t.good"), std::string::npos) << out_.str();
    EXPECT_NE(out_.str().find("inside the band"), std::string::npos) << out_.str();
}

TEST_F(Explain, ACrashingDriverIsReportedNotFatal) {
    writeCase("t/quad.toml", quadCase("crash"));
    EXPECT_EQ(explainPixel(explain("t.quad", "provoking", "1,1")), 0) << err_.str();
    EXPECT_NE(out_.str().find("no image: crash"), std::string::npos) << out_.str();
    EXPECT_NE(out_.str().find("1 triangle may cover the pixel"), std::string::npos) << out_.str();
}

TEST_F(Explain, AFailingRowOfARunCarriesTheTraceOfItsWorstPixel) {
    writeCase("t/bad.toml", quadCase("wrong"));
    writeCase("t/good.toml", quadCase("a quad"));
    run(options({"provoking"}));
    RunReport r = results();
    const CaseResult* bad = row(r, "t.bad", "provoking");
    const CaseResult* good = row(r, "t.good", "provoking");
    ASSERT_TRUE(bad && good);
    EXPECT_EQ(bad->status, Status::fail);
    EXPECT_NE(bad->worstTrace.find("Pixel (" + std::to_string(bad->judgement.worst.x) + ", " +
                                   std::to_string(bad->judgement.worst.y) + ") of t.bad"),
              std::string::npos)
        << bad->worstTrace;
    EXPECT_NE(bad->worstTrace.find("OUTSIDE the band"), std::string::npos);
    EXPECT_TRUE(good->worstTrace.empty());  // passing rows carry none
    std::ifstream in(dir_ / "out" / "index.html");
    std::stringstream html;
    html << in.rdbuf();
    EXPECT_NE(html.str().find("<details class=\"trace\">"), std::string::npos);
}

}  // namespace
}  // namespace shadecheck::harness_test
