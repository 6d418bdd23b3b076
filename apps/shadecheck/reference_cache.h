// The reference's work of a run kept on disk, so that an unchanged case is not computed again
// on the next run: the bands (one per precision profile), the variants' nominal images, the
// analytic truth and the coverage regions that split the artefact views' errors from it.
// An entry (cache_entry.h) is filed under the SHA-256 of
//   * the reference's version: the hash of reference/*.cpp, *.h, the variants' code and the
//     coverage regions' (apps/shadecheck/variant.*, coverage_regions.*) with the compiler
//     and its flags, computed at build time, so any change to the reference misses without
//     anyone bumping a number;
//   * the case file's bytes and id, and every texture's and normal map's texels as loaded
//     (what the reference reads: a file's decoded texels, a procedural texture's output);
//   * the product: a band and every field of its profile, a variant's nominal image and
//     its variant, the analytic truth or the coverage regions.
// Entries are written whole or not at all (writeFileAtomically); one that cannot be read,
// or is short, corrupt or foreign, is a miss, computed again and rewritten. A hit refreshes
// the entry's time, and past the size limit the entries used longest ago are removed.
// Every failure of the cache's own (a folder that cannot be made, a full disk) costs only
// its speed: the product is computed as without a cache.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <mutex>
#include <optional>
#include <string>

#include "band.h"
#include "content_hash.h"
#include "coverage_regions.h"
#include "image.h"
#include "precision.h"
#include "variant.h"
#include "worker.h"

namespace shadecheck {

// The hash of the reference's sources this program was built from (64 hex digits).
std::string builtReferenceVersion();

// Where the cache lies by default: $XDG_CACHE_HOME/shadecheck when that is an absolute path
// (the XDG base directory rule), else $HOME/.cache/shadecheck; "" when neither is set.
std::string defaultCacheFolder(const char* xdgCacheHome, const char* home);

// 1 GiB: a default run's entries take about 40 MB (docs/harness.md).
inline constexpr std::uintmax_t kDefaultCacheLimitBytes = std::uintmax_t{1} << 30;

class ReferenceCache {
  public:
    // `folder` empty: no cache, every product is computed and nothing is written. A folder
    // that cannot be made is reported to `err` and the cache is off.
    ReferenceCache(const std::string& folder, std::ostream& err,
                   std::string referenceVersion = builtReferenceVersion(),
                   std::uintmax_t limitBytes = kDefaultCacheLimitBytes);

    // renderPerturbedReference(c, geometry, profile).
    BandImage band(const PreparedCase& pc, const PrecisionProfile& profile);
    // The nominal image of caseForVariant(c, v), under the default profile.
    Image variantImage(const PreparedCase& pc, Variant v);
    // renderAnalytic(c).
    Image analyticTruth(const PreparedCase& pc);
    // caseRegions(c, geometry).
    CoverageRegions regions(const PreparedCase& pc);

    bool on() const { return !folder_.empty(); }
    std::size_t hits() const { return hits_; }
    std::size_t misses() const { return misses_; }
    // "reference cache FOLDER: H hits, M misses".
    std::string summary() const;
    // The file an entry with this key lies in (hex of the key, ".entry").
    std::filesystem::path entryPath(const Digest& key) const;

  private:
    // The product under keyOf()'s key: read, or computed and stored. Without a cache (or a
    // key) it is computed, and keyOf is not called.
    template <typename Product, typename Key, typename Compute, typename Decode>
    Product fetch(Key keyOf, Compute compute, Decode decode);
    void store(const Digest& key, const std::string& entry);
    void prune();

    std::filesystem::path folder_;
    std::string version_;
    std::uintmax_t limitBytes_;
    std::atomic<std::size_t> hits_ = 0;
    std::atomic<std::size_t> misses_ = 0;
    std::mutex sizeMutex_;            // guards storedBytes_ and pruning
    std::uintmax_t storedBytes_ = 0;  // the folder's entries, as last counted plus what was stored
};

// The key of a product of a case (exposed for the tests); none when the case file cannot be
// read (a case made in memory has none): the product is then computed and not stored.
enum class CacheProduct { band, variantImage, analyticTruth, coverageRegions };
std::optional<Digest> cacheKey(const std::string& referenceVersion, const PreparedCase& pc,
                               CacheProduct product, const PrecisionProfile& profile,
                               Variant variant);

}  // namespace shadecheck
