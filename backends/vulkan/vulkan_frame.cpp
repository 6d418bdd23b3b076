// One case's frame on the Vulkan device (vulkan_frame.h).
#include "vulkan_frame.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <utility>
#include <vector>

#include "scene_block.h"

namespace shadecheck {

// What one case's frame holds until its fence has signalled: the uniform blocks, the
// descriptor pool and its sets (one a draw), the textures and the placeholder's staging.
struct VulkanFrame::CaseResources {
    VkDevice device = VK_NULL_HANDLE;
    VulkanBuffer uniforms;
    VkDeviceSize blockSize = 0;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    std::vector<VkDescriptorSet> sets;
    std::vector<CaseTexture> textures;
    VulkanBuffer placeholderStaging;

    explicit CaseResources(VkDevice d) : device(d) {}
    ~CaseResources() {
        if (pool != VK_NULL_HANDLE) vkDestroyDescriptorPool(device, pool, nullptr);
    }
    CaseResources(const CaseResources&) = delete;
    CaseResources& operator=(const CaseResources&) = delete;
};

namespace {

// A pool for `sets` sets of one uniform block and two combined image samplers.
Result<VkDescriptorPool> createDescriptorPool(VkDevice device, std::uint32_t sets) {
    const std::array<VkDescriptorPoolSize, 2> sizes{{
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, sets},
        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * sets},
    }};
    VkDescriptorPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    poolInfo.maxSets = sets;
    poolInfo.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
    poolInfo.pPoolSizes = sizes.data();
    VkDescriptorPool pool = VK_NULL_HANDLE;
    if (VkResult r = vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool); r != VK_SUCCESS)
        return Error{"vkCreateDescriptorPool failed: " + vkResultName(r)};
    return pool;
}

// One draw's set: binding 0 its uniform block, 1 and 2 its color and normal textures.
Result<VkDescriptorSet> writeDrawSet(VkDevice device, VkDescriptorPool pool,
                                     VkDescriptorSetLayout layout,
                                     const VkDescriptorBufferInfo& block,
                                     const std::array<VkDescriptorImageInfo, 2>& images) {
    VkDescriptorSetAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &layout;
    VkDescriptorSet set = VK_NULL_HANDLE;
    if (VkResult r = vkAllocateDescriptorSets(device, &alloc, &set); r != VK_SUCCESS)
        return Error{"vkAllocateDescriptorSets failed: " + vkResultName(r)};
    std::array<VkWriteDescriptorSet, 3> writes{};
    for (std::uint32_t b = 0; b < 3; ++b) {
        writes[b].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
        writes[b].dstSet = set;
        writes[b].dstBinding = b;
        writes[b].descriptorCount = 1;
    }
    writes[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    writes[0].pBufferInfo = &block;
    writes[1].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    writes[1].pImageInfo = &images[0];
    writes[2].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    writes[2].pImageInfo = &images[1];
    vkUpdateDescriptorSets(device, static_cast<std::uint32_t>(writes.size()), writes.data(), 0,
                           nullptr);
    return set;
}

}  // namespace

VulkanFrame::~VulkanFrame() {
    VkDevice device = context_.device();
    if (fence_ != VK_NULL_HANDLE) vkDestroyFence(device, fence_, nullptr);
    if (pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device, pool_, nullptr);
}

Result<void> VulkanFrame::start() {
    VkDevice device = context_.device();
    VkCommandPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = context_.queueFamily();
    if (VkResult r = vkCreateCommandPool(device, &poolInfo, nullptr, &pool_); r != VK_SUCCESS)
        return Error{"vkCreateCommandPool failed: " + vkResultName(r)};
    VkCommandBufferAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    alloc.commandPool = pool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    if (VkResult r = vkAllocateCommandBuffers(device, &alloc, &cmd_); r != VK_SUCCESS)
        return Error{"vkAllocateCommandBuffers failed: " + vkResultName(r)};
    VkFenceCreateInfo fenceInfo{};
    fenceInfo.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    if (VkResult r = vkCreateFence(device, &fenceInfo, nullptr, &fence_); r != VK_SUCCESS)
        return Error{"vkCreateFence failed: " + vkResultName(r)};
    return {};
}

