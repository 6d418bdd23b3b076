// The report as a person sees it: a real `shadecheck run` (llvmpipe and a deliberately wrong
// driver) opened from file:// in headless Chromium, driven over the DevTools protocol on a
// pipe (--remote-debugging-pipe: JSON messages ending in NUL, commands on the browser's fd 3,
// replies and events on its fd 4). The page must render, its toggle must work, and it may
// log no error and fetch nothing but its own files.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "backend.h"
#include "reference_backend.h"
#include "results_json.h"
#include "run.h"

namespace shadecheck {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The first `chromium` (Debian's name) on PATH, or nothing.
std::optional<std::string> findChromium() {
    const char* path = std::getenv("PATH");
    std::stringstream dirs(path ? path : "");
    for (std::string dir; std::getline(dirs, dir, ':');) {
        for (const char* name : {"chromium", "chromium-browser"}) {
            fs::path p = fs::path(dir) / name;
            if (!dir.empty() && access(p.c_str(), X_OK) == 0) return p.string();
        }
    }
    return std::nullopt;
}

// Headless Chromium on a DevTools pipe, one page attached (flat session mode).
class Browser {
  public:
    // Asks the browser to close, waits up to 5 s for it, then ends its process group (its
    // renderer and utility processes with it), so that nothing writes to its profile after.
    ~Browser() {
        if (pid_ > 0) {
            json message = {{"id", ++lastId_}, {"method", "Browser.close"}};
            std::string text = message.dump();
            text.push_back('\0');
            bool sent = write(in_, text.data(), text.size()) == static_cast<ssize_t>(text.size());
            bool exited = false;
            for (int i = 0; sent && i < 50 && !exited; ++i) {
                exited = waitpid(pid_, nullptr, WNOHANG) == pid_;
                if (!exited) usleep(100 * 1000);
            }
            kill(-pid_, SIGKILL);
            if (!exited) waitpid(pid_, nullptr, 0);
        }
        if (in_ >= 0) close(in_);
        if (out_ >= 0) close(out_);
    }

    // Starts the browser; an empty string on success, else what went wrong.
    std::string start(const std::string& chromium, const fs::path& profile) {
        int toBrowser[2], fromBrowser[2];
        if (pipe(toBrowser) != 0 || pipe(fromBrowser) != 0) return "pipe failed";
        pid_ = fork();
        if (pid_ < 0) return "fork failed";
        if (pid_ == 0) {
            // The child, in a process group of its own: its fd 3 reads our commands, its
            // fd 4 writes its messages.
            setpgid(0, 0);
            dup2(toBrowser[0], 3);
            dup2(fromBrowser[1], 4);
            for (int fd : {toBrowser[0], toBrowser[1], fromBrowser[0], fromBrowser[1]})
                if (fd > 4) close(fd);
            int devNull = open("/dev/null", O_WRONLY);
            dup2(devNull, 1);
            dup2(devNull, 2);
            std::string dataDir = "--user-data-dir=" + profile.string();
            std::vector<const char*> argv = {chromium.c_str(),
                                             "--headless",
                                             "--remote-debugging-pipe",
                                             "--no-sandbox",
                                             "--disable-gpu",
                                             "--no-first-run",
                                             "--no-default-browser-check",
                                             "--disable-background-networking",
                                             "--disable-component-update",
                                             "--disable-sync",
                                             "--disable-extensions",
                                             dataDir.c_str(),
                                             "about:blank",
                                             nullptr};
            execv(chromium.c_str(), const_cast<char* const*>(argv.data()));
            _exit(127);
        }
        close(toBrowser[0]);
        close(fromBrowser[1]);
        in_ = toBrowser[1];
        out_ = fromBrowser[0];
        json target = call("Target.createTarget", {{"url", "about:blank"}});
        if (!target.contains("targetId")) return "Target.createTarget: " + target.dump();
        json attached =
            call("Target.attachToTarget", {{"targetId", target["targetId"]}, {"flatten", true}});
        if (!attached.contains("sessionId")) return "Target.attachToTarget: " + attached.dump();
        session_ = attached["sessionId"];
        for (const char* domain : {"Runtime.enable", "Log.enable", "Network.enable", "Page.enable"})
            call(domain, json::object(), true);
        return "";
    }

    // Sends a command (to the page where `onPage`) and waits for its result; events that
    // arrive meanwhile are kept. An error or a timeout comes back as {"error": ...}.
    json call(const std::string& method, const json& params, bool onPage = false) {
        json message = {{"id", ++lastId_}, {"method", method}, {"params", params}};
        if (onPage) message["sessionId"] = session_;
        std::string text = message.dump();
        text.push_back('\0');
        if (write(in_, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
            return {{"error", "write failed"}};
        for (;;) {
            std::optional<json> m = next(std::chrono::seconds(30));
            if (!m) return {{"error", method + ": no reply within 30 s"}};
            if (m->contains("id") && (*m)["id"] == lastId_)
                return m->contains("result") ? (*m)["result"] : json{{"error", *m}};
            events_.push_back(std::move(*m));
        }
    }

    // Waits for an event of the page; false on timeout.
    bool waitFor(const std::string& method) {
        for (const json& e : events_)
            if (e.value("method", "") == method) return true;
        for (;;) {
            std::optional<json> m = next(std::chrono::seconds(30));
            if (!m) return false;
            events_.push_back(*m);
            if (m->value("method", "") == method) return true;
        }
    }

    // The value of a JavaScript expression in the page.
    json evaluate(const std::string& expression) {
        json r =
            call("Runtime.evaluate", {{"expression", expression}, {"returnByValue", true}}, true);
        if (r.contains("exceptionDetails")) return {{"exception", r["exceptionDetails"]}};
        return r.contains("result") ? r["result"].value("value", json()) : r;
    }

    const std::vector<json>& events() const { return events_; }

  private:
    // One NUL-terminated message, or nothing within the time.
    std::optional<json> next(std::chrono::seconds timeout) {
        auto deadline = std::chrono::steady_clock::now() + timeout;
        for (;;) {
            std::size_t end = buffer_.find('\0');
            if (end != std::string::npos) {
                std::string text = buffer_.substr(0, end);
                buffer_.erase(0, end + 1);
                return json::parse(text, nullptr, false);
            }
            auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0) return std::nullopt;
            pollfd p{out_, POLLIN, 0};
            if (poll(&p, 1, static_cast<int>(left.count())) <= 0) continue;
            char chunk[65536];
            ssize_t n = read(out_, chunk, sizeof chunk);
            if (n <= 0) return std::nullopt;  // the browser is gone
            buffer_.append(chunk, static_cast<std::size_t>(n));
        }
    }

    pid_t pid_ = -1;
    int in_ = -1, out_ = -1;
    int lastId_ = 0;
    std::string session_;
    std::string buffer_;
    std::vector<json> events_;
};

// The reference with a 4 x 4 block painted magenta in the middle of the sphere: a color
// error well inside a covered surface, far from every edge.
class WrongBackend : public Backend {
  public:
    WrongBackend() : inner_(createReferenceBackend()), info_(inner_->describe()) {
        info_.name = "wrong-driver";
    }
    const BackendInfo& describe() const override { return info_; }
    std::optional<std::string> unsupportedReason(const Case& c,
                                                 const std::string& path) const override {
        return inner_->unsupportedReason(c, path);
    }
    Result<Image> render(const Case& c, const SceneGeometry& g, const std::string& path) override {
        Result<Image> image = inner_->render(c, g, path);
        if (!image) return image;
        for (int y = image->height / 2 - 2; y < image->height / 2 + 2; ++y)
            for (int x = image->width / 2 - 2; x < image->width / 2 + 2; ++x) {
                std::uint8_t* p = image->pixel(x, y);
                p[0] = 255, p[1] = 0, p[2] = 255, p[3] = 255;
            }
        return image;
    }

  private:
    std::unique_ptr<Backend> inner_;
    BackendInfo info_;
};

// A lit sphere, whose summary would run a script if it were not escaped.
const char* kSphereCase = R"(summary = "a lit sphere <script>document.title='pwned'</script> & co"
[image]
width = 48
height = 48
[camera]
projection = "perspective"
fovy = 35
near = 1
far = 10
eye = [0, 0, 4]
center = [0, 0, 0]
[render]
lighting = true
depth_test = true
[[lights]]
space = "world"
position = [1, 1, 1, 0]
diffuse = [0.9, 0.9, 0.8, 1]
specular = [1, 1, 1, 1]
[[objects]]
shape = "sphere"
radius = 1
)";

class BrowserReport : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("shadecheck-browser-" + std::to_string(getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_ / "cases" / "lit");
        std::ofstream(dir_ / "cases" / "lit" / "sphere.toml") << kSphereCase;
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }

    fs::path dir_;
};

TEST_F(BrowserReport, AWrongDriverShowsHeatmapMaskAndWorstPixelWithNoErrorsOrNetwork) {
    std::optional<std::string> chromium = findChromium();
    if (!chromium) GTEST_SKIP() << "chromium is not installed (scripts/install-deps.sh adds it)";

    // A real run: the case file, llvmpipe's worker and the wrong driver's.
    RunOptions o;
    o.casesDir = (dir_ / "cases").string();
    o.outDir = (dir_ / "out").string();
    o.backends = {"gl-llvmpipe", "wrong-driver"};
    o.makeBackend = [](const std::string& name) -> Result<std::unique_ptr<Backend>> {
        if (name == "wrong-driver")
            return std::unique_ptr<Backend>(std::make_unique<WrongBackend>());
        return createBackend(name);
    };
    std::ostringstream out, err;
    EXPECT_EQ(runCases(o, out, err), 1) << out.str() << err.str();  // the wrong driver fails

    // The run's own verdict on the wrong driver: a color error at the painted block.
    std::ifstream resultsFile(dir_ / "out" / "results.json");
    std::stringstream resultsText;
    resultsText << resultsFile.rdbuf();
    Result<RunReport> results = parseResultsJson(resultsText.str());
    ASSERT_TRUE(results.ok());
    const CaseResult* wrong = nullptr;
    for (const CaseResult& r : results->results)
        if (r.backend == "wrong-driver") wrong = &r;
    ASSERT_NE(wrong, nullptr);
    EXPECT_EQ(wrong->status, Status::fail);
    EXPECT_EQ(wrong->judgement.worst.cause, Cause::color);
    EXPECT_GE(wrong->judgement.worst.x, 22);
    EXPECT_LE(wrong->judgement.worst.x, 25);

    Browser browser;
    std::string started = browser.start(*chromium, dir_ / "profile");
    ASSERT_EQ(started, "");
    std::string url = "file://" + (dir_ / "out" / "index.html").string();
    json navigated = browser.call("Page.navigate", {{"url", url}}, true);
    ASSERT_FALSE(navigated.contains("errorText")) << navigated.dump();
    ASSERT_TRUE(browser.waitFor("Page.loadEventFired"));

    // The failing row: a visible, loaded heatmap, mask and magnified worst region.
    const std::string row = "document.querySelector('.result.unexpected')";
    EXPECT_EQ(browser.evaluate(row + ".querySelector('.head b').textContent"), "wrong-driver");
    auto visibleImage = [&](const std::string& alt) {
        return browser.evaluate("(() => { const i = " + row + ".querySelector('img[alt=\"" + alt +
                                "\"]'); if (!i) return 'missing'; const b = "
                                "i.getBoundingClientRect(); return i.complete && "
                                "i.naturalWidth > 0 && b.width > 0 && b.height > 0 && "
                                "getComputedStyle(i).visibility === 'visible'; })()");
    };
    // The page's images load lazily: the row is scrolled into view first, as a reader would,
    // and each image is given a few seconds to arrive.
    browser.evaluate(row + ".scrollIntoView()");
    auto loaded = [&](const std::string& alt) {
        json v;
        for (int attempt = 0; attempt < 50; ++attempt) {
            v = visibleImage(alt);
            if (v == true) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
        return v;
    };
    for (const char* alt : {"reference", "driver", "analytic truth", "error heatmap", "cause mask",
                            "band width", "driver, worst region", "heatmap, worst region"})
        EXPECT_EQ(loaded(alt), true) << alt;
    // The mask's legend names the cause; the worst pixel's table names it too, with the
    // driver's magenta value marked outside the band.
    EXPECT_EQ(browser.evaluate(row + ".querySelector('table.worst caption').textContent"
                                     ".includes('color')"),
              true);
    EXPECT_EQ(browser.evaluate(row + ".querySelectorAll('table.worst td.out').length > 0"), true);
    EXPECT_EQ(browser.evaluate(row + ".querySelector('table.worst').getBoundingClientRect()"
                                     ".height > 0"),
              true);

    // The row's three legends (heatmap, cause mask, band width) are uses of the page's
    // symbols, drawn once at its top, and each draws something of the legend's size.
    EXPECT_EQ(browser.evaluate(row + ".querySelectorAll('figure svg.legend use').length"), 3);
    EXPECT_EQ(browser.evaluate("[..." + row +
                               ".querySelectorAll('figure svg.legend use')].every(u => { const "
                               "b = u.getBBox(); return document.getElementById("
                               "u.getAttribute('href').slice(1)) !== null && b.width > 100 && "
                               "b.height > 20; })"),
              true);

    // The blink toggle: the driver's image is hidden until the box is checked.
    const std::string driverOver =
        "getComputedStyle(" + row + ".querySelector('.flip img.flip-driver')).visibility";
    EXPECT_EQ(browser.evaluate(driverOver), "hidden");
    browser.evaluate(row + ".querySelector('.flip label').click()");
    EXPECT_EQ(browser.evaluate(driverOver), "visible");
    browser.evaluate(row + ".querySelector('.flip label').click()");
    EXPECT_EQ(browser.evaluate(driverOver), "hidden");

    // The case's driver comparison names the pair, and its interpolation artefacts say that
    // fixed-function GL cannot draw Phong.
    EXPECT_EQ(browser.evaluate("document.querySelector('details.driver-diffs').textContent"
                               ".includes('wrong-driver')"),
              true);
    EXPECT_EQ(browser.evaluate("document.querySelector('details.artefacts').textContent"
                               ".includes('not expressible')"),
              true);

    // The case file's summary is text, not markup: no script ran.
    EXPECT_EQ(browser.evaluate("document.title"), "shadecheck run");
    EXPECT_EQ(browser.evaluate("document.body.innerText.includes(\"<script>document.title\")"),
              true);
    EXPECT_EQ(browser.evaluate("document.scripts.length"), 0);

    // No console message, exception or log error; every request a file:// one.
    std::size_t requests = 0;
    for (const json& e : browser.events()) {
        std::string method = e.value("method", "");
        EXPECT_NE(method, "Runtime.exceptionThrown") << e.dump();
        if (method == "Runtime.consoleAPICalled") ADD_FAILURE() << e.dump();
        if (method == "Log.entryAdded") {
            std::string level = e["params"]["entry"].value("level", "");
            EXPECT_NE(level, "error") << e.dump();
            EXPECT_NE(level, "warning") << e.dump();
        }
        if (method == "Network.requestWillBeSent") {
            ++requests;
            std::string requested = e["params"]["request"].value("url", "");
            EXPECT_EQ(requested.rfind("file://", 0), 0u) << requested;
        }
    }
    EXPECT_GE(requests, 5u);  // the page and its images went through the listener
}

}  // namespace
}  // namespace shadecheck
