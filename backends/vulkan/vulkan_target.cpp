#include "vulkan_target.h"

#include <array>
#include <cstring>

namespace shadecheck {

Result<void> VulkanTarget::start(const VulkanContext& context, ColorTarget target) {
    Result<std::unique_ptr<VulkanPipelines>> pipelines = VulkanPipelines::create(context, target);
    if (!pipelines) return pipelines.error();
    pipelines_ = std::move(*pipelines);
    device_ = context.device();
    return {};
}

Result<void> VulkanTarget::ensure(const VulkanContext& context, std::uint32_t width,
                                  std::uint32_t height) {
    if (framebuffer_ != VK_NULL_HANDLE && color_.width() == width && color_.height() == height)
        return {};
    if (framebuffer_ != VK_NULL_HANDLE) vkDestroyFramebuffer(device_, framebuffer_, nullptr);
    framebuffer_ = VK_NULL_HANDLE;
    const bool keepDepth = keepsDepth();
    const VkDeviceSize pixelBytes = keepDepth ? 16 : 4;
    Result<VulkanImage> color =
        VulkanImage::create(context, width, height, pipelines_->colorFormat(),
                            VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                            VK_IMAGE_ASPECT_COLOR_BIT);
    if (!color) return color.error();
    Result<VulkanImage> depth = VulkanImage::create(
        context, width, height, pipelines_->depthFormat(),
        keepDepth ? VkImageUsageFlags{VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT |
                                      VK_IMAGE_USAGE_TRANSFER_SRC_BIT}
                  : VkImageUsageFlags{VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT},
        VK_IMAGE_ASPECT_DEPTH_BIT);
    if (!depth) return depth.error();
    Result<VulkanBuffer> readback = VulkanBuffer::create(
        context, VkDeviceSize{width} * height * pixelBytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
    if (!readback) return readback.error();
    if (keepDepth) {
        Result<VulkanBuffer> depthReadback = VulkanBuffer::create(
            context, VkDeviceSize{width} * height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT);
        if (!depthReadback) return depthReadback.error();
        depthReadback_ = std::move(*depthReadback);
    }
    color_ = std::move(*color);
    depth_ = std::move(*depth);
    readback_ = std::move(*readback);

    const std::array<VkImageView, 2> views{color_.view(), depth_.view()};
    VkFramebufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
    info.renderPass = pipelines_->renderPass();
    info.attachmentCount = static_cast<std::uint32_t>(views.size());
    info.pAttachments = views.data();
    info.width = width;
    info.height = height;
    info.layers = 1;
    if (VkResult r = vkCreateFramebuffer(device_, &info, nullptr, &framebuffer_); r != VK_SUCCESS)
        return Error{"vkCreateFramebuffer failed: " + vkResultName(r)};
    return {};
}

void VulkanTarget::recordReadback(VkCommandBuffer cmd) const {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {color_.width(), color_.height(), 1};
    vkCmdCopyImageToBuffer(cmd, color_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           readback_.handle(), 1, &region);
    if (keepsDepth()) {
        VkBufferImageCopy depthRegion = region;
        depthRegion.imageSubresource.aspectMask = VK_IMAGE_ASPECT_DEPTH_BIT;
        vkCmdCopyImageToBuffer(cmd, depth_.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                               depthReadback_.handle(), 1, &depthRegion);
    }
    VkBufferMemoryBarrier toHost{};
    toHost.sType = VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER;
    toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    toHost.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toHost.buffer = readback_.handle();
    toHost.size = VK_WHOLE_SIZE;
    std::array<VkBufferMemoryBarrier, 2> barriers{toHost, toHost};
    barriers[1].buffer = depthReadback_.handle();
    vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 0,
                         nullptr, keepsDepth() ? 2u : 1u, barriers.data(), 0, nullptr);
}

Image VulkanTarget::image() const {
    Image out(static_cast<int>(color_.width()), static_cast<int>(color_.height()));
    std::memcpy(out.rgba.data(), readback_.data(), out.rgba.size());
    return out;
}

FloatReadback VulkanTarget::floatImage() const {
    FloatReadback out(static_cast<int>(color_.width()), static_cast<int>(color_.height()));
    std::memcpy(out.rgba.data(), readback_.data(), out.rgba.size() * sizeof(float));
    // D32_SFLOAT is float already; X8_D24's low 24 bits are the UNORM depth.
    out.depth.resize(out.rgba.size() / 4);
    if (pipelines_->depthFormat() == VK_FORMAT_D32_SFLOAT) {
        std::memcpy(out.depth.data(), depthReadback_.data(), out.depth.size() * sizeof(float));
    } else {
        const auto* d = static_cast<const std::uint32_t*>(depthReadback_.data());
        for (std::size_t i = 0; i < out.depth.size(); ++i)
            out.depth[i] = static_cast<float>((d[i] & 0xFFFFFFu) / 16777215.0);
    }
    return out;
}

void VulkanTarget::reset() {
    if (framebuffer_ != VK_NULL_HANDLE) vkDestroyFramebuffer(device_, framebuffer_, nullptr);
    framebuffer_ = VK_NULL_HANDLE;
    color_.reset();
    depth_.reset();
    readback_.reset();
    depthReadback_.reset();
    pipelines_.reset();
}

}  // namespace shadecheck
