// The reference cache (reference_cache.h): a hit gives exactly what a fresh render gives; a
// change of the case, a texel, a profile's number or the reference's version misses; a
// damaged entry misses and is rewritten; the size limit removes the entries used longest ago.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "analytic.h"
#include "case_loader.h"
#include "coverage_regions.h"
#include "geometry.h"
#include "image_io.h"
#include "pipeline.h"
#include "reference_cache.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;

// A lit, textured sphere: a band, two variants, an analytic truth and its coverage regions,
// in 16 x 16 pixels.
constexpr const char* kTexturedSphere = R"(summary = "a lit, textured sphere"
[image]
width = 16
height = 16
[camera]
projection = "perspective"
fovy = 35
near = 1
far = 10
eye = [0, 0, 4]
center = [0, 0, 0]
[render]
lighting = true
depth_test = true
[[lights]]
space = "world"
position = [1, 1, 1, 0]
[[objects]]
shape = "sphere"
radius = 1
[objects.texture]
source = "file"
path = "texels.png"
)";

bool sameBand(const BandImage& a, const BandImage& b) {
    auto same = [](const std::vector<float>& x, const std::vector<float>& y) {
        return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * 4) == 0;
    };
    return a.width == b.width && a.height == b.height && same(a.nominal, b.nominal) &&
           same(a.lo, b.lo) && same(a.hi, b.hi) && a.widest == b.widest &&
           a.coverageAmbiguous == b.coverageAmbiguous;
}

class ReferenceCacheTest : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() /
               ("shadecheck-cache-" +
                std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "cases");
        writeTexture(0);
        writeCase(kTexturedSphere);
    }
    void TearDown() override { fs::remove_all(dir_); }

    // A 4 x 4 texture; `changed` > 0 changes one channel of one texel by that much.
    void writeTexture(int changed) {
        Image t(4, 4);
        for (std::size_t i = 0; i < t.rgba.size(); ++i)
            t.rgba[i] = static_cast<std::uint8_t>(i % 4 == 3 ? 255 : 40 + 9 * i);
        t.rgba[21] = static_cast<std::uint8_t>(t.rgba[21] + changed);
        ASSERT_TRUE(writePng((dir_ / "cases" / "texels.png").string(), t).ok());
    }
    void writeCase(const std::string& text) {
        std::ofstream(dir_ / "cases" / "sphere.toml") << text;
    }
    PreparedCase load() {
        Result<Case> c = loadCase((dir_ / "cases" / "sphere.toml").string(), "sphere");
        EXPECT_TRUE(c.ok()) << (c.ok() ? "" : formatError(c.error()));
        if (!c.ok()) return {};
        SceneGeometry g = buildGeometry(*c);
        return {std::move(*c), std::move(g)};
    }
    ReferenceCache cache(const std::string& version = "version-a",
                         std::uintmax_t limit = kDefaultCacheLimitBytes) {
        return ReferenceCache((dir_ / "cache").string(), err_, version, limit);
    }
    std::size_t entries() const {
        std::size_t n = 0;
        if (fs::exists(dir_ / "cache"))
            for (const fs::directory_entry& e : fs::directory_iterator(dir_ / "cache"))
                n += e.path().extension() == ".entry";
        return n;
    }
    PrecisionProfile llvmpipeLike() const {
        PrecisionProfile p;
        p.subpixelBits = 4;
        return p;
    }

    fs::path dir_;
    std::ostringstream err_;
};

