// `shadecheck run` with the reference cache: a second run of a small catalogue computes none
// of the reference's work again and writes the same results.json (times aside) and the same
// images, byte for byte, as the first; without a cache folder nothing is stored.
#include <map>

#include "image_io.h"
#include "run_fixture.h"

namespace shadecheck::harness_test {
namespace {

class RunCache : public RunFixture {
  protected:
    void writeCatalogue() {
        writeCase("quad.toml", quadCase("a quad"));
        writeCase("sphere.toml", kLitSphere);        // a band, the Phong variant, the truth
        writeCase("wrong.toml", quadCase("wrong"));  // a failing row: its images too
    }
    // Every file below a run folder, by relative path, with its bytes; results.json with
    // every "time_ms" value replaced by 0, an EXR file as its decoded pixels (its header
    // holds the time it was written, capDate).
    std::map<std::string, std::string> files(const std::string& out) {
        std::map<std::string, std::string> found;
        for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir_ / out)) {
            if (!e.is_regular_file()) continue;
            std::ifstream in(e.path(), std::ios::binary);
            std::stringstream s;
            s << in.rdbuf();
            std::string bytes = s.str();
            const std::string rel = fs::relative(e.path(), dir_ / out).string();
            if (rel == "results.json") bytes = maskTimes(bytes);
            if (e.path().extension() == ".exr") bytes = exrPixels(e.path());
            found[rel] = bytes;
        }
        return found;
    }
    static std::string exrPixels(const fs::path& path) {
        Result<FloatImage> f = readExr(path.string());
        EXPECT_TRUE(f.ok()) << path;
        if (!f.ok()) return "";
        std::string bytes = std::to_string(f->width) + "x" + std::to_string(f->height);
        for (const std::string& c : f->channels) bytes += " " + c;
        bytes.append(reinterpret_cast<const char*>(f->values.data()), f->values.size() * 4);
        return bytes;
    }
    static std::string maskTimes(std::string json) {
        const std::string key = "\"time_ms\": ";
        for (std::size_t at = json.find(key); at != std::string::npos;
             at = json.find(key, at + key.size())) {
            const std::size_t begin = at + key.size();
            const std::size_t end = json.find_first_of(",}\n", begin);
            json.replace(begin, end - begin, "0");
        }
        return json;
    }
    std::size_t cacheEntries() {
        std::size_t n = 0;
        for (const fs::directory_entry& e : fs::directory_iterator(dir_ / "cache"))
            n += e.path().extension() == ".entry";
        return n;
    }
};

TEST_F(RunCache, ASecondRunIsByteIdenticalAndComputesNothingAgain) {
    writeCatalogue();
    RunOptions first = options({"provoking"}, "first");
    first.cacheDir = (dir_ / "cache").string();
    EXPECT_EQ(run(first), 1) << out_.str() << err_.str();  // the "wrong" case fails
    // The quads: a band and the analytic truth each; the Gouraud sphere: a band, phong, the
    // truth and the coverage regions, its Gouraud view being its band's nominal image (one
    // backend: one profile).
    EXPECT_NE(out_.str().find(": 0 hits, 8 misses"), std::string::npos) << out_.str();
    EXPECT_EQ(cacheEntries(), 8u);

    RunOptions second = first;
    second.outDir = (dir_ / "second").string();
    EXPECT_EQ(run(second), 1) << out_.str() << err_.str();
    EXPECT_NE(out_.str().find(": 8 hits, 0 misses"), std::string::npos) << out_.str();

    const std::map<std::string, std::string> a = files("first"), b = files("second");
    EXPECT_GT(a.size(), 10u);
    ASSERT_TRUE(a.count("results.json"));
    EXPECT_NE(a.at("results.json").find("\"time_ms\": 0"), std::string::npos);
    EXPECT_EQ(a.size(), b.size());
    for (const auto& [rel, bytes] : a) {
        ASSERT_TRUE(b.count(rel)) << rel;
        if (rel == "index.html" || rel == "junit.xml") continue;  // they name the run folder
        EXPECT_TRUE(bytes == b.at(rel)) << rel << " differs";
    }

    // And the same as a run without the cache.
    RunOptions uncached = first;
    uncached.outDir = (dir_ / "uncached").string();
    uncached.cacheDir.clear();
    EXPECT_EQ(run(uncached), 1);
    EXPECT_EQ(out_.str().find("reference cache"), std::string::npos) << out_.str();
    const std::map<std::string, std::string> c = files("uncached");
    EXPECT_EQ(c.size(), a.size());
    for (const auto& [rel, bytes] : a) {
        if (rel == "index.html" || rel == "junit.xml") continue;
        EXPECT_TRUE(c.count(rel) && bytes == c.at(rel)) << rel;
    }
}

TEST_F(RunCache, WithoutACacheFolderNothingIsStored) {
    writeCatalogue();
    RunOptions o = options({"provoking"});
    ASSERT_TRUE(o.cacheDir.empty());  // the library's default: no cache
    EXPECT_EQ(run(o), 1);
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir_))
        EXPECT_NE(e.path().extension(), ".entry") << e.path();
}

}  // namespace
}  // namespace shadecheck::harness_test
