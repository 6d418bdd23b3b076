// The images of a run, below its folder: images/<case>/<name>.png (or .exr), the case id and
// the image's name each made a file name by fileName. Rows of a case are judged on several threads
// (--jobs): writing is safe from any of them, and a file that cannot be written is reported
// once on the error stream and leaves its path empty.
//
// Each distinct image is encoded once per run: an image whose content (size and pixels; for
// EXR, size, channel names and values) equals one already written is a hard link to that
// first file under its own name (issue 13: the same pixels came under many names, a case's
// truth difference once per backend, llvmpipe's and softpipe's equal drawings), so that
// every path the reports name exists and the folder holds each image's bytes once. Where the
// link cannot be made (a file system without hard links, the first file gone), the image is
// encoded as it would be without one. Content is keyed by SHA-256.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <iosfwd>
#include <map>
#include <mutex>
#include <set>
#include <shared_mutex>
#include <string>
#include <vector>

#include "content_hash.h"
#include "image.h"
#include "result.h"

namespace shadecheck {

// A case id or image name as a file or folder name below the run folder, one per name: a
// name of [A-Za-z0-9._-] that starts with neither '.' nor '-' stays as it is; any other has
// every other character made '_' and a hash of the whole name appended ("x y" ->
// "x_y-1a2b3c4d"), so that "x y", "x+y" and "x_y" get three folders and ".." none of the
// run folder's own.
std::string fileName(const std::string& name);

class ImageStore {
  public:
    // `writing`, where given, is held shared while each file is written (StagedFolder).
    ImageStore(std::string runFolder, std::ostream& err, std::shared_mutex* writing = nullptr)
        : runFolder_(std::move(runFolder)), err_(err), writing_(writing) {}

    // The path relative to the run folder, or "" if the file could not be written.
    std::string png(const std::string& caseId, const std::string& name, const Image& image);
    // An OpenEXR file of width * height pixels with `channels` (writeExr, image_io.h).
    std::string exr(const std::string& caseId, const std::string& name, int width, int height,
                    const std::vector<std::string>& channels, const std::vector<float>& values);
    // Whether a file could not be written (a full disk): the run is then not whole.
    bool failed() const { return failed_; }

  private:
    // images/<case>/<file>, relative to the run folder, its folder made (a folder that
    // cannot be made shows as the write's own error).
    std::string prepare(const std::string& caseId, const std::string& file);
    void report(const std::string& message);
    // Puts a file of `content` at `rel`: a hard link to this run's first file of that content,
    // or else what `encode(absolute path)` writes, whole or not at all either way. The path,
    // or "" (reported) where neither could be written.
    std::string store(const std::string& rel, const Digest& content,
                      const std::function<Result<void>(const std::string&)>& encode);
    // `rel` as a new name of `first` (both relative to the run folder): linked to a
    // temporary name and renamed over `rel`, so that `rel` is whole or keeps what it held.
    bool link(const std::string& first, const std::string& rel);
    std::shared_lock<std::shared_mutex> writing() {
        return writing_ ? std::shared_lock<std::shared_mutex>(*writing_)
                        : std::shared_lock<std::shared_mutex>();
    }

    std::string runFolder_;
    std::ostream& err_;
    std::shared_mutex* writing_;
    std::mutex errMutex_;
    // The first file of each content written this run, and the other way round, so that a
    // file written over with other content is no longer linked to. Links are made holding
    // the mutex, so that no first file changes under a link being made.
    std::mutex firstMutex_;
    std::map<Digest, std::string> firstFile_;
    std::map<std::string, Digest> firstContent_;
    // Contents a thread is writing: another thread with the same content waits for that
    // file, to link to it, rather than write a second copy beside it.
    std::set<Digest> writingContent_;
    std::condition_variable contentWritten_;
    std::atomic<bool> failed_ = false;
};

}  // namespace shadecheck