TEST_F(ReferenceCacheTest, AHitGivesExactlyWhatAFreshRenderGives) {
    const PreparedCase pc = load();
    const PrecisionProfile p = llvmpipeLike();
    const BandImage freshBand = renderPerturbedReference(pc.c, pc.geometry, p);
    const Image freshGouraud =
        renderReference(caseForVariant(pc.c, Variant::gouraud), pc.geometry, {}).nominalImage();
    const Image freshPhong =
        renderReference(caseForVariant(pc.c, Variant::phong), pc.geometry, {}).nominalImage();
    const Image freshTruth = renderAnalytic(pc.c);
    const CoverageRegions freshRegions = caseRegions(pc.c, pc.geometry);
    ASSERT_NE(freshGouraud.rgba, freshPhong.rgba);        // the two variants are told apart
    ASSERT_GT(freshRegions.count(Region::interior), 0u);  // and the regions are all there
    ASSERT_GT(freshRegions.count(Region::silhouette), 0u);
    ASSERT_GT(freshRegions.count(Region::background), 0u);

    {
        ReferenceCache first = cache();
        EXPECT_TRUE(sameBand(first.band(pc, p), freshBand));
        EXPECT_EQ(first.variantImage(pc, Variant::gouraud).rgba, freshGouraud.rgba);
        EXPECT_EQ(first.variantImage(pc, Variant::phong).rgba, freshPhong.rgba);
        EXPECT_EQ(first.analyticTruth(pc).rgba, freshTruth.rgba);
        EXPECT_EQ(first.regions(pc).region, freshRegions.region);
        EXPECT_EQ(first.hits(), 0u);
        EXPECT_EQ(first.misses(), 5u);
        EXPECT_EQ(entries(), 5u);
    }
    ReferenceCache second = cache();  // the next run
    const BandImage band = second.band(pc, p);
    EXPECT_TRUE(sameBand(band, freshBand));
    EXPECT_EQ(second.variantImage(pc, Variant::gouraud).rgba, freshGouraud.rgba);
    EXPECT_EQ(second.variantImage(pc, Variant::phong).rgba, freshPhong.rgba);
    const Image truth = second.analyticTruth(pc);
    EXPECT_EQ(truth.width, 16);
    EXPECT_EQ(truth.rgba, freshTruth.rgba);
    const CoverageRegions regions = second.regions(pc);
    EXPECT_EQ(regions.width, 16);
    EXPECT_EQ(regions.height, 16);
    EXPECT_EQ(regions.region, freshRegions.region);
    EXPECT_EQ(second.hits(), 5u);
    EXPECT_EQ(second.misses(), 0u);
    EXPECT_EQ(second.summary(),
              "reference cache " + (dir_ / "cache").string() + ": 5 hits, 0 misses");
}

TEST_F(ReferenceCacheTest, ACaseByteATexelOrTheVersionChangedMisses) {
    const PrecisionProfile p;
    cache().band(load(), p);

    writeCase(std::string(kTexturedSphere) + "# a comment\n");  // one line more
    {
        ReferenceCache c = cache();
        c.band(load(), p);
        EXPECT_EQ(c.misses(), 1u);
    }
    writeCase(kTexturedSphere);  // as before: a hit again
    {
        ReferenceCache c = cache();
        c.band(load(), p);
        EXPECT_EQ(c.hits(), 1u);
    }
    writeTexture(1);  // one channel of one texel, one step
    {
        ReferenceCache c = cache();
        const PreparedCase pc = load();
        EXPECT_TRUE(sameBand(c.band(pc, p), renderPerturbedReference(pc.c, pc.geometry, p)));
        EXPECT_EQ(c.misses(), 1u);
    }
    {
        ReferenceCache c = cache("version-b");  // the reference's sources changed
        c.band(load(), p);
        EXPECT_EQ(c.misses(), 1u);
        c.band(load(), p);
        EXPECT_EQ(c.hits(), 1u);
    }
}

