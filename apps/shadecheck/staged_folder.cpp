#include "staged_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <random>
#include <system_error>

namespace shadecheck {

namespace {

namespace fs = std::filesystem;

// The folder `dir` names, absolute, links and `.`/`..` resolved as far as it exists.
fs::path resolvedFolder(const std::string& dir) {
    std::error_code ec;
    fs::path p = fs::absolute(dir, ec);
    fs::path c = fs::weakly_canonical(p, ec);
    p = (ec ? p : c).lexically_normal();
    if (!p.has_filename() && p.has_relative_path()) p = p.parent_path();  // "a/b/" is "a/b"
    return p;
}

// A folder that `create` may replace: none, an empty one, or one holding `marker`.
Result<void> replaceable(const fs::path& target, const std::string& marker) {
    std::error_code ec;
    fs::file_status s = fs::symlink_status(target, ec);
    if (ec && ec != std::errc::no_such_file_or_directory)
        return Error{ec.message(), {target.string()}};
    if (!fs::exists(s)) return {};
    if (!fs::is_directory(s))
        return Error{"exists and is not a folder (choose another --out: nothing was written)",
                     {target.string()}};
    if (fs::is_empty(target, ec) || fs::exists(target / marker, ec)) return {};
    return Error{"is a folder without " + marker +
                     ": it is not replaced (choose another --out: nothing was written)",
                 {target.string()}};
}

// The temporary folders beside `target` whose process no longer runs: a SIGKILLed
// command's. A live process's (another command writing the same folder) stay.
void removeStale(const fs::path& target) {
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(target.parent_path(), ec)) {
        pid_t owner = stagingOwner(target.string(), e.path().filename().string());
        if (owner <= 0 || owner == getpid()) continue;
        if (::kill(owner, 0) != 0 && errno == ESRCH) fs::remove_all(e.path(), ec);
    }
}

}  // namespace

std::string stagingName(const std::string& target, pid_t pid, std::uint64_t random) {
    return "." + fs::path(target).filename().string() + ".tmp-" + std::to_string(pid) + "-" +
           std::to_string(random);
}

pid_t stagingOwner(const std::string& target, const std::string& name) {
    const std::string prefix = "." + fs::path(target).filename().string() + ".tmp-";
    if (!name.starts_with(prefix)) return 0;
    std::size_t dash = name.find('-', prefix.size());
    if (dash == std::string::npos || dash == prefix.size()) return 0;
    pid_t pid = 0;
    for (std::size_t i = prefix.size(); i < dash; ++i) {
        if (name[i] < '0' || name[i] > '9' || pid > 100'000'000) return 0;
        pid = pid * 10 + (name[i] - '0');
    }
    return pid;
}

Result<std::unique_ptr<StagedFolder>> StagedFolder::create(const std::string& outDir,
                                                           const std::string& marker,
                                                           StopActions& stop) {
    const fs::path target = resolvedFolder(outDir);
    if (!target.has_filename() || target == target.root_path())
        return Error{"cannot be replaced as a whole (choose another --out)", {outDir}};
    if (Result<void> ok = replaceable(target, marker); !ok) return ok.error();
    std::error_code ec;
    fs::create_directories(target.parent_path(), ec);
    if (ec) return Error{ec.message(), {target.parent_path().string()}};
    removeStale(target);

    std::random_device seed;
    std::mt19937_64 random((static_cast<std::uint64_t>(seed()) << 32) ^ seed());
    for (int attempt = 0; attempt < 16; ++attempt) {
        fs::path staging = target.parent_path() / stagingName(target.string(), getpid(), random());
        if (::mkdir(staging.c_str(), 0777) == 0) {
            std::unique_ptr<StagedFolder> f(new StagedFolder(target, staging, stop));
            StagedFolder* self = f.get();
            // On a signal: wait for the file being written, remove the folder, and hold the
            // lock until the process ends, so that no writer makes it again.
            f->stopId_ = stop.add([self] {
                self->writing_.lock();
                std::error_code ignored;
                fs::remove_all(self->staging_, ignored);
            });
            return f;
        }
        if (errno != EEXIST)
            return Error{std::string("cannot create a temporary folder: ") + std::strerror(errno),
                         {staging.string()}};
    }
    return Error{"cannot create a temporary folder beside it", {target.string()}};
}

StagedFolder::~StagedFolder() {
    stop_.remove(stopId_);
    if (!committed_) removeStaging();
}

void StagedFolder::removeStaging() {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
}

Result<void> StagedFolder::write(const std::function<Result<void>(const std::string&)>& write) {
    std::shared_lock<std::shared_mutex> lock(writing_);
    return write(staging_);
}

Result<void> StagedFolder::commit() {
    std::unique_lock<std::shared_mutex> lock(writing_);
    auto failed = [&](const char* what) {
        return Error{std::string(what) + ": " + std::strerror(errno), {target_}};
    };
    std::error_code ec;
    if (!fs::exists(fs::symlink_status(target_, ec))) {
        if (::rename(staging_.c_str(), target_.c_str()) != 0)
            return failed("cannot rename the temporary folder into place");
        committed_ = true;
        return {};
    }
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
        if (errno != EINVAL && errno != ENOSYS)
            return failed("cannot swap the temporary folder into place");
        // No swap on this file system: the old folder goes aside, then the new one in.
        std::string aside = staging_ + "-old";
        if (::rename(target_.c_str(), aside.c_str()) != 0)
            return failed("cannot move the previous folder aside");
        if (::rename(staging_.c_str(), target_.c_str()) != 0) {
            Error e = failed("cannot rename the temporary folder into place");
            ::rename(aside.c_str(), target_.c_str());
            return e;
        }
        committed_ = true;
        fs::remove_all(aside, ec);
        return {};
    }
    committed_ = true;
    removeStaging();  // now the previous folder
    return {};
}

}  // namespace shadecheck
