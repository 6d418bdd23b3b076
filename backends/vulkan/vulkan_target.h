// A render target of the Vulkan backend: the pipelines whose render pass fixes its formats
// (RGBA8 for render, RGBA32F with depth kept for renderFloat), and its images, framebuffer
// and host-visible readback buffers, kept while the case size stays the same.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>

#include "float_readback.h"
#include "image.h"
#include "result.h"
#include "vulkan_context.h"
#include "vulkan_pipeline.h"
#include "vulkan_resources.h"

namespace shadecheck {

class VulkanTarget {
  public:
    VulkanTarget() = default;
    ~VulkanTarget() { reset(); }
    VulkanTarget(const VulkanTarget&) = delete;
    VulkanTarget& operator=(const VulkanTarget&) = delete;

    // The pipelines of `target`'s formats, once.
    Result<void> start(const VulkanContext& context, ColorTarget target);
    bool started() const { return pipelines_ != nullptr; }
    VulkanPipelines& pipelines() { return *pipelines_; }
    VkFramebuffer framebuffer() const { return framebuffer_; }

    // Images, framebuffer and readback buffers of width x height, unless they have that size.
    Result<void> ensure(const VulkanContext& context, std::uint32_t width, std::uint32_t height);
    // After the render pass: color (and depth for the float target) to the readback buffers,
    // tightly packed, and their writes made visible to the host.
    void recordReadback(VkCommandBuffer cmd) const;
    // What the last submitted readback holds, row 0 the framebuffer's row 0.
    Image image() const;
    FloatReadback floatImage() const;
    // Releases everything, the pipelines last; the device must be idle.
    void reset();

  private:
    bool keepsDepth() const { return pipelines_->target() == ColorTarget::float32; }

    std::unique_ptr<VulkanPipelines> pipelines_;
    VkDevice device_ = VK_NULL_HANDLE;
    VulkanImage color_, depth_;
    VkFramebuffer framebuffer_ = VK_NULL_HANDLE;
    VulkanBuffer readback_, depthReadback_;
};

}  // namespace shadecheck
