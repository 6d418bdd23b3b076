#include "run_report.h"

#include <gtest/gtest.h>

#include <string>

namespace shadecheck {
namespace {

TEST(RunReport, StatusNamesAreTheSchemaSpelling) {
    EXPECT_STREQ(statusName(Status::pass), "pass");
    EXPECT_STREQ(statusName(Status::fail), "fail");
    EXPECT_STREQ(statusName(Status::skip), "skip");
    EXPECT_STREQ(statusName(Status::crash), "crash");
    EXPECT_STREQ(statusName(Status::timeout), "timeout");
    EXPECT_STREQ(statusName(Status::expectedFail), "expected-fail");
    EXPECT_STREQ(statusName(Status::unexpectedPass), "unexpected-pass");
    EXPECT_STREQ(statusName(Status::flake), "flake");
}

TEST(RunReport, FailuresCrashesTimeoutsAndUnexpectedPassesAreUnexpected) {
    EXPECT_TRUE(isUnexpected(Status::fail));
    EXPECT_TRUE(isUnexpected(Status::crash));
    EXPECT_TRUE(isUnexpected(Status::timeout));
    EXPECT_TRUE(isUnexpected(Status::unexpectedPass));
    EXPECT_FALSE(isUnexpected(Status::pass));
    EXPECT_FALSE(isUnexpected(Status::skip));
    EXPECT_FALSE(isUnexpected(Status::expectedFail));
    EXPECT_FALSE(isUnexpected(Status::flake));
}

}  // namespace
}  // namespace shadecheck