// The vertices, unchanged (geometry.h), in one buffer that grows as needed.
Result<void> VulkanFrame::uploadVertices(const SceneGeometry& geometry) {
    const VkDeviceSize vertexBytes =
        std::max<VkDeviceSize>(sizeof(Vertex), geometry.vertices.size() * sizeof(Vertex));
    if (vertices_.size() < vertexBytes) {
        vertices_.reset();
        Result<VulkanBuffer> b =
            VulkanBuffer::create(context_, vertexBytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        if (!b) return b.error();
        vertices_ = std::move(*b);
    }
    if (!geometry.vertices.empty())
        std::memcpy(vertices_.data(), geometry.vertices.data(),
                    geometry.vertices.size() * sizeof(Vertex));
    return {};
}

// Per draw: its block, at an offset the device accepts, its textures (uploads recorded into
// the command buffer, the placeholder where an object has none), its descriptor set.
Result<void> VulkanFrame::prepareDraws(const Case& c, const SceneGeometry& geometry,
                                       VkDescriptorSetLayout layout, VulkanTextures& textures,
                                       CaseResources& resources) {
    const VkDeviceSize align =
        std::max<VkDeviceSize>(1, context_.properties().limits.minUniformBufferOffsetAlignment);
    resources.blockSize = (sizeof(SceneBlock) + align - 1) / align * align;
    const std::size_t drawCount = geometry.draws.size();
    Result<VulkanBuffer> uniforms =
        VulkanBuffer::create(context_, resources.blockSize * std::max<std::size_t>(drawCount, 1),
                             VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    if (!uniforms) return uniforms.error();
    resources.uniforms = std::move(*uniforms);
    Result<VkDescriptorPool> pool = createDescriptorPool(
        resources.device, static_cast<std::uint32_t>(std::max<std::size_t>(drawCount, 1)));
    if (!pool) return pool.error();
    resources.pool = *pool;

    Result<VkDescriptorImageInfo> placeholder =
        textures.placeholder(cmd_, resources.placeholderStaging);
    if (!placeholder) return placeholder.error();
    resources.textures.reserve(2 * drawCount);
    for (std::size_t i = 0; i < drawCount; ++i) {
        const Object& object = c.objects[geometry.draws[i].objectIndex];
        const SceneBlock block = sceneBlock(c, object);
        std::memcpy(static_cast<std::uint8_t*>(resources.uniforms.data()) + i * resources.blockSize,
                    &block, sizeof block);
        std::array<VkDescriptorImageInfo, 2> images{*placeholder, *placeholder};
        const std::array<const std::optional<Texture>*, 2> sources{&object.texture,
                                                                   &object.normalMap};
        for (std::size_t k = 0; k < 2; ++k) {
            if (!*sources[k]) continue;
            Result<CaseTexture> t = textures.upload(**sources[k], cmd_);
            if (!t) return t.error();
            resources.textures.push_back(std::move(*t));
            images[k] = {resources.textures.back().sampler, resources.textures.back().image.view(),
                         VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        }
        const VkDescriptorBufferInfo blockInfo{resources.uniforms.handle(), i * resources.blockSize,
                                               sizeof(SceneBlock)};
        Result<VkDescriptorSet> set =
            writeDrawSet(resources.device, resources.pool, layout, blockInfo, images);
        if (!set) return set.error();
        resources.sets.push_back(*set);
    }
    return {};
}

// The render pass: cleared to the background and depth 1 (glClearDepth's initial value),
// GL's orientation (a negative-height viewport: framebuffer row 0 is GL's top row,
// README.md), each draw with its set; then the target's read-back, row 0 the top.
void VulkanFrame::recordPass(const Case& c, const SceneGeometry& geometry, VulkanTarget& target,
                             VkPipeline pipeline, const CaseResources& resources) {
    const auto width = static_cast<std::uint32_t>(c.width);
    const auto height = static_cast<std::uint32_t>(c.height);
    VulkanPipelines& pipelines = target.pipelines();
    std::array<VkClearValue, 2> clears{};
    clears[0].color = {{static_cast<float>(c.background.x), static_cast<float>(c.background.y),
                        static_cast<float>(c.background.z), static_cast<float>(c.background.w)}};
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo pass{};
    pass.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    pass.renderPass = pipelines.renderPass();
    pass.framebuffer = target.framebuffer();
    pass.renderArea = {{0, 0}, {width, height}};
    pass.clearValueCount = static_cast<std::uint32_t>(clears.size());
    pass.pClearValues = clears.data();
    vkCmdBeginRenderPass(cmd_, &pass, VK_SUBPASS_CONTENTS_INLINE);
    VkViewport viewport{0.0f,
                        static_cast<float>(height),
                        static_cast<float>(width),
                        -static_cast<float>(height),
                        0.0f,
                        1.0f};
    VkRect2D scissor{{0, 0}, {width, height}};
    vkCmdSetViewport(cmd_, 0, 1, &viewport);
    vkCmdSetScissor(cmd_, 0, 1, &scissor);
    vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    const VkBuffer vertexBuffer = vertices_.handle();
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd_, 0, 1, &vertexBuffer, &zero);
    for (std::size_t i = 0; i < geometry.draws.size(); ++i) {
        const Draw& d = geometry.draws[i];
        if (d.vertexCount == 0) continue;
        vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout(), 0, 1,
                                &resources.sets[i], 0, nullptr);
        vkCmdDraw(cmd_, static_cast<std::uint32_t>(d.vertexCount), 1,
                  static_cast<std::uint32_t>(d.firstVertex), 0);
    }
    vkCmdEndRenderPass(cmd_);
    target.recordReadback(cmd_);
}

Result<void> VulkanFrame::submit() {
    VkDevice device = context_.device();
    if (VkResult r = vkEndCommandBuffer(cmd_); r != VK_SUCCESS)
        return Error{"vkEndCommandBuffer failed: " + vkResultName(r)};
    VkSubmitInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    info.commandBufferCount = 1;
    info.pCommandBuffers = &cmd_;
    vkResetFences(device, 1, &fence_);
    if (VkResult r = vkQueueSubmit(context_.queue(), 1, &info, fence_); r != VK_SUCCESS)
        return Error{"vkQueueSubmit failed: " + vkResultName(r)};
    if (VkResult r = vkWaitForFences(device, 1, &fence_, VK_TRUE, UINT64_MAX); r != VK_SUCCESS) {
        vkDeviceWaitIdle(device);
        return Error{"vkWaitForFences failed: " + vkResultName(r)};
    }
    return {};
}

Result<void> VulkanFrame::draw(const Case& c, const SceneGeometry& geometry, VulkanTarget& target,
                               VulkanTextures& textures) {
    if (Result<void> sized = target.ensure(context_, static_cast<std::uint32_t>(c.width),
                                           static_cast<std::uint32_t>(c.height));
        !sized)
        return sized;
    if (Result<void> uploaded = uploadVertices(geometry); !uploaded) return uploaded;
    CaseResources resources(context_.device());  // released after the fence, or on an Error

    vkResetCommandBuffer(cmd_, 0);
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    if (VkResult r = vkBeginCommandBuffer(cmd_, &begin); r != VK_SUCCESS)
        return Error{"vkBeginCommandBuffer failed: " + vkResultName(r)};
    if (Result<void> prepared =
            prepareDraws(c, geometry, target.pipelines().setLayout(), textures, resources);
        !prepared)
        return prepared;
    Result<VkPipeline> pipeline = target.pipelines().get(PipelineKey::of(c.render));
    if (!pipeline) return pipeline.error();
    recordPass(c, geometry, target, *pipeline, resources);
    return submit();
}

}  // namespace shadecheck
