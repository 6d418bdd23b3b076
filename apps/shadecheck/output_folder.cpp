#include "output_folder.h"

#include <filesystem>
#include <system_error>

namespace shadecheck {

namespace {

namespace fs = std::filesystem;

// `inner` is `outer` or below it, comparing whole path components.
bool within(const fs::path& inner, const fs::path& outer) {
    auto i = inner.begin();
    for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
        if (i == inner.end() || *i != *o) return false;
    return true;
}

// The absolute path with links, `.` and `..` resolved as far as the path exists.
fs::path resolved(const std::string& dir) {
    std::error_code ec;
    fs::path absolute = fs::absolute(dir, ec);
    fs::path p = fs::weakly_canonical(ec ? fs::path(dir) : absolute, ec);
    p = (ec ? absolute : p).lexically_normal();
    // "a/b/" is the folder "a/b".
    if (!p.has_filename() && p.has_relative_path()) p = p.parent_path();
    return p;
}

}  // namespace

Result<void> checkOutputApart(const std::string& outDir,
                              const std::vector<std::string>& inputDirs) {
    fs::path out = resolved(outDir);
    for (const std::string& dir : inputDirs) {
        fs::path in = resolved(dir);
        std::error_code ec;
        bool same = fs::equivalent(outDir, dir, ec) && !ec;
        if (same || out == in)
            return Error{"the output folder is the input folder " + dir +
                             " (choose another --out: nothing was written)",
                         {outDir}};
        if (within(out, in))
            return Error{"the output folder is inside the input folder " + dir +
                             " (choose another --out: nothing was written)",
                         {outDir}};
        if (within(in, out))
            return Error{"the input folder " + dir +
                             " is inside the output folder (choose another --out: nothing "
                             "was written)",
                         {outDir}};
    }
    return {};
}

}  // namespace shadecheck
