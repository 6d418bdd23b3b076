// Texture files as loadCase reads them: regular files only, PNG only by its signature, a size
// checked from the header, inside the cases tree unless allowed, errors at the `path` key.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <thread>
#include <vector>

#include "case_loader.h"
#include "image_io.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

// PNG's CRC-32 (ISO/IEC 15948 annex D: polynomial 0xEDB88320, reflected, inverted).
std::uint32_t crc32(const std::vector<unsigned char>& bytes) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : bytes) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    }
    return c ^ 0xFFFFFFFFu;
}

void putBigEndian(std::vector<unsigned char>& out, std::uint32_t v) {
    for (int shift = 24; shift >= 0; shift -= 8)
        out.push_back(static_cast<unsigned char>(v >> shift));
}

// The signature and an IHDR chunk (8-bit RGBA) claiming width x height, its CRC correct, and
// nothing after it: a PNG a decoder would size its buffers from before it finds no data.
std::vector<unsigned char> pngHeader(std::uint32_t width, std::uint32_t height) {
    std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    std::vector<unsigned char> chunk = {'I', 'H', 'D', 'R'};
    putBigEndian(chunk, width);
    putBigEndian(chunk, height);
    chunk.insert(chunk.end(), {8, 6, 0, 0, 0});  // depth 8, RGBA, deflate, no filter, no interlace
    putBigEndian(png, 13);
    png.insert(png.end(), chunk.begin(), chunk.end());
    putBigEndian(png, crc32(chunk));
    return png;
}

void writeBytes(const fs::path& path, const std::vector<unsigned char>& bytes) {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
}

// A case whose one quad has a file texture at `path`: `path = "..."` on line 5, its value
// at column 8.
std::string textureCase(const std::string& path) {
    return "[[objects]]\nshape = \"quad\"\n[objects.texture]\nsource = \"file\"\npath = \"" + path +
           "\"\n";
}

