#include "vulkan_resources.h"

#include <utility>

namespace shadecheck {

VulkanBuffer& VulkanBuffer::operator=(VulkanBuffer&& o) noexcept {
    if (this != &o) {
        reset();
        device_ = std::exchange(o.device_, VK_NULL_HANDLE);
        buffer_ = std::exchange(o.buffer_, VK_NULL_HANDLE);
        memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
        mapped_ = std::exchange(o.mapped_, nullptr);
        size_ = std::exchange(o.size_, 0);
    }
    return *this;
}

void VulkanBuffer::reset() {
    if (device_ == VK_NULL_HANDLE) return;
    if (mapped_) vkUnmapMemory(device_, memory_);
    if (buffer_ != VK_NULL_HANDLE) vkDestroyBuffer(device_, buffer_, nullptr);
    if (memory_ != VK_NULL_HANDLE) vkFreeMemory(device_, memory_, nullptr);
    device_ = VK_NULL_HANDLE;
    buffer_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
    mapped_ = nullptr;
    size_ = 0;
}

Result<VulkanBuffer> VulkanBuffer::create(const VulkanContext& context, VkDeviceSize size,
                                          VkBufferUsageFlags usage) {
    VulkanBuffer b;
    b.device_ = context.device();
    b.size_ = size;
    VkBufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    info.size = size;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    if (VkResult r = vkCreateBuffer(b.device_, &info, nullptr, &b.buffer_); r != VK_SUCCESS)
        return Error{"vkCreateBuffer failed: " + vkResultName(r)};
    VkMemoryRequirements req{};
    vkGetBufferMemoryRequirements(b.device_, b.buffer_, &req);
    auto type = context.memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                                           VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    if (!type) return Error{"no host-visible coherent memory for a buffer"};
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = *type;
    if (VkResult r = vkAllocateMemory(b.device_, &alloc, nullptr, &b.memory_); r != VK_SUCCESS)
        return Error{"vkAllocateMemory failed: " + vkResultName(r)};
    if (VkResult r = vkBindBufferMemory(b.device_, b.buffer_, b.memory_, 0); r != VK_SUCCESS)
        return Error{"vkBindBufferMemory failed: " + vkResultName(r)};
    if (VkResult r = vkMapMemory(b.device_, b.memory_, 0, VK_WHOLE_SIZE, 0, &b.mapped_);
        r != VK_SUCCESS)
        return Error{"vkMapMemory failed: " + vkResultName(r)};
    return b;
}

VulkanImage& VulkanImage::operator=(VulkanImage&& o) noexcept {
    if (this != &o) {
        reset();
        device_ = std::exchange(o.device_, VK_NULL_HANDLE);
        image_ = std::exchange(o.image_, VK_NULL_HANDLE);
        memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
        view_ = std::exchange(o.view_, VK_NULL_HANDLE);
        width_ = std::exchange(o.width_, 0u);
        height_ = std::exchange(o.height_, 0u);
    }
    return *this;
}

void VulkanImage::reset() {
    if (device_ == VK_NULL_HANDLE) return;
    if (view_ != VK_NULL_HANDLE) vkDestroyImageView(device_, view_, nullptr);
    if (image_ != VK_NULL_HANDLE) vkDestroyImage(device_, image_, nullptr);
    if (memory_ != VK_NULL_HANDLE) vkFreeMemory(device_, memory_, nullptr);
    device_ = VK_NULL_HANDLE;
    image_ = VK_NULL_HANDLE;
    memory_ = VK_NULL_HANDLE;
    view_ = VK_NULL_HANDLE;
    width_ = height_ = 0;
}

Result<VulkanImage> VulkanImage::create(const VulkanContext& context, std::uint32_t width,
                                        std::uint32_t height, VkFormat format,
                                        VkImageUsageFlags usage, VkImageAspectFlags aspect) {
    VulkanImage im;
    im.device_ = context.device();
    im.width_ = width;
    im.height_ = height;
    VkImageCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {width, height, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    if (VkResult r = vkCreateImage(im.device_, &info, nullptr, &im.image_); r != VK_SUCCESS)
        return Error{"vkCreateImage failed: " + vkResultName(r)};
    VkMemoryRequirements req{};
    vkGetImageMemoryRequirements(im.device_, im.image_, &req);
    auto type = context.memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
    if (!type) type = context.memoryType(req.memoryTypeBits, 0);
    if (!type) return Error{"no memory type for an image"};
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = *type;
    if (VkResult r = vkAllocateMemory(im.device_, &alloc, nullptr, &im.memory_); r != VK_SUCCESS)
        return Error{"vkAllocateMemory failed: " + vkResultName(r)};
    if (VkResult r = vkBindImageMemory(im.device_, im.image_, im.memory_, 0); r != VK_SUCCESS)
        return Error{"vkBindImageMemory failed: " + vkResultName(r)};
    VkImageViewCreateInfo view{};
    view.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    view.image = im.image_;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {aspect, 0, 1, 0, 1};
    if (VkResult r = vkCreateImageView(im.device_, &view, nullptr, &im.view_); r != VK_SUCCESS)
        return Error{"vkCreateImageView failed: " + vkResultName(r)};
    return im;
}

}  // namespace shadecheck