TEST_F(ReferenceCacheTest, EveryNumberOfTheProfileAndEveryProductHasItsOwnKey) {
    const PreparedCase pc = load();
    auto key = [&](CacheProduct product, const PrecisionProfile& p, Variant v) {
        std::optional<Digest> k = cacheKey("v", pc, product, p, v);
        EXPECT_TRUE(k);
        return k ? hexDigest(*k) : "";
    };
    const PrecisionProfile base;
    const std::string baseKey = key(CacheProduct::band, base, Variant::asWritten);
    std::vector<PrecisionProfile> changed(6, base);
    changed[0].subpixelBits = 4;
    changed[1].subtexelBits = 4;
    changed[2].filteredValueBits = 0;
    changed[3].colorBits = 10;
    changed[4].relativeError = 2e-5;
    changed[5].provokingVertex = PrecisionProfile::ProvokingVertex::first;
    std::vector<std::string> keys = {baseKey};
    for (const PrecisionProfile& p : changed)
        keys.push_back(key(CacheProduct::band, p, Variant::asWritten));
    keys.push_back(key(CacheProduct::variantImage, base, Variant::gouraud));
    keys.push_back(key(CacheProduct::variantImage, base, Variant::phong));
    keys.push_back(key(CacheProduct::analyticTruth, base, Variant::asWritten));
    keys.push_back(key(CacheProduct::coverageRegions, base, Variant::asWritten));
    for (std::size_t i = 0; i < keys.size(); ++i)
        for (std::size_t j = i + 1; j < keys.size(); ++j)
            EXPECT_NE(keys[i], keys[j]) << i << " " << j;
    // The reasons are text: the band they judge by is the same (plan.h's bandKey).
    PrecisionProfile reasoned = base;
    reasoned.reasons.subpixel = "queried";
    EXPECT_EQ(key(CacheProduct::band, reasoned, Variant::asWritten), baseKey);
    EXPECT_EQ(key(CacheProduct::band, base, Variant::asWritten), baseKey);  // deterministic

    // Through the cache: a changed number misses.
    ReferenceCache c = cache();
    c.band(pc, base);
    c.band(pc, changed[4]);
    c.band(pc, base);
    EXPECT_EQ(c.misses(), 2u);
    EXPECT_EQ(c.hits(), 1u);
}

TEST_F(ReferenceCacheTest, ADamagedEntryMissesAndIsRewritten) {
    const PreparedCase pc = load();
    const PrecisionProfile p;
    const BandImage fresh = renderPerturbedReference(pc.c, pc.geometry, p);
    ReferenceCache first = cache();
    first.band(pc, p);
    const fs::path entry = first.entryPath(*cacheKey("version-a", pc, CacheProduct::band, p, {}));
    ASSERT_TRUE(fs::exists(entry));
    const std::uintmax_t size = fs::file_size(entry);

    auto damage = [&](const std::string& how) {
        std::string bytes;
        {
            std::ifstream in(entry, std::ios::binary);
            std::ostringstream s;
            s << in.rdbuf();
            bytes = s.str();
        }
        if (how == "truncated") bytes.resize(bytes.size() / 2);
        if (how == "corrupt") bytes[bytes.size() - 100] ^= 0x40;
        if (how == "foreign") bytes = "not an entry of ours";
        if (how == "empty") bytes.clear();
        std::ofstream(entry, std::ios::binary | std::ios::trunc) << bytes;
    };
    for (const std::string how : {"truncated", "corrupt", "foreign", "empty"}) {
        damage(how);
        ReferenceCache c = cache();
        EXPECT_TRUE(sameBand(c.band(pc, p), fresh)) << how;
        EXPECT_EQ(c.misses(), 1u) << how;
        EXPECT_EQ(fs::file_size(entry), size) << how;  // rewritten whole
        EXPECT_TRUE(sameBand(c.band(pc, p), fresh)) << how;
        EXPECT_EQ(c.hits(), 1u) << how;
    }
    // An entry of another product filed under this one's name (a copy, a rename) is foreign.
    const fs::path truth =
        first.entryPath(*cacheKey("version-a", pc, CacheProduct::analyticTruth, p, {}));
    first.analyticTruth(pc);
    fs::copy_file(truth, entry, fs::copy_options::overwrite_existing);
    ReferenceCache c = cache();
    EXPECT_TRUE(sameBand(c.band(pc, p), fresh));
    EXPECT_EQ(c.misses(), 1u);
}

TEST_F(ReferenceCacheTest, WithoutAFolderNothingIsWritten) {
    const PreparedCase pc = load();
    ReferenceCache off("", err_);
    EXPECT_FALSE(off.on());
    EXPECT_EQ(off.analyticTruth(pc).rgba, renderAnalytic(pc.c).rgba);
    EXPECT_EQ(off.misses(), 0u);
    EXPECT_FALSE(fs::exists(dir_ / "cache"));

    // A folder that cannot be made: said once, then the run goes on without it.
    std::ofstream(dir_ / "a-file") << "x";
    ReferenceCache bad((dir_ / "a-file" / "cache").string(), err_, "v");
    EXPECT_FALSE(bad.on());
    EXPECT_EQ(bad.analyticTruth(pc).rgba, renderAnalytic(pc.c).rgba);
    EXPECT_NE(err_.str().find("a-file/cache: cannot use the folder"), std::string::npos)
        << err_.str();
}

