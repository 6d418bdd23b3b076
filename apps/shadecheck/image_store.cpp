#include "image_store.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string_view>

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

bool ImageStore::link(const std::string& first, const std::string& rel) {
    const fs::path from = fs::path(runFolder_) / first, to = fs::path(runFolder_) / rel;
    fs::path tmp = to;
    tmp += ".tmp";
    std::error_code ec, ignored;
    fs::remove(tmp, ignored);
    fs::create_hard_link(from, tmp, ec);
    if (ec) return false;
    fs::rename(tmp, to, ec);
    // Where `to` already was a name of the same file, rename leaves both names as they were.
    fs::remove(tmp, ignored);
    return !ec;
}

std::string ImageStore::store(const std::string& rel, const Digest& content,
                              const std::function<Result<void>(const std::string&)>& encode) {
    std::string unlinkable;  // the first file a link to failed
    {
        std::unique_lock<std::mutex> lock(firstMutex_);
        contentWritten_.wait(lock, [&] { return !writingContent_.contains(content); });
        // `rel` is about to hold `content`: no longer the first file of anything else.
        if (auto held = firstContent_.find(rel); held != firstContent_.end()) {
            if (held->second == content) return rel;
            firstFile_.erase(held->second);
            firstContent_.erase(held);
        }
        if (auto first = firstFile_.find(content); first != firstFile_.end()) {
            if (link(first->second, rel)) return rel;
            unlinkable = first->second;
        }
        writingContent_.insert(content);
    }
    auto written = [&] {  // the content is no longer being written: waiters look again
        writingContent_.erase(content);
        contentWritten_.notify_all();
    };
    Result<void> w;
    try {
        w = encode((fs::path(runFolder_) / rel).string());
    } catch (...) {
        const std::lock_guard<std::mutex> lock(firstMutex_);
        written();
        throw;
    }
    // Registered as the first file in the same hold of the mutex that lets waiters go on.
    std::lock_guard<std::mutex> lock(firstMutex_);
    written();
    if (!w) {
        report(formatError(w.error()));
        return "";
    }
    auto [first, added] = firstFile_.try_emplace(content, rel);
    // A first file that could not be linked to gives its place to this one.
    if (!added && first->second == unlinkable) {
        firstContent_.erase(first->second);
        first->second = rel;
        added = true;
    }
    if (added) firstContent_.insert_or_assign(rel, content);
    return rel;
}

std::string ImageStore::png(const std::string& caseId, const std::string& name,
                            const Image& image) {
    ContentHash content;
    content.add("png").add(image.width).add(image.height);
    content.add(
        std::string_view(reinterpret_cast<const char*>(image.rgba.data()), image.rgba.size()));
    const Digest key = content.finish();
    std::shared_lock<std::shared_mutex> lock = writing();
    return store(prepare(caseId, fileName(name) + ".png"), key,
                 [&](const std::string& path) { return writePng(path, image); });
}

std::string ImageStore::exr(const std::string& caseId, const std::string& name, int width,
                            int height, const std::vector<std::string>& channels,
                            const std::vector<float>& values) {
    ContentHash content;
    content.add("exr").add(width).add(height).add(static_cast<std::int64_t>(channels.size()));
    for (const std::string& c : channels) content.add(c);
    content.add(std::string_view(reinterpret_cast<const char*>(values.data()),
                                 values.size() * sizeof(float)));
    const Digest key = content.finish();
    std::shared_lock<std::shared_mutex> lock = writing();
    return store(prepare(caseId, fileName(name) + ".exr"), key, [&](const std::string& path) {
        return writeExr(path, width, height, channels, values);
    });
}

}  // namespace shadecheck
