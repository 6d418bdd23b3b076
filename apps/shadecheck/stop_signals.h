// SIGINT and SIGTERM stop a command cleanly: its workers' process groups are killed and its
// temporary folder removed, then the process ends with 128 + the signal (130, 143).
//
// The signals are blocked in the thread that creates a SignalStop, and so in every thread
// it starts later, and one thread of its own reads them from a signalfd: the actions run on
// that thread, as ordinary code (no async-signal-safety to mind), and the only state the
// signals need is the StopActions the command owns, not a global.
#pragma once

#include <signal.h>

#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace shadecheck {

// What a signal must undo of a command's work in progress, added and removed from any
// thread (workers restart on the threads that render).
class StopActions {
  public:
    using Id = std::uint64_t;
    Id add(std::function<void()> action);
    void remove(Id id);
    // Runs every action still added, the latest first (the workers before the folder they
    // write into), and keeps every later add and remove waiting: the process ends next.
    void runAllAndHold();

  private:
    std::mutex mutex_;
    Id next_ = 0;
    std::vector<std::pair<Id, std::function<void()>>> actions_;
};

// While it lives, SIGINT or SIGTERM runs `actions` and ends the process with 128 + the
// signal. Create it before any thread that should not receive the signals. Where the
// kernel refuses a signalfd, the signals keep their default action.
class SignalStop {
  public:
    explicit SignalStop(StopActions& actions);
    ~SignalStop();
    SignalStop(const SignalStop&) = delete;
    SignalStop& operator=(const SignalStop&) = delete;

  private:
    void watch();

    StopActions& actions_;
    sigset_t previousMask_;
    int signalFd_ = -1;
    int wakeFd_ = -1;  // an eventfd: the destructor's word to the thread to end
    std::thread thread_;
};

}  // namespace shadecheck
