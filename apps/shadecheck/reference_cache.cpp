#include "reference_cache.h"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <ostream>
#include <sstream>
#include <vector>

#include "analytic.h"
#include "atomic_file.h"
#include "cache_entry.h"
#include "pipeline.h"
#include "reference_version.h"  // generated: kReferenceVersion (cmake/SourceHash.cmake)

namespace shadecheck {

namespace {

namespace fs = std::filesystem;

constexpr std::string_view kEntryExtension = ".entry";
// A temporary file of the atomic writer older than this was left by a process that died.
constexpr auto kStaleTemporary = std::chrono::hours(1);

std::optional<std::string> readFile(const fs::path& path, std::uintmax_t maxBytes) {
    std::error_code ec;
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec || size > maxBytes) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream s;
    s << in.rdbuf();
    if (!in) return std::nullopt;
    return std::move(s).str();
}

void addTexels(ContentHash& h, const std::optional<Texture>& t) {
    h.add(t ? 1 : 0);
    if (!t) return;
    h.add(t->image.width).add(t->image.height).add(static_cast<int>(t->image.format));
    h.add(std::string_view(reinterpret_cast<const char*>(t->image.texels.data()),
                           t->image.texels.size()));
}

bool isEntryName(const std::string& name) {
    if (name.size() != 64 + kEntryExtension.size() || !name.ends_with(kEntryExtension))
        return false;
    return std::all_of(name.begin(), name.begin() + 64,
                       [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

// writeFileAtomically's temporary name for an entry: ".<entry>.tmp-<pid>-<random>".
bool isTemporaryName(const std::string& name) {
    return name.starts_with(".") &&
           name.find(std::string(kEntryExtension) + ".tmp-") != std::string::npos;
}

}  // namespace

std::string builtReferenceVersion() {
    return kReferenceVersion;
}

std::string defaultCacheFolder(const char* xdgCacheHome, const char* home) {
    if (xdgCacheHome && fs::path(xdgCacheHome).is_absolute())
        return (fs::path(xdgCacheHome) / "shadecheck").string();
    if (home && *home) return (fs::path(home) / ".cache" / "shadecheck").string();
    return "";
}

std::optional<Digest> cacheKey(const std::string& referenceVersion, const PreparedCase& pc,
                               CacheProduct product, const PrecisionProfile& profile,
                               Variant variant) {
    const Case& c = pc.c;
    if (c.path.empty()) return std::nullopt;
    std::optional<std::string> file = readFile(c.path, std::uintmax_t{1} << 26);
    if (!file) return std::nullopt;
    ContentHash h;
    h.add("shadecheck reference cache").add(static_cast<int>(kCacheFormat));
    h.add(referenceVersion).add(c.id).add(*file);
    for (const Object& o : c.objects) {
        addTexels(h, o.texture);
        addTexels(h, o.normalMap);
    }
    h.add(static_cast<int>(product));
    switch (product) {
        case CacheProduct::band: {
            // Every number of the profile; its reasons are text only (plan.h's bandKey). The
            // binding names every member: a member added to PrecisionProfile stops this from
            // compiling until it is keyed too.
            const auto& [subpixel, subtexel, filteredValue, color, relativeError, provoking,
                         reasons] = profile;
            h.add(subpixel).add(subtexel).add(filteredValue).add(color).add(relativeError);
            h.add(static_cast<int>(provoking));
            static_cast<void>(reasons);
            break;
        }
        case CacheProduct::variantImage:
            h.add(variantName(variant));
            break;
        case CacheProduct::analyticTruth:
        case CacheProduct::coverageRegions:
            break;
    }
    return h.finish();
}

ReferenceCache::ReferenceCache(const std::string& folder, std::ostream& err,
                               std::string referenceVersion, std::uintmax_t limitBytes)
    : folder_(folder), version_(std::move(referenceVersion)), limitBytes_(limitBytes) {
    if (folder_.empty()) return;
    std::error_code ec;
    fs::create_directories(folder_, ec);
    if (ec || !fs::is_directory(folder_, ec)) {
        err << "reference cache " << folder << ": cannot use the folder"
            << (ec ? ": " + ec.message() : "") << "; the run goes on without a cache\n";
        folder_.clear();
        return;
    }
    std::lock_guard lock(sizeMutex_);
    prune();
}

fs::path ReferenceCache::entryPath(const Digest& key) const {
    return folder_ / (hexDigest(key) + std::string(kEntryExtension));
}

std::string ReferenceCache::summary() const {
    return "reference cache " + folder_.string() + ": " + std::to_string(hits_) + " hits, " +
           std::to_string(misses_) + " misses";
}

template <typename Product, typename Key, typename Compute, typename Decode>
Product ReferenceCache::fetch(Key keyOf, Compute compute, Decode decode) {
    if (!on()) return compute();  // no key: the case file is not read nor its texels hashed
    const std::optional<Digest> key = keyOf();
    if (!key) return compute();
    const fs::path path = entryPath(*key);
    if (std::optional<std::string> entry = readFile(path, limitBytes_))
        if (std::optional<Product> product = decode(*entry, *key)) {
            ++hits_;
            std::error_code ec;  // the time says when it was used last (prune)
            fs::last_write_time(path, fs::file_time_type::clock::now(), ec);
            return std::move(*product);
        }
    ++misses_;
    Product product = compute();
    store(*key, encodeEntry(*key, product));
    return product;
}

void ReferenceCache::store(const Digest& key, const std::string& entry) {
    if (entry.size() > limitBytes_) return;
    if (!writeFileAtomically(entryPath(key).string(), entry)) return;  // only speed is lost
    std::lock_guard lock(sizeMutex_);
    storedBytes_ += entry.size();
    if (storedBytes_ > limitBytes_) prune();
}

// Counts the entries and removes the least recently used past the limit, and temporary files
// a dead writer left. Called with sizeMutex_ held.
void ReferenceCache::prune() {
    struct Found {
        fs::file_time_type used;
        std::uintmax_t size;
        fs::path path;
    };
    std::vector<Found> entries;
    std::error_code ec;
    const fs::file_time_type now = fs::file_time_type::clock::now();
    for (fs::directory_iterator it(folder_, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        std::error_code e;
        const fs::file_time_type time = it->last_write_time(e);
        if (e || !it->is_regular_file(e)) continue;
        if (isEntryName(name))
            entries.push_back({time, it->file_size(e), it->path()});
        else if (isTemporaryName(name) && now - time > kStaleTemporary)
            fs::remove(it->path(), e);
    }
    std::sort(entries.begin(), entries.end(),
              [](const Found& a, const Found& b) { return a.used < b.used; });
    std::uintmax_t total = 0;
    for (const Found& f : entries) total += f.size;
    for (const Found& f : entries) {
        if (total <= limitBytes_) break;
        std::error_code e;
        if (fs::remove(f.path, e)) total -= f.size;
    }
    storedBytes_ = total;
}

BandImage ReferenceCache::band(const PreparedCase& pc, const PrecisionProfile& profile) {
    return fetch<BandImage>(
        [&] { return cacheKey(version_, pc, CacheProduct::band, profile, Variant::asWritten); },
        [&] { return renderPerturbedReference(pc.c, pc.geometry, profile); }, decodeBandEntry);
}

Image ReferenceCache::variantImage(const PreparedCase& pc, Variant v) {
    return fetch<Image>(
        [&] { return cacheKey(version_, pc, CacheProduct::variantImage, PrecisionProfile{}, v); },
        [&] { return renderNominal(caseForVariant(pc.c, v), pc.geometry, PrecisionProfile{}); },
        decodeImageEntry);
}

Image ReferenceCache::analyticTruth(const PreparedCase& pc) {
    return fetch<Image>(
        [&] {
            return cacheKey(version_, pc, CacheProduct::analyticTruth, PrecisionProfile{},
                            Variant::asWritten);
        },
        [&] { return renderAnalytic(pc.c); }, decodeImageEntry);
}

CoverageRegions ReferenceCache::regions(const PreparedCase& pc) {
    return fetch<CoverageRegions>(
        [&] {
            return cacheKey(version_, pc, CacheProduct::coverageRegions, PrecisionProfile{},
                            Variant::asWritten);
        },
        [&] { return caseRegions(pc.c, pc.geometry); }, decodeRegionsEntry);
}

}  // namespace shadecheck
