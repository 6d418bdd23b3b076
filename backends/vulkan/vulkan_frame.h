// One case drawn on the Vulkan device: the vertices in a buffer that grows as needed, one
// uniform block and descriptor set per draw, the render pass recorded into the backend's one
// command buffer with the textures' uploads and the target's read-back, submitted, and waited
// for on the backend's one fence.
#pragma once

#include <vulkan/vulkan.h>

#include "case.h"
#include "geometry.h"
#include "result.h"
#include "vulkan_context.h"
#include "vulkan_resources.h"
#include "vulkan_target.h"
#include "vulkan_textures.h"

namespace shadecheck {

class VulkanFrame {
  public:
    explicit VulkanFrame(const VulkanContext& context) : context_(context) {}
    ~VulkanFrame();  // the device must be idle
    VulkanFrame(const VulkanFrame&) = delete;
    VulkanFrame& operator=(const VulkanFrame&) = delete;

    // The command pool, command buffer and fence, once.
    Result<void> start();

    // Draws `c` (checkDrawable passed) into `target` at the case's size and waits until the
    // read-back is complete: what target.image() or floatImage() returns then.
    Result<void> draw(const Case& c, const SceneGeometry& geometry, VulkanTarget& target,
                      VulkanTextures& textures);

  private:
    struct CaseResources;
    Result<void> uploadVertices(const SceneGeometry& geometry);
    Result<void> prepareDraws(const Case& c, const SceneGeometry& geometry,
                              VkDescriptorSetLayout layout, VulkanTextures& textures,
                              CaseResources& resources);
    void recordPass(const Case& c, const SceneGeometry& geometry, VulkanTarget& target,
                    VkPipeline pipeline, const CaseResources& resources);
    Result<void> submit();

    const VulkanContext& context_;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    VulkanBuffer vertices_;
};

}  // namespace shadecheck