TEST_F(ReferenceCacheTest, PastTheLimitTheEntriesUsedLongestAgoGo) {
    const PreparedCase pc = load();
    std::uintmax_t entrySize = 0;
    {
        ReferenceCache c = cache();
        c.variantImage(pc, Variant::gouraud);
        entrySize = fs::file_size(c.entryPath(
            *cacheKey("version-a", pc, CacheProduct::variantImage, {}, Variant::gouraud)));
    }
    fs::remove_all(dir_ / "cache");
    // Room for two image entries (each of the same size), not three.
    ReferenceCache c = cache("version-a", 2 * entrySize + entrySize / 2);
    c.variantImage(pc, Variant::gouraud);
    c.variantImage(pc, Variant::phong);
    auto path = [&](Variant v) {
        return c.entryPath(*cacheKey("version-a", pc, CacheProduct::variantImage, {}, v));
    };
    const auto now = fs::file_time_type::clock::now();
    fs::last_write_time(path(Variant::gouraud), now - std::chrono::hours(3));
    fs::last_write_time(path(Variant::phong), now - std::chrono::hours(2));
    c.variantImage(pc, Variant::gouraud);  // a hit: gouraud is now the one used last
    EXPECT_EQ(c.hits(), 1u);
    c.variantImage(pc, Variant::asWritten);  // a third entry: phong goes
    EXPECT_EQ(entries(), 2u);
    EXPECT_TRUE(fs::exists(path(Variant::gouraud)));
    EXPECT_FALSE(fs::exists(path(Variant::phong)));
    EXPECT_TRUE(fs::exists(path(Variant::asWritten)));
    // An entry larger than the whole limit is not stored at all.
    ReferenceCache tiny = cache("version-a", 10);
    tiny.analyticTruth(pc);
    EXPECT_FALSE(fs::exists(
        tiny.entryPath(*cacheKey("version-a", pc, CacheProduct::analyticTruth, {}, {}))));
}

TEST_F(ReferenceCacheTest, ADeadWritersTemporaryFileGoesAndOtherFilesStay) {
    fs::create_directories(dir_ / "cache");
    const std::string entry = std::string(64, 'a') + ".entry";
    const fs::path stale = dir_ / "cache" / ("." + entry + ".tmp-123-456");
    const fs::path writing = dir_ / "cache" / ("." + entry + ".tmp-124-457");
    const fs::path other = dir_ / "cache" / "notes.txt";
    for (const fs::path& p : {stale, writing, other}) std::ofstream(p) << "x";
    const auto now = fs::file_time_type::clock::now();
    fs::last_write_time(stale, now - std::chrono::hours(2));
    fs::last_write_time(other, now - std::chrono::hours(2));
    ReferenceCache c = cache("version-a", 1);  // the limit is no reason to remove them
    EXPECT_FALSE(fs::exists(stale));
    EXPECT_TRUE(fs::exists(writing));  // another process may be writing it now
    EXPECT_TRUE(fs::exists(other));    // not the cache's
}

TEST(ReferenceCacheFolder, XdgCacheHomeWhenAbsoluteElseHome) {
    EXPECT_EQ(defaultCacheFolder("/x/cache", "/home/u"), "/x/cache/shadecheck");
    EXPECT_EQ(defaultCacheFolder("relative", "/home/u"), "/home/u/.cache/shadecheck");
    EXPECT_EQ(defaultCacheFolder(nullptr, "/home/u"), "/home/u/.cache/shadecheck");
    EXPECT_EQ(defaultCacheFolder("", ""), "");
    EXPECT_EQ(defaultCacheFolder(nullptr, nullptr), "");
}

TEST(ReferenceCacheFolder, TheBuiltVersionIsAHash) {
    const std::string v = builtReferenceVersion();
    EXPECT_EQ(v.size(), 64u);
    EXPECT_EQ(v.find_first_not_of("0123456789abcdef"), std::string::npos) << v;
}

}  // namespace
}  // namespace shadecheck
