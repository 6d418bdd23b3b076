// junit.xml: the run as CI servers read it (the Ant/Jenkins JUnit schema).
#pragma once

#include <string>

#include "run_report.h"

namespace shadecheck {

// One <testsuite> per backend (those that started, in order, then the skipped ones, then
// any other backend a result names), one <testcase> per result: classname the backend,
// name the case id with the row's path in brackets ("lighting.torus [glsl]"), time in
// seconds. fail, crash, timeout and unexpected-pass carry a
// <failure> (type: the status) with the reason as its message and the numbers as its text;
// skip carries <skipped> with the reason; pass, expected-fail and flake pass, with their
// reason in <system-out>. A failure's images follow it in <system-out> as Jenkins
// attachments, one "[[ATTACHMENT|path]]" line each: below report.runFolder where it is set,
// else relative to the run folder. Case files that could not be read form a last testsuite,
// "case-files", with one failing testcase per file. The tests, failures, errors (always 0)
// and skipped attributes of each suite and of <testsuites> count exactly these.
std::string junitXml(const RunReport& report);

}  // namespace shadecheck
