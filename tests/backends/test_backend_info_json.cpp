#include "backend_info_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

namespace shadecheck {
namespace {

using Json = nlohmann::ordered_json;
using ProvokingVertex = PrecisionProfile::ProvokingVertex;

// Every field set to a value that is not its default.
BackendInfo everyFieldSet() {
    BackendInfo info;
    info.name = "vk-test";
    info.api = "vulkan";
    info.driver = "testdriver";
    info.renderer = "a renderer";
    info.version = "1.2.3";
    info.paths = {"glsl", "cpu"};
    PrecisionProfile& p = info.precision;
    p.subpixelBits = 4;
    p.subtexelBits = 6;
    p.colorBits = 10;
    p.relativeError = 3e-6;
    p.provokingVertex = ProvokingVertex::first;
    p.reason = "VkPhysicalDeviceLimits";

    // A field added to BackendInfo or PrecisionProfile stops these bindings from compiling:
    // set it above, to a value that is not its default, and add it to the codec.
    auto& [name, api, driver, renderer, version, precision, paths] = info;
    auto& [subpixel, subtexel, color, relativeError, provoking, reason] = info.precision;
    const BackendInfo defaults;
    const PrecisionProfile& d = defaults.precision;
    EXPECT_NE(name, defaults.name);
    EXPECT_NE(api, defaults.api);
    EXPECT_NE(driver, defaults.driver);
    EXPECT_NE(renderer, defaults.renderer);
    EXPECT_NE(version, defaults.version);
    EXPECT_NE(precision, defaults.precision);
    EXPECT_NE(paths, defaults.paths);
    EXPECT_NE(subpixel, d.subpixelBits);
    EXPECT_NE(subtexel, d.subtexelBits);
    EXPECT_NE(color, d.colorBits);
    EXPECT_NE(relativeError, d.relativeError);
    EXPECT_NE(provoking, d.provokingVertex);
    EXPECT_NE(reason, d.reason);
    return info;
}

TEST(BackendInfoJson, EveryFieldSurvivesTheRoundTrip) {
    const BackendInfo info = everyFieldSet();
    Result<BackendInfo> back = backendInfoFromJson(backendInfoToJson(info));
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(*back, info);
    // And through text, as the worker sends it.
    Result<BackendInfo> text = backendInfoFromJson(Json::parse(backendInfoToJson(info).dump()));
    ASSERT_TRUE(text.ok()) << text.error().message;
    EXPECT_EQ(*text, info);
}

TEST(BackendInfoJson, EqualityMissesNoField) {
    // operator== is defaulted, so a profile that differs in any one field is unequal.
    const BackendInfo info = everyFieldSet();
    BackendInfo changed = info;
    changed.precision.provokingVertex = ProvokingVertex::last;
    EXPECT_NE(changed, info);
    changed = info;
    changed.precision.reason += ".";
    EXPECT_NE(changed, info);
    changed = info;
    changed.paths.pop_back();
    EXPECT_NE(changed, info);
}

TEST(BackendInfoJson, KeepsTheResultsJsonLayout) {
    Json j = backendInfoToJson(everyFieldSet());
    std::vector<std::string> keys;
    for (const auto& item : j.items()) keys.push_back(item.key());
    EXPECT_EQ(keys, (std::vector<std::string>{"name", "api", "driver", "renderer", "version",
                                              "precision", "precision_reason", "paths"}));
    EXPECT_EQ(j["precision"], (Json{{"subpixel_bits", 4},
                                    {"subtexel_bits", 6},
                                    {"color_bits", 10},
                                    {"relative_error", 3e-6},
                                    {"provoking_vertex", "first"}}));
    EXPECT_EQ(j["precision_reason"], "VkPhysicalDeviceLimits");
    EXPECT_EQ(j["paths"], (Json{"glsl", "cpu"}));
    BackendInfo last = everyFieldSet();
    last.precision.provokingVertex = ProvokingVertex::last;
    EXPECT_EQ(backendInfoToJson(last)["precision"]["provoking_vertex"], "last");
}

TEST(BackendInfoJson, AKeyAnOlderWriterLeftOutKeepsItsDefault) {
    Result<BackendInfo> old =
        backendInfoFromJson(Json::parse(R"({"name": "gl-x", "precision": {"subpixel_bits": 4}})"));
    ASSERT_TRUE(old.ok()) << old.error().message;
    BackendInfo expected;
    expected.name = "gl-x";
    expected.precision.subpixelBits = 4;
    EXPECT_EQ(*old, expected);
}

TEST(BackendInfoJson, ARelativeErrorThatIsNotFiniteIsNullAndReadsBackAsNaN) {
    BackendInfo info = everyFieldSet();
    info.precision.relativeError = std::nan("");
    Json j = backendInfoToJson(info);
    EXPECT_TRUE(j["precision"]["relative_error"].is_null());
    Result<BackendInfo> back = backendInfoFromJson(j);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_TRUE(std::isnan(back->precision.relativeError));
}

TEST(BackendInfoJson, WhatCannotBeReadIsAnError) {
    EXPECT_FALSE(backendInfoFromJson(Json::parse(R"({"api": "vulkan"})")).ok());
    EXPECT_FALSE(backendInfoFromJson(Json::parse(R"([1, 2])")).ok());
    EXPECT_FALSE(backendInfoFromJson(Json::parse(R"({"name": 3})")).ok());
    Result<BackendInfo> unknown = backendInfoFromJson(
        Json::parse(R"({"name": "vk-x", "precision": {"provoking_vertex": "middle"}})"));
    ASSERT_FALSE(unknown.ok());
    EXPECT_NE(unknown.error().message.find("middle"), std::string::npos);
}

}  // namespace
}  // namespace shadecheck
