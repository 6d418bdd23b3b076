// docs/cases.md's limits: triangles and pixels per case and the magnitude of every number,
// each reported at its place in the file before anything of the case's size is allocated.
#include <gtest/gtest.h>

#include "case_limits.h"
#include "case_parser.h"
#include "geometry.h"

namespace shadecheck {
namespace {

std::string errorOf(const std::string& text) {
    Result<Case> r = parseCaseText(text, "cases/t.toml", "t");
    EXPECT_FALSE(r.ok()) << "expected an error for:\n" << text;
    return r.ok() ? "" : formatError(r.error());
}

std::string torus(int n1, int n2) {
    return "[[objects]]\nshape = \"torus\"\nN1 = " + std::to_string(n1) +
           "\nN2 = " + std::to_string(n2) + "\n";
}

TEST(CaseLimits, TheTriangleCountIsWhatTheGeometryDraws) {
    Case c;
    Torus t;
    t.N1 = 7, t.N2 = 5;
    Sphere s;
    s.slices = 6, s.stacks = 4;
    PlaneGrid p;
    p.cellsX = 3, p.cellsY = 2;
    for (Shape shape : {Shape{t}, Shape{s}, Shape{p}, Shape{Quad{}}}) {
        Object o;
        o.shape = shape;
        c.objects = {o};
        EXPECT_EQ(buildGeometry(c).vertices.size(), 3 * triangleCount(shape));
    }
    EXPECT_EQ(triangleCount(Shape{t}), 2u * 7 * 5);
    EXPECT_EQ(triangleCount(Shape{s}), 2u * 6 * 4 - 2 * 6);  // one per pole cell
}

TEST(CaseLimits, AtMost2To20TrianglesInAllObjectsTogether) {
    // 1024 x 512 cells, two triangles each: exactly 2^20.
    EXPECT_TRUE(parseCaseText(torus(1024, 512), "t.toml", "t").ok());
    EXPECT_EQ(errorOf(torus(1024, 1024)),
              "cases/t.toml:1:1: the objects have 2097152 triangles: a case may have at most "
              "1048576 (2^20)");
    // Two objects of 2^19 each are the limit; a third is over it.
    EXPECT_TRUE(parseCaseText(torus(512, 512) + torus(512, 512), "t.toml", "t").ok());
    EXPECT_NE(errorOf(torus(512, 512) + torus(512, 512) + torus(3, 3)).find("1048594 triangles"),
              std::string::npos);
}

TEST(CaseLimits, AtMost2048x2048Pixels) {
    auto image = [](int w, int h) {
        return "[image]\nwidth = " + std::to_string(w) + "\nheight = " + std::to_string(h) + "\n" +
               torus(3, 3);
    };
    EXPECT_TRUE(parseCaseText(image(2048, 2048), "t.toml", "t").ok());
    EXPECT_TRUE(parseCaseText(image(4096, 1024), "t.toml", "t").ok());
    EXPECT_EQ(errorOf(image(4096, 2048)),
              "cases/t.toml:1:1: the image is 4096x2048 = 8388608 pixels: a case may have at "
              "most 4194304 (2048x2048)");
}

TEST(CaseLimits, EveryNumberIsAtMost1e6InMagnitude) {
    const std::string lit = "[render]\nlighting = true\n[[lights]]\n";
    EXPECT_TRUE(
        parseCaseText(lit + "position = [1e6, 0, 0, 1]\n" + torus(3, 3), "t.toml", "t").ok());
    EXPECT_NE(errorOf(lit + "position = [1e30, 0, 0, 1]\n" + torus(3, 3))
                  .find("cases/t.toml:4:13: 'lights[0].position' holds 1e+30, out of range"),
              std::string::npos);
    EXPECT_NE(errorOf(lit + "quadratic_attenuation = 1e7\n" + torus(3, 3)).find("cases/t.toml:4:"),
              std::string::npos);
    EXPECT_NE(errorOf(torus(3, 3) + "translate = [0, -2e6, 0]\n").find("cases/t.toml:5:"),
              std::string::npos);
    EXPECT_NE(errorOf(torus(3, 3) + "R1 = 1e7\n").find("cases/t.toml:5:"), std::string::npos);
}

}  // namespace
}  // namespace shadecheck
