// `shadecheck run` killed at seeded random moments (SIGINT, SIGTERM, SIGKILL) and stopped
// by a full disk (RLIMIT_FSIZE): the run folder is whole or untouched (issue 14, findings 6
// and 7). After each kill the folder is byte for byte the previous complete run's, or, where
// the run got to put its folder in place, a consistent run: every image its results.json
// names is there and no other, junit.xml and index.html have its rows. SIGINT and SIGTERM
// leave no temporary folder and no worker process, and exit 130 and 143.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "run_fixture.h"
#include "staged_folder.h"

namespace shadecheck::harness_test {
namespace {

using Clock = std::chrono::steady_clock;

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// Every file below `dir` by its relative path, with its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
    std::map<std::string, std::string> files;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file())
            files[fs::relative(e.path(), dir).generic_string()] = readFile(e.path());
    return files;
}

// The strings below `j` that name an image of the run folder.
void namedImages(const nlohmann::json& j, std::set<std::string>& names) {
    if (j.is_string() && j.get<std::string>().starts_with("images/"))
        names.insert(j.get<std::string>());
    if (j.is_structured())
        for (const nlohmann::json& v : j) namedImages(v, names);
}

// A finished run's folder: its results.json names exactly the images there are, and
// junit.xml and index.html have every one of its rows.
void expectConsistent(const fs::path& dir) {
    const auto files = snapshot(dir);
    ASSERT_TRUE(files.contains("results.json"));
    const nlohmann::json results = nlohmann::json::parse(files.at("results.json"));
    std::set<std::string> named, present;
    namedImages(results, named);
    for (const auto& [name, bytes] : files)
        if (name.starts_with("images/")) present.insert(name);
    EXPECT_FALSE(named.empty());
    EXPECT_EQ(named, present);
    const std::string junit = files.at("junit.xml"), html = files.at("index.html");
    std::size_t testcases = 0;
    for (std::size_t at = junit.find("<testcase"); at != std::string::npos;
         at = junit.find("<testcase", at + 1))
        ++testcases;
    EXPECT_EQ(testcases, results.at("results").size());
    for (const nlohmann::json& row : results.at("results")) {
        const std::string id = row.at("case").get<std::string>();
        EXPECT_NE(junit.find(id), std::string::npos) << id;
        EXPECT_NE(html.find(id), std::string::npos) << id;
    }
}

// The processes whose parent is this one (the workers of a killed run come to it: it is
// their subreaper).
std::vector<pid_t> children() {
    std::vector<pid_t> found;
    for (const fs::directory_entry& e : fs::directory_iterator("/proc")) {
        const std::string name = e.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        std::string stat = readFile(e.path() / "stat");
        std::size_t close = stat.rfind(')');
        if (close == std::string::npos) continue;
        std::istringstream rest(stat.substr(close + 2));
        char state = 0;
        pid_t parent = 0;
        rest >> state >> parent;
        if (parent == getpid()) found.push_back(std::stoi(name));
    }
    return found;
}

