// The sampled textures of the Vulkan backend: a case's texture as an RGBA8 image filled from
// a staging buffer in the case's command buffer, with a sampler of its filters and wraps
// (kept for the backend's life: they are few), and the 1x1 texture bound where an object has
// none (every binding must be valid).
#pragma once

#include <vulkan/vulkan.h>

#include <map>

#include "case.h"
#include "result.h"
#include "vulkan_context.h"
#include "vulkan_resources.h"

namespace shadecheck {

// A sampled texture of one case: its image, the staging buffer that fills it, its sampler;
// kept until the command buffer that uploads it has completed.
struct CaseTexture {
    VulkanImage image;
    VulkanBuffer staging;
    VkSampler sampler = VK_NULL_HANDLE;
};

class VulkanTextures {
  public:
    explicit VulkanTextures(const VulkanContext& context) : context_(context) {}
    ~VulkanTextures();  // the device must be idle
    VulkanTextures(const VulkanTextures&) = delete;
    VulkanTextures& operator=(const VulkanTextures&) = delete;

    // Records the upload of `tex` (checkDrawable passed) into `cmd`, ending shader-readable.
    Result<CaseTexture> upload(const Texture& tex, VkCommandBuffer cmd);
    // The 1x1 opaque white texture with a NEAREST sampler; its upload is recorded into `cmd`
    // the first time, from `staging`, which must live until `cmd` has completed.
    Result<VkDescriptorImageInfo> placeholder(VkCommandBuffer cmd, VulkanBuffer& staging);

  private:
    struct SamplerKey {
        TextureFilter minFilter, magFilter;
        TextureWrap wrapS, wrapT;
        auto operator<=>(const SamplerKey&) const = default;
    };
    Result<VkSampler> sampler(const Texture& tex);

    const VulkanContext& context_;
    std::map<SamplerKey, VkSampler> samplers_;
    VulkanImage placeholder_;
    bool placeholderReady_ = false;
};

}  // namespace shadecheck
