#include "vulkan_pipeline.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "fixed_frag_spv.h"
#include "fixed_vert_spv.h"
#include "geometry.h"

namespace shadecheck {
namespace {

Result<VkShaderModule> shaderModule(VkDevice device, const unsigned char* bytes, std::size_t size) {
    // SPIR-V is a stream of 32-bit words: copy the bytes into aligned storage.
    std::vector<std::uint32_t> words((size + 3) / 4, 0);
    std::memcpy(words.data(), bytes, size);
    VkShaderModuleCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO;
    info.codeSize = size;
    info.pCode = words.data();
    VkShaderModule module = VK_NULL_HANDLE;
    if (VkResult r = vkCreateShaderModule(device, &info, nullptr, &module); r != VK_SUCCESS)
        return Error{"vkCreateShaderModule failed: " + vkResultName(r)};
    return module;
}

bool depthAttachable(VkPhysicalDevice device, VkFormat format) {
    VkFormatProperties p{};
    vkGetPhysicalDeviceFormatProperties(device, format, &p);
    return (p.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) != 0;
}

// GL's depth function as Vulkan's compare op (the same eight, VkCompareOp).
VkCompareOp compareOp(DepthFunc f) {
    switch (f) {
        case DepthFunc::never:
            return VK_COMPARE_OP_NEVER;
        case DepthFunc::less:
            return VK_COMPARE_OP_LESS;
        case DepthFunc::equal:
            return VK_COMPARE_OP_EQUAL;
        case DepthFunc::lequal:
            return VK_COMPARE_OP_LESS_OR_EQUAL;
        case DepthFunc::greater:
            return VK_COMPARE_OP_GREATER;
        case DepthFunc::notequal:
            return VK_COMPARE_OP_NOT_EQUAL;
        case DepthFunc::gequal:
            return VK_COMPARE_OP_GREATER_OR_EQUAL;
        case DepthFunc::always:
            return VK_COMPARE_OP_ALWAYS;
    }
    return VK_COMPARE_OP_LESS;
}

}  // namespace

Result<std::unique_ptr<VulkanPipelines>> VulkanPipelines::create(const VulkanContext& context,
                                                                 ColorTarget target) {
    std::unique_ptr<VulkanPipelines> p(new VulkanPipelines(context, target));
    if (Result<void> started = p->start(); !started) return started.error();
    return p;
}

Result<void> VulkanPipelines::start() {
    VkDevice device = context_.device();
    // D32_SFLOAT, else D24 (at least one of them is a depth attachment, Vulkan 1.1 46.3).
    if (!depthAttachable(context_.physicalDevice(), depthFormat_))
        depthFormat_ = VK_FORMAT_X8_D24_UNORM_PACK32;
    if (!depthAttachable(context_.physicalDevice(), depthFormat_))
        return Error{"neither D32_SFLOAT nor X8_D24 is a depth attachment"};

    // One subpass: clear color and depth, keep color for the copy to the readback buffer.
    std::array<VkAttachmentDescription, 2> attachments{};
    attachments[0].format = colorFormat();
    attachments[0].samples = VK_SAMPLE_COUNT_1_BIT;
    attachments[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachments[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachments[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachments[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    attachments[0].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    attachments[1] = attachments[0];
    attachments[1].format = depthFormat_;
    attachments[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
    const bool keepDepth = target_ == ColorTarget::float32;
    if (keepDepth) {
        attachments[1].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        attachments[1].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    }
    VkAttachmentReference colorRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkAttachmentReference depthRef{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &colorRef;
    subpass.pDepthStencilAttachment = &depthRef;
    // The color writes happen before the transfer that reads them back.
    VkSubpassDependency after{};
    after.srcSubpass = 0;
    after.dstSubpass = VK_SUBPASS_EXTERNAL;
    after.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    after.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    after.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    after.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    if (keepDepth) {
        after.srcStageMask |= VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
        after.srcAccessMask |= VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    }
    VkRenderPassCreateInfo rp{};
    rp.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
    rp.attachmentCount = static_cast<std::uint32_t>(attachments.size());
    rp.pAttachments = attachments.data();
    rp.subpassCount = 1;
    rp.pSubpasses = &subpass;
    rp.dependencyCount = 1;
    rp.pDependencies = &after;
    if (VkResult r = vkCreateRenderPass(device, &rp, nullptr, &renderPass_); r != VK_SUCCESS)
        return Error{"vkCreateRenderPass failed: " + vkResultName(r)};

    // Binding 0: the uniform block; 1: the texture; 2: the normal map.
    std::array<VkDescriptorSetLayoutBinding, 3> bindings{};
    bindings[0] = {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                   VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
    bindings[1] = {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                   nullptr};
    bindings[2] = {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                   nullptr};
    VkDescriptorSetLayoutCreateInfo setInfo{};
    setInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO;
    setInfo.bindingCount = static_cast<std::uint32_t>(bindings.size());
    setInfo.pBindings = bindings.data();
    if (VkResult r = vkCreateDescriptorSetLayout(device, &setInfo, nullptr, &setLayout_);
        r != VK_SUCCESS)
        return Error{"vkCreateDescriptorSetLayout failed: " + vkResultName(r)};
    VkPipelineLayoutCreateInfo layoutInfo{};
    layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
    layoutInfo.setLayoutCount = 1;
    layoutInfo.pSetLayouts = &setLayout_;
    if (VkResult r = vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout_);
        r != VK_SUCCESS)
        return Error{"vkCreatePipelineLayout failed: " + vkResultName(r)};

    Result<VkShaderModule> vs = shaderModule(device, kFixed_vert_spv, sizeof kFixed_vert_spv);
    if (!vs) return vs.error();
    vertex_ = *vs;
    Result<VkShaderModule> fs = shaderModule(device, kFixed_frag_spv, sizeof kFixed_frag_spv);
    if (!fs) return fs.error();
    fragment_ = *fs;
    return {};
}

VulkanPipelines::~VulkanPipelines() {
    VkDevice device = context_.device();
    for (auto& [key, pipeline] : pipelines_) vkDestroyPipeline(device, pipeline, nullptr);
    if (vertex_ != VK_NULL_HANDLE) vkDestroyShaderModule(device, vertex_, nullptr);
    if (fragment_ != VK_NULL_HANDLE) vkDestroyShaderModule(device, fragment_, nullptr);
    if (layout_ != VK_NULL_HANDLE) vkDestroyPipelineLayout(device, layout_, nullptr);
    if (setLayout_ != VK_NULL_HANDLE) vkDestroyDescriptorSetLayout(device, setLayout_, nullptr);
    if (renderPass_ != VK_NULL_HANDLE) vkDestroyRenderPass(device, renderPass_, nullptr);
}

Result<VkPipeline> VulkanPipelines::get(const PipelineKey& key) {
    if (auto it = pipelines_.find(key); it != pipelines_.end()) return it->second;

    std::array<VkPipelineShaderStageCreateInfo, 2> stages{};
    stages[0].sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = vertex_;
    stages[0].pName = "main";
    stages[1] = stages[0];
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = fragment_;

    // The shared 48-byte vertex of geometry.h.
    VkVertexInputBindingDescription binding{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    const std::array<VkVertexInputAttributeDescription, 4> attributes{{
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
        {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, texcoord)},
        {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, color)},
    }};
    VkPipelineVertexInputStateCreateInfo input{};
    input.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
    input.vertexBindingDescriptionCount = 1;
    input.pVertexBindingDescriptions = &binding;
    input.vertexAttributeDescriptionCount = static_cast<std::uint32_t>(attributes.size());
    input.pVertexAttributeDescriptions = attributes.data();

    VkPipelineInputAssemblyStateCreateInfo assembly{};
    assembly.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
    assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;

    VkPipelineViewportStateCreateInfo viewport{};
    viewport.sType = VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO;
    viewport.viewportCount = 1;
    viewport.scissorCount = 1;

    // GL's provoking vertex (the last) where the device has VK_EXT_provoking_vertex.
    VkPipelineRasterizationProvokingVertexStateCreateInfoEXT provoking{};
    provoking.sType =
        VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_PROVOKING_VERTEX_STATE_CREATE_INFO_EXT;
    provoking.provokingVertexMode = VK_PROVOKING_VERTEX_MODE_LAST_VERTEX_EXT;
    VkPipelineRasterizationStateCreateInfo raster{};
    raster.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
    raster.pNext = context_.provokingVertexLast() ? &provoking : nullptr;
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = VK_CULL_MODE_NONE;
    // glFrontFace's winding in GL's window coordinates, y up: the negative-height viewport
    // mirrors y, so Vulkan's counter-clockwise is GL's (README.md).
    raster.frontFace =
        key.frontFace == FrontFace::ccw ? VK_FRONT_FACE_COUNTER_CLOCKWISE : VK_FRONT_FACE_CLOCKWISE;
    raster.lineWidth = 1.0f;

    VkPipelineMultisampleStateCreateInfo multisample{};
    multisample.sType = VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO;
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;

    VkPipelineDepthStencilStateCreateInfo depth{};
    depth.sType = VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO;
    depth.depthTestEnable = key.depthTest ? VK_TRUE : VK_FALSE;
    depth.depthWriteEnable = key.depthTest ? VK_TRUE : VK_FALSE;
    depth.depthCompareOp = compareOp(key.depthFunc);

    VkPipelineColorBlendAttachmentState blendAttachment{};
    blendAttachment.colorWriteMask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                     VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
    VkPipelineColorBlendStateCreateInfo blend{};
    blend.sType = VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO;
    blend.attachmentCount = 1;
    blend.pAttachments = &blendAttachment;

    const std::array<VkDynamicState, 2> dynamicStates{VK_DYNAMIC_STATE_VIEWPORT,
                                                      VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{};
    dynamic.sType = VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO;
    dynamic.dynamicStateCount = static_cast<std::uint32_t>(dynamicStates.size());
    dynamic.pDynamicStates = dynamicStates.data();

    VkGraphicsPipelineCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
    info.stageCount = static_cast<std::uint32_t>(stages.size());
    info.pStages = stages.data();
    info.pVertexInputState = &input;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = layout_;
    info.renderPass = renderPass_;
    info.subpass = 0;
    VkPipeline pipeline = VK_NULL_HANDLE;
    if (VkResult r = vkCreateGraphicsPipelines(context_.device(), VK_NULL_HANDLE, 1, &info, nullptr,
                                               &pipeline);
        r != VK_SUCCESS)
        return Error{"vkCreateGraphicsPipelines failed: " + vkResultName(r)};
    pipelines_.emplace(key, pipeline);
    return pipeline;
}

}  // namespace shadecheck