// Whether `f` returns within `seconds`, run in a child process that is killed if it does not
// (a read that blocks must not hang the test); the child's exit code, or -1 when killed.
int exitCodeWithin(double seconds, const std::function<int()>& f) {
    const pid_t child = fork();
    if (child == 0) _exit(f());
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (waitpid(child, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            kill(child, SIGKILL);
            waitpid(child, &status, 0);
            return -1;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

class CaseLoader : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("shadecheck-loader-" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "cases" / "sub");
        Image img(2, 1);
        img.rgba = {10, 20, 30, 255, 40, 50, 60, 255};
        ASSERT_TRUE(writePng((dir_ / "cases" / "inside.png").string(), img).ok());
        ASSERT_TRUE(writePng((dir_ / "outside.png").string(), img).ok());
    }
    void TearDown() override { fs::remove_all(dir_); }

    // cases/sub/case.toml with a texture at `texture`, loaded with the cases tree as its root.
    Result<Case> load(const std::string& texture, bool allowOutside = false) {
        std::ofstream(casePath()) << textureCase(texture);
        return loadCase(casePath(), "sub.case", {(dir_ / "cases").string(), allowOutside});
    }
    std::string casePath() const { return (dir_ / "cases" / "sub" / "case.toml").string(); }
    // The message after the path as written: what the error says of the file.
    static std::string said(const Result<Case>& r) {
        const std::string& m = r.error().message;
        return m.substr(m.find("': ") + 3);
    }

    fs::path dir_;
};

TEST_F(CaseLoader, AFifoOrADeviceIsAnErrorAtOnceNotAReadThatWaits) {
    ASSERT_EQ(mkfifo((dir_ / "cases" / "pipe.png").c_str(), 0600), 0);
    // No writer ever opens the pipe: a blocking open or read would wait forever.
    EXPECT_EQ(exitCodeWithin(5.0, [&] { return load("../pipe.png").ok() ? 0 : 1; }), 1);
    EXPECT_EQ(exitCodeWithin(5.0, [&] { return load("/dev/zero", true).ok() ? 0 : 1; }), 1);
    const auto start = std::chrono::steady_clock::now();
    Result<Case> fifo = load("../pipe.png");
    Result<Case> zero = load("/dev/zero", true);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
    ASSERT_FALSE(fifo.ok());
    EXPECT_EQ(said(fifo), "not a regular file") << formatError(fifo.error());
    ASSERT_FALSE(zero.ok());
    EXPECT_EQ(said(zero), "not a regular file") << formatError(zero.error());
}

TEST_F(CaseLoader, ADirectoryOrASocketIsNotATexture) {
    fs::create_directories(dir_ / "cases" / "folder.png");
    Result<Case> folder = load("../folder.png");
    ASSERT_FALSE(folder.ok());
    EXPECT_EQ(said(folder), "not a regular file");

    const fs::path socketPath = dir_ / "cases" / "s.png";
    const int s = socket(AF_UNIX, SOCK_STREAM, 0);
    ASSERT_GE(s, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    ASSERT_LT(socketPath.string().size(), sizeof(address.sun_path));
    socketPath.string().copy(address.sun_path, sizeof(address.sun_path) - 1);
    ASSERT_EQ(bind(s, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
    Result<Case> sock = load("../s.png");
    close(s);
    ASSERT_FALSE(sock.ok());
    EXPECT_EQ(said(sock), "not a regular file");
}

TEST_F(CaseLoader, AHeaderClaimingAHugeImageIsRejectedBeforeAnythingIsAllocated) {
    // 100000^2 RGBA would be 40 GB; the file is 33 bytes.
    writeBytes(dir_ / "cases" / "huge.png", pngHeader(100000, 100000));
    Result<Case> huge = load("../huge.png");
    ASSERT_FALSE(huge.ok());
    EXPECT_EQ(said(huge), "the PNG is 100000x100000: its width and height must be 1 to 4096");
    // One past the limit in one direction only.
    writeBytes(dir_ / "cases" / "wide.png", pngHeader(4097, 1));
    Result<Case> wide = load("../wide.png");
    ASSERT_FALSE(wide.ok());
    EXPECT_EQ(said(wide), "the PNG is 4097x1: its width and height must be 1 to 4096");
}

TEST_F(CaseLoader, OnlyAPngBySignatureWhateverItsName) {
    // The first bytes of a JFIF JPEG, a little-endian TIFF and a BMP, each named .png.
    const std::vector<std::pair<std::string, std::vector<unsigned char>>> others = {
        {"jpeg.png", {0xFF, 0xD8, 0xFF, 0xE0, 0x00, 0x10, 'J', 'F', 'I', 'F', 0x00, 0x01}},
        {"tiff.png", {'I', 'I', 0x2A, 0x00, 0x08, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}},
        {"bmp.png", {'B', 'M', 0x3A, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x36, 0x00}}};
    for (const auto& [name, bytes] : others) {
        writeBytes(dir_ / "cases" / name, bytes);
        Result<Case> r = load("../" + name);
        ASSERT_FALSE(r.ok()) << name;
        EXPECT_EQ(said(r), "not a PNG file (its first bytes are not PNG's signature)") << name;
    }
}

TEST_F(CaseLoader, PathsOutsideTheCasesTreeAreRejectedUnlessAllowed) {
    // Inside the tree, though outside the case's own folder: read.
    Result<Case> inside = load("../inside.png");
    ASSERT_TRUE(inside.ok()) << formatError(inside.error());
    EXPECT_EQ(inside->objects[0].texture->image.width, 2);
    // The case's own folder is the tree when no root is given.
    std::ofstream(casePath()) << textureCase("../inside.png");
    EXPECT_FALSE(loadCase(casePath(), "case").ok());

    const std::string outside = (dir_ / "outside.png").string();
    fs::create_symlink(dir_ / "outside.png", dir_ / "cases" / "link.png");
    for (const std::string& path :
         {std::string("../../outside.png"), outside, std::string("../link.png"),
          std::string("../../../etc/passwd")}) {
        Result<Case> r = load(path);
        ASSERT_FALSE(r.ok()) << path;
        EXPECT_NE(said(r).find("lies outside the cases folder"), std::string::npos) << said(r);
    }
    for (const std::string& path :
         {std::string("../../outside.png"), outside, std::string("../link.png")}) {
        Result<Case> r = load(path, true);
        ASSERT_TRUE(r.ok()) << path << ": " << formatError(r.error());
        EXPECT_EQ(r->objects[0].texture->image.width, 2) << path;
    }
}

TEST_F(CaseLoader, AnOutsidePathSaysTheSameWhetherItsFileExistsOrNot) {
    Result<Case> exists = load("../../outside.png");
    Result<Case> missing = load("../../missing.png");
    Result<Case> absentAbsolute = load((dir_ / "missing" / "x.png").string());
    Result<Case> presentAbsolute = load((dir_ / "outside.png").string());
    ASSERT_FALSE(exists.ok());
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(said(exists), said(missing));
    EXPECT_EQ(said(absentAbsolute), said(presentAbsolute));
    EXPECT_EQ(said(exists), said(presentAbsolute));
    // Inside the tree, a missing file is said to be missing.
    Result<Case> inside = load("../missing.png");
    ASSERT_FALSE(inside.ok());
    EXPECT_NE(said(inside), said(missing));
}

TEST_F(CaseLoader, TextureErrorsPointAtThePathKeyAndNameObjectAndFile) {
    Result<Case> r = load("../huge.png");  // absent
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(
        formatError(r.error()).rfind(casePath() + ":5:8: object 0 texture '../huge.png': ", 0), 0u)
        << formatError(r.error());
    // A normal map's, on its own line.
    std::ofstream(casePath()) << "[render]\nlighting = true\nshade_model = \"phong\"\n"
                                 "[[objects]]\nshape = \"quad\"\n[objects.normal_map]\n"
                                 "source = \"file\"\n\n  path = \"../jpeg.png\"\n";
    writeBytes(dir_ / "cases" / "jpeg.png", {0xFF, 0xD8, 0xFF, 0xE0});
    Result<Case> map = loadCase(casePath(), "sub.case", {(dir_ / "cases").string(), false});
    ASSERT_FALSE(map.ok());
    ASSERT_TRUE(map.error().location.has_value());
    EXPECT_EQ(map.error().location->line, 9);
    EXPECT_EQ(map.error().location->column, 10);
    EXPECT_EQ(map.error().message.rfind("object 0 normal map '../jpeg.png': not a PNG", 0), 0u)
        << map.error().message;
}

}  // namespace
}  // namespace shadecheck
