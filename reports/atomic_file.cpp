#include "atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <filesystem>
#include <random>
#include <system_error>

namespace shadecheck {
namespace {

std::string describeErrno(int error) {
    return std::generic_category().message(error);
}

// A name in the same folder as `path` (so that rename stays on one file system), hidden,
// and unlikely to be taken: the process id and 64 random bits.
std::string temporaryName(const std::filesystem::path& path, std::mt19937_64& random) {
    std::filesystem::path folder = path.parent_path();
    std::string name = "." + path.filename().string() + ".tmp-" + std::to_string(getpid()) + "-" +
                       std::to_string(random());
    return (folder.empty() ? std::filesystem::path(".") / name : folder / name).string();
}

// write(2) may write less than asked, or be interrupted: loop until all is out.
bool writeAll(int fd, std::string_view contents, int& error) {
    while (!contents.empty()) {
        ssize_t written = ::write(fd, contents.data(), contents.size());
        if (written < 0) {
            if (errno == EINTR) continue;
            error = errno;
            return false;
        }
        contents.remove_prefix(static_cast<std::size_t>(written));
    }
    return true;
}

}  // namespace

Result<void> writeFileAtomically(const std::string& path, std::string_view contents) {
    std::filesystem::path target(path);
    if (target.filename().empty()) return Error{"not a file name", SourceLocation{path}};

    // Create the temporary file: O_EXCL so that an existing file is never reused; 0666 so
    // that the umask gives it the permissions any new file would have.
    std::random_device seed;
    std::mt19937_64 random((static_cast<std::uint64_t>(seed()) << 32) ^ seed());
    std::string temporary;
    int fd = -1;
    for (int attempt = 0; attempt < 16 && fd < 0; ++attempt) {
        temporary = temporaryName(target, random);
        fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd < 0 && errno != EEXIST) break;
    }
    if (fd < 0) {
        return Error{"cannot create a temporary file: " + describeErrno(errno),
                     SourceLocation{path}};
    }

    // Write and flush to the disk before the rename, so that the name never points at a
    // file whose data is not there yet.
    int error = 0;
    bool ok = writeAll(fd, contents, error);
    if (ok && ::fsync(fd) != 0) {
        error = errno;
        ok = false;
    }
    if (::close(fd) != 0 && ok) {
        error = errno;
        ok = false;
    }
    if (!ok) {
        ::unlink(temporary.c_str());
        return Error{"cannot write: " + describeErrno(error), SourceLocation{path}};
    }

    if (::rename(temporary.c_str(), path.c_str()) != 0) {
        error = errno;
        ::unlink(temporary.c_str());
        return Error{"cannot rename the temporary file into place: " + describeErrno(error),
                     SourceLocation{path}};
    }

    // Make the rename itself durable; the file is in place already, so a failure to sync
    // the folder is not an error.
    std::filesystem::path folder = target.parent_path();
    int folderFd =
        ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (folderFd >= 0) {
        ::fsync(folderFd);
        ::close(folderFd);
    }
    return {};
}

}  // namespace shadecheck