// Reaps the children that end within `limit`; true when none is left.
bool noChildrenWithin(double limit) {
    const auto until = Clock::now() + std::chrono::duration<double>(limit);
    for (;;) {
        while (waitpid(-1, nullptr, WNOHANG) > 0) {
        }
        if (children().empty()) return true;
        if (Clock::now() > until) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
}

class RunKill : public RunFixture {
  protected:
    void SetUp() override {
        RunFixture::SetUp();
        ASSERT_EQ(prctl(PR_SET_CHILD_SUBREAPER, 1), 0);
        for (int i = 0; i < 2; ++i) {
            writeCase("sphere_" + std::to_string(i) + ".toml", kLitSphere);
            writeCase("quad_" + std::to_string(i) + ".toml", quadCase("a quad"));
        }
    }
    fs::path out() const { return dir_ / "out"; }

    // `shadecheck run` on the cases into out(), its output in log.txt, or into the pipe
    // `output` where given (a file size limit would cut a log file short); `fileSizeLimit`
    // bytes per file where given.
    pid_t start(rlim_t fileSizeLimit = RLIM_INFINITY, int output = -1) {
        const std::string cases = (dir_ / "cases").string(), target = out().string(),
                          log = (dir_ / "log.txt").string();
        fs::remove(log);  // not the last run's lines: waitForStart reads it
        pid_t pid = fork();
        if (pid == 0) {
            int fd = output >= 0 ? output : open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
            dup2(fd, 1);
            dup2(fd, 2);
            const rlimit limit{fileSizeLimit, fileSizeLimit};
            setrlimit(RLIMIT_FSIZE, &limit);
            // --filter: no probes, which a whole run adds (they are not what is tested here).
            execl(SHADECHECK_BINARY, "shadecheck", "run", "--cases", cases.c_str(), "--backends",
                  "reference,gl-llvmpipe", "--jobs", "2", "--filter", ".", "--out", target.c_str(),
                  static_cast<char*>(nullptr));
            _exit(127);
        }
        return pid;
    }
    int wait(pid_t pid) {
        int status = 0;
        waitpid(pid, &status, 0);
        return status;
    }
    // The temporary folders beside out() (of any process).
    std::vector<std::string> staging() const {
        std::vector<std::string> found;
        for (const fs::directory_entry& e : fs::directory_iterator(dir_))
            if (stagingOwner(out().string(), e.path().filename().string()) > 0)
                found.push_back(e.path().filename().string());
        return found;
    }
    // Waits until `pid` has started its backends (its first line is out): it handles the
    // signals from then on and writes into the run folder. false if it ended first.
    bool waitForStart(pid_t pid) {
        for (;;) {
            if (readFile(dir_ / "log.txt").starts_with("backend ")) return true;
            siginfo_t ended{};
            if (waitid(P_PID, static_cast<id_t>(pid), &ended, WEXITED | WNOHANG | WNOWAIT) != 0 ||
                ended.si_pid != 0)
                return false;
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    }
};

TEST_F(RunKill, AKilledRunLeavesThePreviousRunAsItWas) {
    // A first complete run, timed from its start on.
    pid_t first = start();
    ASSERT_TRUE(waitForStart(first));
    const auto t0 = Clock::now();
    int status = wait(first);
    const double runSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(dir_ / "log.txt");
    expectConsistent(out());
    auto previous = snapshot(out());

    const unsigned seed = 14;
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> moment(0.0, 1.1 * runSeconds);
    const int signals[] = {SIGINT, SIGTERM, SIGKILL};
    int untouched = 0;
    for (int i = 0; i < 8; ++i) {
        const int sig = signals[i % 3];
        const double after = moment(random);
        SCOPED_TRACE("seed " + std::to_string(seed) + ", kill " + std::to_string(i) + ": signal " +
                     std::to_string(sig) + " " + std::to_string(after) + " s into " +
                     std::to_string(runSeconds) + " s");
        pid_t pid = start();
        ASSERT_TRUE(waitForStart(pid));
        std::this_thread::sleep_for(std::chrono::duration<double>(after));
        kill(pid, sig);
        status = wait(pid);
        const bool finished = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        if (sig == SIGKILL) {
            EXPECT_TRUE(finished || (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL));
        } else {
            EXPECT_TRUE(finished || (WIFEXITED(status) && WEXITSTATUS(status) == 128 + sig))
                << "status " << status << "\n"
                << readFile(dir_ / "log.txt");
            EXPECT_EQ(staging(), std::vector<std::string>{});
        }
        // The workers: killed by the run (SIGINT, SIGTERM), or ending when they find the
        // parent gone (SIGKILL).
        EXPECT_TRUE(noChildrenWithin(sig == SIGKILL ? 10.0 : 2.0));
        for (pid_t left : children()) kill(left, SIGKILL);
        noChildrenWithin(2.0);

        auto now = snapshot(out());
        if (now == previous) {
            ++untouched;
            continue;
        }
        // Changed: only as a whole, to a complete run (the kill came after its folder was
        // put in place).
        expectConsistent(out());
        previous = std::move(now);
    }
    EXPECT_GT(untouched, 0) << "no kill came before a run was complete";
    std::cout << "8 kills: " << untouched << " left the previous run untouched, " << 8 - untouched
              << " came after the run was complete\n";

    // A complete run after them removes what a SIGKILLed run left behind.
    status = wait(start());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(dir_ / "log.txt");
    expectConsistent(out());
    EXPECT_EQ(staging(), std::vector<std::string>{});
}

// A full disk (a file size limit): an image that cannot be written, or results.json, stops
// the run with exit 2 and the reason, the previous run untouched and nothing left behind.
TEST_F(RunKill, AFullDiskLeavesThePreviousRunAsItWas) {
    int status = wait(start());
    ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << readFile(dir_ / "log.txt");
    const auto previous = snapshot(out());
    for (rlim_t limit : {rlim_t{512}, rlim_t{16384}}) {  // smaller than a PNG; than results.json
        SCOPED_TRACE("file size limit " + std::to_string(limit));
        int output[2];
        ASSERT_EQ(pipe(output), 0);
        pid_t pid = start(limit, output[1]);
        close(output[1]);
        std::string log;  // until every writer is gone: the run and its workers
        char buffer[4096];
        for (ssize_t n; (n = read(output[0], buffer, sizeof buffer)) > 0;) log.append(buffer, n);
        close(output[0]);
        status = wait(pid);
        EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2) << status << "\n" << log;
        EXPECT_NE(log.find("File too large"), std::string::npos) << log;
        EXPECT_TRUE(snapshot(out()) == previous);
        EXPECT_EQ(staging(), std::vector<std::string>{});
        EXPECT_TRUE(noChildrenWithin(2.0));
    }
}

}  // namespace
}  // namespace shadecheck::harness_test
