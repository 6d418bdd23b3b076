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
    p.filteredValueBits = 0;
    p.colorBits = 10;
    p.relativeError = 3e-6;
    p.provokingVertex = ProvokingVertex::first;
    p.reasons = {"VkPhysicalDeviceLimits::subPixelPrecisionBits",
                 "VkPhysicalDeviceLimits::subTexelPrecisionBits",
                 "filtered exactly",
                 "VK_FORMAT_R8G8B8A8_UNORM",
                 "GL 2.1 section 2.1.1",
                 "no VK_EXT_provoking_vertex"};

    // A field added to BackendInfo or PrecisionProfile stops these bindings from compiling:
    // set it above, to a value that is not its default, and add it to the codec.
    auto& [name, api, driver, renderer, version, precision, paths] = info;
    auto& [subpixel, subtexel, filteredValue, color, relativeError, provoking, reasons] =
        info.precision;
    auto& [rSubpixel, rSubtexel, rFilteredValue, rColor, rRelativeError, rProvoking] = reasons;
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
    EXPECT_NE(filteredValue, d.filteredValueBits);
    EXPECT_NE(color, d.colorBits);
    EXPECT_NE(relativeError, d.relativeError);
    EXPECT_NE(provoking, d.provokingVertex);
    for (const std::string* r :
         {&rSubpixel, &rSubtexel, &rFilteredValue, &rColor, &rRelativeError, &rProvoking})
        EXPECT_NE(*r, std::string());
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
    changed.precision.reasons.provokingVertex += ".";
    EXPECT_NE(changed, info);
    changed = info;
    changed.paths.pop_back();
    EXPECT_NE(changed, info);
}

TEST(BackendInfoJson, KeepsTheResultsJsonLayout) {
    Json j = backendInfoToJson(everyFieldSet());
    std::vector<std::string> keys;
    for (const auto& item : j.items()) keys.push_back(item.key());
    EXPECT_EQ(keys,
              (std::vector<std::string>{"name", "api", "driver", "renderer", "version", "precision",
                                        "precision_reason", "precision_reasons", "paths"}));
    EXPECT_EQ(j["precision"], (Json{{"subpixel_bits", 4},
                                    {"subtexel_bits", 6},
                                    {"filtered_value_bits", 0},
                                    {"color_bits", 10},
                                    {"relative_error", 3e-6},
                                    {"provoking_vertex", "first"}}));
    EXPECT_EQ(j["precision_reasons"]["subpixel_bits"],
              "VkPhysicalDeviceLimits::subPixelPrecisionBits");
    EXPECT_EQ(j["precision_reasons"]["provoking_vertex"], "no VK_EXT_provoking_vertex");
    EXPECT_NE(j["precision_reason"].get<std::string>().find("no VK_EXT_provoking_vertex"),
              std::string::npos);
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

// nlohmann would cast each of these with undefined behaviour (found reviewing what
// fuzz_results_json reads; each input is a seed of it).
TEST(BackendInfoJson, ABitCountThatDoesNotFitAnIntIsAnErrorNotACast) {
    for (const char* bad : {R"({"name": "gl-x", "precision": {"color_bits": 1e10}})",
                            R"({"name": "gl-x", "precision": {"subpixel_bits": -1e300}})",
                            R"({"name": "gl-x", "precision": {"subtexel_bits": 2147483648}})",
                            R"({"name": "gl-x", "precision": {"filtered_value_bits": 8.5}})"}) {
        Result<BackendInfo> r = backendInfoFromJson(Json::parse(bad));
        ASSERT_FALSE(r.ok()) << bad;
        EXPECT_NE(r.error().message.find("_bits must be an integer"), std::string::npos)
            << r.error().message;
    }
    Result<BackendInfo> fits = backendInfoFromJson(
        Json::parse(R"({"name": "gl-x", "precision": {"color_bits": 2147483647}})"));
    ASSERT_TRUE(fits.ok()) << fits.error().message;
    EXPECT_EQ(fits->precision.colorBits, 2147483647);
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
