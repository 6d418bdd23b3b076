// `shadecheck run` with cases whose texture files are bad: each is a case error placed at its
// `path` key, none hangs or aborts the run, and the other cases still run.
#include <sys/stat.h>
#include <unistd.h>

#include "image_io.h"
#include "run_fixture.h"

namespace shadecheck::harness_test {
namespace {

// The quad case with a file texture: `path` on line 10, its value at column 8.
std::string texturedQuad(const std::string& path) {
    return quadCase("textured") + "[objects.texture]\nsource = \"file\"\npath = \"" + path + "\"\n";
}

class RunTextures : public RunFixture {};

TEST_F(RunTextures, BadTextureFilesAreCaseErrorsAndTheOtherCasesRun) {
    alarm(60);  // a read that blocks fails the test (SIGALRM) instead of hanging it
    writeCase("good.toml", quadCase("good"));
    Image img(2, 2);
    ASSERT_TRUE(writePng((dir_ / "outside.png").string(), img).ok());
    ASSERT_EQ(mkfifo((dir_ / "cases" / "pipe.png").c_str(), 0600), 0);
    // A PNG signature and IHDR claiming 100000 x 100000 (its CRC is not checked before the size).
    std::ofstream(dir_ / "cases" / "huge.png", std::ios::binary)
        << std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR\0\x01\x86\xa0\0\x01\x86\xa0\x08\x06\0\0\0",
                       29)
        << std::string(4, '\0');
    std::ofstream(dir_ / "cases" / "photo.png", std::ios::binary)
        << std::string("\xff\xd8\xff\xe0\0\x10JFIF\0", 11);
    writeCase("fifo.toml", texturedQuad("pipe.png"));
    writeCase("huge.toml", texturedQuad("huge.png"));
    writeCase("jpeg.toml", texturedQuad("photo.png"));
    writeCase("outside.toml", texturedQuad("../outside.png"));
    writeCase("zero.toml", texturedQuad("/dev/zero"));

    EXPECT_EQ(run(options({"reference"})), 2);  // bad input
    const std::string e = err_.str();
    for (const std::string& expected :
         {std::string("fifo.toml:10:8: object 0 texture 'pipe.png': not a regular file"),
          std::string("huge.toml:10:8: object 0 texture 'huge.png': the PNG is 100000x100000"),
          std::string("jpeg.toml:10:8: object 0 texture 'photo.png': not a PNG file"),
          std::string("outside.toml:10:8: object 0 texture '../outside.png': the file lies "
                      "outside the cases folder"),
          std::string("zero.toml:10:8: object 0 texture '/dev/zero': the file lies outside")})
        EXPECT_NE(e.find(expected), std::string::npos) << expected << "\n" << e;
    RunReport r = results();
    EXPECT_EQ(r.caseErrors.size(), 5u);
    ASSERT_EQ(r.results.size(), 1u);
    EXPECT_EQ(r.results[0].caseId, "good");
    EXPECT_EQ(r.results[0].status, Status::pass);

    // With the flag, the file outside is read and its case runs; /dev/zero is still no file.
    RunOptions allowed = options({"reference"});
    allowed.allowTexturesOutsideCases = true;
    EXPECT_EQ(run(allowed), 2);
    EXPECT_NE(err_.str().find("zero.toml:10:8: object 0 texture '/dev/zero': not a regular file"),
              std::string::npos)
        << err_.str();
    RunReport withFlag = results();
    EXPECT_EQ(withFlag.caseErrors.size(), 4u);
    ASSERT_EQ(withFlag.results.size(), 2u);
    EXPECT_NE(row(withFlag, "outside", "reference"), nullptr);
    alarm(0);
}

}  // namespace
}  // namespace shadecheck::harness_test
