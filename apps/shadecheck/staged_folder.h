// An output folder that is whole or untouched (run, merge, compare): everything is written
// into a temporary folder beside it, `.<name>.tmp-<pid>-<random>` in the same parent (so one
// file system), which takes the folder's place in one atomic rename when complete. A
// command killed at any moment (SIGINT, SIGTERM, SIGKILL, a full disk) leaves the previous
// folder exactly as it was; a reader never sees old and new files mixed.
#pragma once

#include <sys/types.h>

#include <functional>
#include <memory>
#include <shared_mutex>
#include <string>

#include "result.h"
#include "stop_signals.h"

namespace shadecheck {

class StagedFolder {
  public:
    // Checks that `outDir` is absent, an empty folder, or a folder holding `marker`
    // (results.json for a run, compare.json for a comparison): a folder of anything else
    // is never replaced. Removes the temporary folders beside it of processes that no
    // longer run (a SIGKILLed run's), creates this one, and adds its removal to `stop`.
    static Result<std::unique_ptr<StagedFolder>> create(const std::string& outDir,
                                                        const std::string& marker,
                                                        StopActions& stop);
    // Removes the temporary folder, unless it was committed.
    ~StagedFolder();
    StagedFolder(const StagedFolder&) = delete;
    StagedFolder& operator=(const StagedFolder&) = delete;

    // Where to write: the temporary folder.
    const std::string& path() const { return staging_; }
    // Held shared by each file written into path(): a signal's removal of the folder waits
    // for the file in progress and lets no other start, so the folder cannot come back.
    std::shared_mutex& writing() { return writing_; }
    // Runs `write(path())` holding writing() shared.
    Result<void> write(const std::function<Result<void>(const std::string& dir)>& write);

    // Puts the temporary folder in place of `outDir`: renameat2's RENAME_EXCHANGE swaps the
    // two at once and the old one is removed; where the file system cannot swap, the old
    // one is renamed aside first (a moment without the folder, never a mix).
    Result<void> commit();

  private:
    StagedFolder(std::string target, std::string staging, StopActions& stop)
        : target_(std::move(target)), staging_(std::move(staging)), stop_(stop) {}
    void removeStaging();

    std::string target_;   // the output folder, absolute, links resolved
    std::string staging_;  // the temporary folder beside it
    StopActions& stop_;
    StopActions::Id stopId_ = 0;
    std::shared_mutex writing_;
    bool committed_ = false;
};

// A temporary folder's name for `target` as a StagedFolder of process `pid` makes it, and
// the process that made one (0 for a name that is none).
std::string stagingName(const std::string& target, pid_t pid, std::uint64_t random);
pid_t stagingOwner(const std::string& target, const std::string& name);

}  // namespace shadecheck
