#include "image_store.h"

#include <cctype>
#include <filesystem>
#include <ostream>

#include "image_io.h"

namespace shadecheck {

namespace fs = std::filesystem;

std::string safeName(const std::string& s) {
    std::string r = s;
    for (char& ch : r)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-' && ch != '_')
            ch = '_';
    return r;
}

std::string ImageStore::prepare(const std::string& caseId, const std::string& file) {
    fs::path rel = fs::path("images") / safeName(caseId) / file;
    std::error_code ec;
    fs::create_directories((fs::path(runFolder_) / rel).parent_path(), ec);
    return rel.generic_string();
}

void ImageStore::report(const std::string& message) {
    std::lock_guard<std::mutex> lock(errMutex_);
    err_ << message << "\n";
}

std::string ImageStore::png(const std::string& caseId, const std::string& name,
                            const Image& image) {
    std::string rel = prepare(caseId, safeName(name) + ".png");
    Result<void> w = writePng((fs::path(runFolder_) / rel).string(), image);
    if (w) return rel;
    report(formatError(w.error()));
    return "";
}

std::string ImageStore::exr(const std::string& caseId, const std::string& name, int width,
                            int height, const std::vector<std::string>& channels,
                            const std::vector<float>& values) {
    std::string rel = prepare(caseId, safeName(name) + ".exr");
    Result<void> w =
        writeExr((fs::path(runFolder_) / rel).string(), width, height, channels, values);
    if (w) return rel;
    report(formatError(w.error()));
    return "";
}

}  // namespace shadecheck
