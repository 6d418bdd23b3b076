#include "stop_signals.h"

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>

namespace shadecheck {

StopActions::Id StopActions::add(std::function<void()> action) {
    std::lock_guard<std::mutex> lock(mutex_);
    actions_.emplace_back(++next_, std::move(action));
    return next_;
}

void StopActions::remove(Id id) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::erase_if(actions_, [id](const auto& a) { return a.first == id; });
}

void StopActions::runAllAndHold() {
    mutex_.lock();  // never unlocked: the process ends with the actions done
    for (auto a = actions_.rbegin(); a != actions_.rend(); ++a) a->second();
}

SignalStop::SignalStop(StopActions& actions) : actions_(actions) {
    sigset_t stop;
    sigemptyset(&stop);
    sigaddset(&stop, SIGINT);
    sigaddset(&stop, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop, &previousMask_);
    signalFd_ = signalfd(-1, &stop, SFD_CLOEXEC);
    wakeFd_ = eventfd(0, EFD_CLOEXEC);
    if (signalFd_ < 0 || wakeFd_ < 0) {
        if (signalFd_ >= 0) close(signalFd_);
        if (wakeFd_ >= 0) close(wakeFd_);
        signalFd_ = wakeFd_ = -1;
        pthread_sigmask(SIG_SETMASK, &previousMask_, nullptr);
        return;
    }
    thread_ = std::thread([this] { watch(); });
}

SignalStop::~SignalStop() {
    if (!thread_.joinable()) return;
    const std::uint64_t one = 1;
    while (write(wakeFd_, &one, sizeof one) < 0 && errno == EINTR) {
    }
    thread_.join();
    close(signalFd_);
    close(wakeFd_);
    // A signal that came after the thread ended is delivered now, with its default action.
    pthread_sigmask(SIG_SETMASK, &previousMask_, nullptr);
}

void SignalStop::watch() {
    for (;;) {
        pollfd fds[2] = {{signalFd_, POLLIN, 0}, {wakeFd_, POLLIN, 0}};
        if (poll(fds, 2, -1) < 0) {
            if (errno == EINTR) continue;
            return;
        }
        if (fds[1].revents != 0) return;
        signalfd_siginfo info{};
        if (read(signalFd_, &info, sizeof info) != sizeof info) continue;
        actions_.runAllAndHold();
        _exit(128 + static_cast<int>(info.ssi_signo));
    }
}

}  // namespace shadecheck
