// The render pass, descriptor layout and graphics pipelines of the fixed-function shaders,
// created once per device. Pipelines are cached by the state that is baked into them (the
// depth test and its compare op, the front face: everything else a case varies is in the
// uniform block, and the viewport is dynamic).
#pragma once

#include <vulkan/vulkan.h>

#include <map>
#include <memory>
#include <optional>

#include "case.h"
#include "result.h"
#include "vulkan_context.h"

namespace shadecheck {

constexpr VkFormat kColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
// The float target of renderFloat (the probes): color as float32, depth kept for reading back.
constexpr VkFormat kFloatColorFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
enum class ColorTarget { unorm8, float32 };

struct PipelineKey {
    bool depthTest = false;
    DepthFunc depthFunc = DepthFunc::less;
    FrontFace frontFace = FrontFace::ccw;
    auto operator<=>(const PipelineKey&) const = default;

    static PipelineKey of(const RenderState& r) { return {r.depthTest, r.depthFunc, r.frontFace}; }
};

class VulkanPipelines {
  public:
    static Result<std::unique_ptr<VulkanPipelines>> create(
        const VulkanContext& context, ColorTarget target = ColorTarget::unorm8);
    ~VulkanPipelines();
    VulkanPipelines(const VulkanPipelines&) = delete;
    VulkanPipelines& operator=(const VulkanPipelines&) = delete;

    VkRenderPass renderPass() const { return renderPass_; }
    VkDescriptorSetLayout setLayout() const { return setLayout_; }
    VkPipelineLayout layout() const { return layout_; }
    VkFormat depthFormat() const { return depthFormat_; }
    VkFormat colorFormat() const {
        return target_ == ColorTarget::float32 ? kFloatColorFormat : kColorFormat;
    }
    // float32: the render pass stores depth and leaves it ready for a copy to a buffer.
    ColorTarget target() const { return target_; }

    Result<VkPipeline> get(const PipelineKey& key);

  private:
    VulkanPipelines(const VulkanContext& context, ColorTarget target)
        : context_(context), target_(target) {}
    Result<void> start();

    const VulkanContext& context_;
    ColorTarget target_;
    VkFormat depthFormat_ = VK_FORMAT_D32_SFLOAT;
    VkRenderPass renderPass_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkShaderModule vertex_ = VK_NULL_HANDLE;
    VkShaderModule fragment_ = VK_NULL_HANDLE;
    std::map<PipelineKey, VkPipeline> pipelines_;
};

}  // namespace shadecheck
