// The images of a run, below its folder: images/<case>/<name>.png (or .exr), the case id and
// the image's name each made a file name by fileName. Rows of a case are judged on several threads
// (--jobs): writing is safe from any of them, and a file that cannot be written is reported
// once on the error stream and leaves its path empty.
#pragma once

#include <atomic>
#include <iosfwd>
#include <mutex>
#include <shared_mutex>
#include <string>
#include <vector>

#include "image.h"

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
    std::shared_lock<std::shared_mutex> writing() {
        return writing_ ? std::shared_lock<std::shared_mutex>(*writing_)
                        : std::shared_lock<std::shared_mutex>();
    }

    std::string runFolder_;
    std::ostream& err_;
    std::shared_mutex* writing_;
    std::mutex errMutex_;
    std::atomic<bool> failed_ = false;
};

}  // namespace shadecheck
