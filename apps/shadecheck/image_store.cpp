#include "image_store.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include "image_io.h"

namespace shadecheck {

namespace fs = std::filesystem;

namespace {

bool portable(char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '-' || ch == '_';
}

// FNV-1a, 32 bits: a stable hash of the name's bytes (the same in every run).
std::uint32_t fnv1a(const std::string& s) {
    std::uint32_t h = 2166136261u;
    for (unsigned char ch : s) h = (h ^ ch) * 16777619u;
    return h;
}

}  // namespace

std::string fileName(const std::string& name) {
    const bool plain = !name.empty() && name.front() != '.' && name.front() != '-' &&
                       std::all_of(name.begin(), name.end(), portable);
    if (plain) return name;
    std::string r = name;
    for (char& ch : r)
        if (!portable(ch)) ch = '_';
    char hash[10];
    std::snprintf(hash, sizeof hash, "-%08x", fnv1a(name));
    // No leading dot or dash: neither "." nor ".." nor a hidden file nor an option.
    if (r.empty() || r.front() == '.' || r.front() == '-') r.insert(0, "_");
    return r + hash;
}

std::string ImageStore::prepare(const std::string& caseId, const std::string& file) {
    fs::path rel = fs::path("images") / fileName(caseId) / file;
    std::error_code ec;
    fs::create_directories((fs::path(runFolder_) / rel).parent_path(), ec);
    return rel.generic_string();
}

void ImageStore::report(const std::string& message) {
    failed_ = true;
    std::lock_guard<std::mutex> lock(errMutex_);
    err_ << message << "\n";
}

std::string ImageStore::png(const std::string& caseId, const std::string& name,
                            const Image& image) {
    std::shared_lock<std::shared_mutex> lock = writing();
    std::string rel = prepare(caseId, fileName(name) + ".png");
    Result<void> w = writePng((fs::path(runFolder_) / rel).string(), image);
    if (w) return rel;
    report(formatError(w.error()));
    return "";
}

std::string ImageStore::exr(const std::string& caseId, const std::string& name, int width,
                            int height, const std::vector<std::string>& channels,
                            const std::vector<float>& values) {
    std::shared_lock<std::shared_mutex> lock = writing();
    std::string rel = prepare(caseId, fileName(name) + ".exr");
    Result<void> w =
        writeExr((fs::path(runFolder_) / rel).string(), width, height, channels, values);
    if (w) return rel;
    report(formatError(w.error()));
    return "";
}

}  // namespace shadecheck
