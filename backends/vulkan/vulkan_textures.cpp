// The Vulkan backend's textures and samplers (vulkan_textures.h).
#include "vulkan_textures.h"

#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "texture.h"
#include "vulkan_pipeline.h"  // kColorFormat

namespace shadecheck {
namespace {

VkSamplerAddressMode toVk(TextureWrap w) {
    switch (w) {
        case TextureWrap::repeat:
            return VK_SAMPLER_ADDRESS_MODE_REPEAT;
        case TextureWrap::clampToEdge:
            return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        case TextureWrap::mirroredRepeat:
            return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    }
    return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

VkFilter toVk(TextureFilter f) {
    return f == TextureFilter::nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
}

// The texels as RGBA8, read from the rows glTexImage2D would get (paddedRows) so that the
// unpack alignment is honoured the same way; an RGB texel gets alpha 1 (GL 2.1 table 3.15),
// and the RGB texture function keeps the fragment's alpha (the shader's mode2.w).
std::vector<std::uint8_t> rgbaTexels(const Texture& tex) {
    const TexelImage& image = tex.image;
    const std::vector<std::uint8_t> rows = paddedRows(image, tex.unpackAlignment);
    const std::size_t stride = paddedRowBytes(image, tex.unpackAlignment);
    const int channels = image.channels();
    std::vector<std::uint8_t> out(static_cast<std::size_t>(image.width) * image.height * 4, 255);
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i)
            for (int ch = 0; ch < channels; ++ch)
                out[(static_cast<std::size_t>(j) * image.width + i) * 4 + ch] =
                    rows[static_cast<std::size_t>(j) * stride +
                         static_cast<std::size_t>(i) * channels + ch];
    return out;
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                  VkAccessFlags srcAccess, VkAccessFlags dstAccess, VkPipelineStageFlags srcStage,
                  VkPipelineStageFlags dstStage) {
    VkImageMemoryBarrier b{};
    b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
    b.srcAccessMask = srcAccess;
    b.dstAccessMask = dstAccess;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

// Records the upload of `rgba` (width x height texels) into `image`, ending shader-readable.
void recordUpload(VkCommandBuffer cmd, const VulkanBuffer& staging, const VulkanImage& image) {
    imageBarrier(cmd, image.handle(), VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT,
                 VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {image.width(), image.height(), 1};
    vkCmdCopyBufferToImage(cmd, staging.handle(), image.handle(),
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    imageBarrier(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT,
                 VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                 VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
}

}  // namespace

VulkanTextures::~VulkanTextures() {
    for (auto& [key, s] : samplers_) vkDestroySampler(context_.device(), s, nullptr);
}

// Samplers are few (filters x wraps): kept for the backend's life.
Result<VkSampler> VulkanTextures::sampler(const Texture& tex) {
    const SamplerKey key{tex.minFilter, tex.magFilter, tex.wrapS, tex.wrapT};
    if (auto it = samplers_.find(key); it != samplers_.end()) return it->second;
    VkSamplerCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
    info.magFilter = toVk(tex.magFilter);
    info.minFilter = toVk(tex.minFilter);
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = toVk(tex.wrapS);
    info.addressModeV = toVk(tex.wrapT);
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    // One level, and GL's choice between the min and mag filter (lambda > c = 0 minifies).
    // Vulkan clamps lambda to [minLod, maxLod] BEFORE that choice, so maxLod 0 would always
    // magnify; maxLod 0.25 with MIPMAP_MODE_NEAREST keeps lambda's sign and still selects
    // level 0 (the Vulkan spec's note on emulating GL's non-mipmapped min filters).
    info.minLod = 0.0f;
    info.maxLod = 0.25f;
    info.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK;
    info.unnormalizedCoordinates = VK_FALSE;
    VkSampler s = VK_NULL_HANDLE;
    if (VkResult r = vkCreateSampler(context_.device(), &info, nullptr, &s); r != VK_SUCCESS)
        return Error{"vkCreateSampler failed: " + vkResultName(r)};
    samplers_.emplace(key, s);
    return s;
}

Result<CaseTexture> VulkanTextures::upload(const Texture& tex, VkCommandBuffer cmd) {
    CaseTexture out;
    const auto w = static_cast<std::uint32_t>(tex.image.width);
    const auto h = static_cast<std::uint32_t>(tex.image.height);
    const std::vector<std::uint8_t> texels = rgbaTexels(tex);
    Result<VulkanImage> image = VulkanImage::create(
        context_, w, h, kColorFormat, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
        VK_IMAGE_ASPECT_COLOR_BIT);
    if (!image) return image.error();
    Result<VulkanBuffer> staging =
        VulkanBuffer::create(context_, texels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    if (!staging) return staging.error();
    std::memcpy(staging->data(), texels.data(), texels.size());
    Result<VkSampler> s = sampler(tex);
    if (!s) return s.error();
    out.image = std::move(*image);
    out.staging = std::move(*staging);
    out.sampler = *s;
    recordUpload(cmd, out.staging, out.image);
    return out;
}

Result<VkDescriptorImageInfo> VulkanTextures::placeholder(VkCommandBuffer cmd,
                                                          VulkanBuffer& staging) {
    if (!placeholderReady_) {
        Result<VulkanImage> im =
            VulkanImage::create(context_, 1, 1, kColorFormat,
                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                VK_IMAGE_ASPECT_COLOR_BIT);
        if (!im) return im.error();
        Result<VulkanBuffer> texel =
            VulkanBuffer::create(context_, 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
        if (!texel) return texel.error();
        std::memset(texel->data(), 255, 4);
        placeholder_ = std::move(*im);
        staging = std::move(*texel);
        recordUpload(cmd, staging, placeholder_);
        placeholderReady_ = true;
    }
    Texture nearest;
    nearest.minFilter = nearest.magFilter = TextureFilter::nearest;
    Result<VkSampler> s = sampler(nearest);
    if (!s) return s.error();
    return VkDescriptorImageInfo{*s, placeholder_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
}

}  // namespace shadecheck
