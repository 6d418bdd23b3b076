#include "run_report.h"

namespace shadecheck {

const char* statusName(Status s) {
    switch (s) {
        case Status::pass:
            return "pass";
        case Status::fail:
            return "fail";
        case Status::skip:
            return "skip";
        case Status::crash:
            return "crash";
        case Status::timeout:
            return "timeout";
        case Status::expectedFail:
            return "expected-fail";
        case Status::unexpectedPass:
            return "unexpected-pass";
        case Status::flake:
            return "flake";
    }
    return "unknown";
}

std::string resultKey(const CaseResult& r) {
    return r.caseId + " " + r.backend + " " + r.path;
}

bool isUnexpected(Status s) {
    // A skip, a known failure and a flake (failed, then passed on a rerun) are expected
    // (deqp-runner's baseline semantics); the rest make the run fail.
    switch (s) {
        case Status::fail:
        case Status::crash:
        case Status::timeout:
        case Status::unexpectedPass:
            return true;
        case Status::pass:
        case Status::skip:
        case Status::expectedFail:
        case Status::flake:
            return false;
    }
    return true;
}

}  // namespace shadecheck
