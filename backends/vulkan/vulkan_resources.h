// Buffers and images with their own device memory, released by their destructors.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <cstdint>

#include "result.h"
#include "vulkan_context.h"

namespace shadecheck {

class VulkanBuffer {
  public:
    VulkanBuffer() = default;
    ~VulkanBuffer() { reset(); }
    VulkanBuffer(VulkanBuffer&& o) noexcept { *this = static_cast<VulkanBuffer&&>(o); }
    VulkanBuffer& operator=(VulkanBuffer&& o) noexcept;
    VulkanBuffer(const VulkanBuffer&) = delete;
    VulkanBuffer& operator=(const VulkanBuffer&) = delete;

    // A host-visible, coherent buffer of `size` bytes, mapped.
    static Result<VulkanBuffer> create(const VulkanContext& context, VkDeviceSize size,
                                       VkBufferUsageFlags usage);
    void reset();

    VkBuffer handle() const { return buffer_; }
    void* data() const { return mapped_; }
    VkDeviceSize size() const { return size_; }

  private:
    VkDevice device_ = VK_NULL_HANDLE;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    void* mapped_ = nullptr;
    VkDeviceSize size_ = 0;
};

class VulkanImage {
  public:
    VulkanImage() = default;
    ~VulkanImage() { reset(); }
    VulkanImage(VulkanImage&& o) noexcept { *this = static_cast<VulkanImage&&>(o); }
    VulkanImage& operator=(VulkanImage&& o) noexcept;
    VulkanImage(const VulkanImage&) = delete;
    VulkanImage& operator=(const VulkanImage&) = delete;

    // A 2D, one-level, device-local image with a view of `aspect`.
    static Result<VulkanImage> create(const VulkanContext& context, std::uint32_t width,
                                      std::uint32_t height, VkFormat format,
                                      VkImageUsageFlags usage, VkImageAspectFlags aspect);
    void reset();

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    std::uint32_t width() const { return width_; }
    std::uint32_t height() const { return height_; }

  private:
    VkDevice device_ = VK_NULL_HANDLE;
    VkImage image_ = VK_NULL_HANDLE;
    VkDeviceMemory memory_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    std::uint32_t width_ = 0;
    std::uint32_t height_ = 0;
};

}  // namespace shadecheck
