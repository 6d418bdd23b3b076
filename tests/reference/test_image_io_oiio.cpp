// image_io's files checked by a second, independent implementation: OpenImageIO reads what
// writePng and writeExr wrote, and readPng and readExr read what OpenImageIO wrote.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "image_io.h"

namespace shadecheck {
namespace {

std::string tempPath(const std::string& name) {
    return (std::filesystem::temp_directory_path() / name).string();
}

// Every byte value in every channel, alpha included, translucent texels among them.
Image allByteValues() {
    Image img(16, 16);
    for (std::size_t i = 0; i < img.rgba.size(); ++i)
        img.rgba[i] = static_cast<std::uint8_t>((i * 37 + i / 4) % 256);
    return img;
}

TEST(ImageIoAgainstOpenImageIo, OurPngDecodesToTheSamePixelsUnpremultiplied) {
    const Image img = allByteValues();
    const std::string path = tempPath("shadecheck-oiio-ours.png");
    ASSERT_TRUE(writePng(path, img).ok());
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    ASSERT_TRUE(in) << OIIO::geterror();
    ASSERT_EQ(in->spec().width, 16);
    ASSERT_EQ(in->spec().nchannels, 4);
    std::vector<std::uint8_t> back(img.rgba.size());
    ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, back.data()));
    EXPECT_EQ(back, img.rgba);
    std::filesystem::remove(path);
}

TEST(ImageIoAgainstOpenImageIo, TheirRgbPngReadsWithAnOpaqueAlpha) {
    const std::string path = tempPath("shadecheck-oiio-theirs.png");
    std::vector<std::uint8_t> rgb(5 * 3 * 3);
    for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * 5);
    {
        auto out = OIIO::ImageOutput::create(path);
        ASSERT_TRUE(out);
        ASSERT_TRUE(out->open(path, OIIO::ImageSpec(5, 3, 3, OIIO::TypeDesc::UINT8)));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgb.data()));
        ASSERT_TRUE(out->close());
    }
    Result<Image> back = readPng(path, 5);
    ASSERT_TRUE(back.ok()) << formatError(back.error());
    for (std::size_t p = 0; p < 15; ++p) {
        for (std::size_t ch = 0; ch < 3; ++ch)
            EXPECT_EQ(back->rgba[p * 4 + ch], rgb[p * 3 + ch]) << "pixel " << p;
        EXPECT_EQ(back->rgba[p * 4 + 3], 255) << "pixel " << p;
    }
    std::filesystem::remove(path);
}

TEST(ImageIoAgainstOpenImageIo, OurExrHasItsChannelsByNameAndItsFloats) {
    // Given out of OpenEXR's sorted order: each value must stay with its channel's name.
    const std::vector<std::string> channels = {"excess", "bandwidth", "error"};
    std::vector<float> values;
    for (int i = 0; i < 2 * 3 * 3; ++i) values.push_back(0.1f * static_cast<float>(i) + 1e-3f);
    const std::string path = tempPath("shadecheck-oiio-ours.exr");
    ASSERT_TRUE(writeExr(path, 2, 3, channels, values).ok());
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in) << OIIO::geterror();
    const OIIO::ImageSpec& spec = in->spec();
    ASSERT_EQ(spec.width, 2);
    ASSERT_EQ(spec.height, 3);
    ASSERT_EQ(spec.nchannels, 3);
    std::vector<float> theirs(values.size());
    ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::FLOAT, theirs.data()));
    for (std::size_t c = 0; c < 3; ++c) {
        const auto at = static_cast<std::size_t>(spec.channelindex(channels[c]));
        for (std::size_t p = 0; p < 6; ++p)
            EXPECT_EQ(theirs[p * 3 + at], values[p * 3 + c]) << channels[c] << " pixel " << p;
    }
    EXPECT_EQ(spec.get_string_attribute("compression"), "zip");
    // And readExr gives the same pixels, its channels in the file's (sorted) order.
    Result<FloatImage> ours = readExr(path);
    ASSERT_TRUE(ours.ok()) << formatError(ours.error());
    EXPECT_EQ(ours->channels, (std::vector<std::string>{"bandwidth", "error", "excess"}));
    EXPECT_EQ(ours->values, theirs);
    std::filesystem::remove(path);
}

}  // namespace
}  // namespace shadecheck
