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

struct PipelineKey {
    bool depthTest = false;
    DepthFunc depthFunc = DepthFunc::less;
    FrontFace frontFace = FrontFace::ccw;
    auto operator<=>(const PipelineKey&) const = default;

    static PipelineKey of(const RenderState& r) { return {r.depthTest, r.depthFunc, r.frontFace}; }
};

class VulkanPipelines {
  public:
    static Result<std::unique_ptr<VulkanPipelines>> create(const VulkanContext& context);
    ~VulkanPipelines();
    VulkanPipelines(const VulkanPipelines&) = delete;
    VulkanPipelines& operator=(const VulkanPipelines&) = delete;

    VkRenderPass renderPass() const { return renderPass_; }
    VkDescriptorSetLayout setLayout() const { return setLayout_; }
    VkPipelineLayout layout() const { return layout_; }
    VkFormat depthFormat() const { return depthFormat_; }

    Result<VkPipeline> get(const PipelineKey& key);

  private:
    explicit VulkanPipelines(const VulkanContext& context) : context_(context) {}
    std::optional<Error> start();

    const VulkanContext& context_;
    VkFormat depthFormat_ = VK_FORMAT_D32_SFLOAT;
    VkRenderPass renderPass_ = VK_NULL_HANDLE;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    VkShaderModule vertex_ = VK_NULL_HANDLE;
    VkShaderModule fragment_ = VK_NULL_HANDLE;
    std::map<PipelineKey, VkPipeline> pipelines_;
};

}  // namespace shadecheck
