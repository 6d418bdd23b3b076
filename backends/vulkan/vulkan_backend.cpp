#include "vulkan_backend.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <utility>

#include "scene_block.h"
#include "texture.h"
#include "vulkan_context.h"
#include "vulkan_pipeline.h"
#include "vulkan_resources.h"
#include "vulkan_target.h"

namespace shadecheck {
namespace {

constexpr const char* kLavapipeName = "vk-lavapipe";

std::string versionString(std::uint32_t v) {
    return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) +
           "." + std::to_string(VK_API_VERSION_PATCH(v));
}

std::string describeVersion(const VulkanContext& context) {
    const VkPhysicalDeviceProperties& p = context.properties();
    const VkPhysicalDeviceDriverProperties& d = context.driverProperties();
    std::string s;
    if (d.driverInfo[0] != '\0') s += std::string(d.driverName) + " " + d.driverInfo + ", ";
    s += "driver version " + versionString(p.driverVersion) + ", Vulkan " +
         versionString(p.apiVersion);
    const VkConformanceVersion& c = d.conformanceVersion;
    if (c.major != 0)
        s += ", conformance " + std::to_string(c.major) + "." + std::to_string(c.minor) + "." +
             std::to_string(c.subminor) + "." + std::to_string(c.patch);
    return s;
}

PrecisionProfile precisionOf(const VulkanContext& context) {
    const VkPhysicalDeviceLimits& limits = context.properties().limits;
    PrecisionProfile p;
    p.subpixelBits = static_cast<int>(limits.subPixelPrecisionBits);
    p.subtexelBits = static_cast<int>(limits.subTexelPrecisionBits);
    p.filteredValueBits = 8;
    p.colorBits = 8;
    p.relativeError = 1e-5;
    p.provokingVertex = context.provokingVertexLast() ? PrecisionProfile::ProvokingVertex::last
                                                      : PrecisionProfile::ProvokingVertex::first;
    p.reasons.subpixel = "VkPhysicalDeviceLimits::subPixelPrecisionBits";
    p.reasons.subtexel =
        "VkPhysicalDeviceLimits::subTexelPrecisionBits (\"the number of fraction bits "
        "retained\" by frac in the Unnormalized Texel Coordinate Operations)";
    p.reasons.filteredValue = filteredValueReason(p.filteredValueBits);
    p.reasons.color = "the R8G8B8A8_UNORM color attachment";
    p.reasons.relativeError = relativeErrorReason();
    p.reasons.provokingVertex =
        context.provokingVertexLast()
            ? "GL's last: VK_EXT_provoking_vertex with VK_PROVOKING_VERTEX_MODE_LAST_VERTEX_EXT"
            : "Vulkan's first: the device lacks VK_EXT_provoking_vertex's provokingVertexLast";
    return p;
}

VkSamplerAddressMode toVk(TextureWrap w) {
    switch (w) {
        case TextureWrap::repeat:
            return VK_SAMPLER_ADDRESS_MODE_REPEAT;
        case TextureWrap::clampToEdge:
            return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        case TextureWrap::mirroredRepeat:
            return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
    }
    return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

VkFilter toVk(TextureFilter f) {
    return f == TextureFilter::nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
}

// The texels as RGBA8, read from the rows glTexImage2D would get (paddedRows) so that the
// unpack alignment is honoured the same way; an RGB texel gets alpha 1 (GL 2.1 table 3.15),
// and the RGB texture function keeps the fragment's alpha (the shader's mode2.w).
std::vector<std::uint8_t> rgbaTexels(const Texture& tex) {
    const TexelImage& image = tex.image;
    const std::vector<std::uint8_t> rows = paddedRows(image, tex.unpackAlignment);
    const std::size_t stride = paddedRowBytes(image, tex.unpackAlignment);
    const int channels = image.channels();
    std::vector<std::uint8_t> out(static_cast<std::size_t>(image.width) * image.height * 4, 255);
    for (int j = 0; j < image.height; ++j)
        for (int i = 0; i < image.width; ++i)
            for (int ch = 0; ch < channels; ++ch)
                out[(static_cast<std::size_t>(j) * image.width + i) * 4 + ch] =
                    rows[static_cast<std::size_t>(j) * stride +
                         static_cast<std::size_t>(i) * channels + ch];
    return out;
}

struct TextureKey {
    TextureFilter minFilter, magFilter;
    TextureWrap wrapS, wrapT;
    auto operator<=>(const TextureKey&) const = default;
};

// A sampled texture of one case: its image, the staging buffer that filled it, its sampler.
struct CaseTexture {
    VulkanImage image;
    VulkanBuffer staging;
    VkSampler sampler = VK_NULL_HANDLE;
};

class VulkanBackend final : public Backend {
  public:
    explicit VulkanBackend(std::unique_ptr<VulkanContext> context) : context_(std::move(context)) {}
    ~VulkanBackend() override;
    VulkanBackend(const VulkanBackend&) = delete;
    VulkanBackend& operator=(const VulkanBackend&) = delete;

    std::optional<Error> start(const std::string& name);
    const BackendInfo& describe() const override { return info_; }
    std::optional<std::string> unsupportedReason(const Case&,
                                                 const std::string& path) const override {
        if (path != kGlslPath) return unknownPathReason(info_, path);
        return std::nullopt;
    }
    Result<Image> render(const Case& c, const SceneGeometry& geometry,
                         const std::string& path) override;
    Result<FloatReadback> renderFloat(const Case& c, const SceneGeometry& geometry,
                                      const std::string& path) override;

  private:
    Error fail(const std::string& message) const { return Error{info_.name + ": " + message}; }
    std::optional<std::string> invalid(const Case& c, const SceneGeometry& geometry) const;
    Result<VkSampler> sampler(const Texture& tex);
    Result<CaseTexture> uploadTexture(const Texture& tex, VkCommandBuffer cmd);
    Result<bool> drawCase(const Case& c, const SceneGeometry& geometry, const std::string& path,
                          VulkanTarget& target);
    Result<bool> draw(const Case& c, const SceneGeometry& geometry, VulkanTarget& target);

    std::unique_ptr<VulkanContext> context_;
    BackendInfo info_;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    std::map<TextureKey, VkSampler> samplers_;
    // The 1x1 texture bound where an object has none (every binding must be valid).
    VulkanImage dummy_;
    bool dummyReady_ = false;
    VulkanTarget unorm_;  // render's: RGBA8
    VulkanTarget float_;  // renderFloat's: RGBA32F and depth, started on its first use
    VulkanBuffer vertices_;
};

VulkanBackend::~VulkanBackend() {
    VkDevice device = context_->device();
    vkDeviceWaitIdle(device);
    for (auto& [key, s] : samplers_) vkDestroySampler(device, s, nullptr);
    unorm_.reset();
    float_.reset();
    if (fence_ != VK_NULL_HANDLE) vkDestroyFence(device, fence_, nullptr);
    if (pool_ != VK_NULL_HANDLE) vkDestroyCommandPool(device, pool_, nullptr);
    dummy_.reset();
    vertices_.reset();
}

std::optional<Error> VulkanBackend::start(const std::string& name) {
    const VkPhysicalDeviceProperties& p = context_->properties();
    info_.name = name;
    info_.api = "vulkan";
    info_.paths = {kGlslPath};
    info_.driver = name == kLavapipeName ? "lavapipe" : context_->driverProperties().driverName;
    if (info_.driver.empty()) info_.driver = p.deviceName;
    info_.renderer = p.deviceName;
    info_.version = describeVersion(*context_);
    info_.precision = precisionOf(*context_);

    if (auto error = unorm_.start(*context_, ColorTarget::unorm8)) return fail(error->message);

    VkDevice device = context_->device();
    VkCommandPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO;
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = context_->queueFamily();
    if (VkResult r = vkCreateCommandPool(device, &poolInfo, nullptr, &pool_); r != VK_SUCCESS)
        return fail("vkCreateCommandPool failed: " + vkResultName(r));
    VkCommandBufferAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    alloc.commandPool = pool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    if (VkResult r = vkAllocateCommandBuffers(device, &alloc, &cmd_); r != VK_SUCCESS)
        return fail("vkAllocateCommandBuffers failed: " + vkResultName(r));
    VkFenceCreateInfo fenceInfo{};
    fenceInfo.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    if (VkResult r = vkCreateFence(device, &fenceInfo, nullptr, &fence_); r != VK_SUCCESS)
        return fail("vkCreateFence failed: " + vkResultName(r));

    // Build the pipelines a case can use now, so that their cost is the start's.
    for (bool depthTest : {false, true})
        if (Result<VkPipeline> pipeline = unorm_.pipelines().get({depthTest}); !pipeline)
            return fail(pipeline.error().message);
    auto messages = context_->takeValidationMessages();
    if (!messages.empty()) return fail("while starting: " + messages.front());
    return std::nullopt;
}

std::optional<std::string> VulkanBackend::invalid(const Case& c,
                                                  const SceneGeometry& geometry) const {
    const VkPhysicalDeviceLimits& limits = context_->properties().limits;
    const auto maxW = std::min(limits.maxImageDimension2D, limits.maxViewportDimensions[0]);
    const auto maxH = std::min(limits.maxImageDimension2D, limits.maxViewportDimensions[1]);
    if (c.width < 1 || c.height < 1 || static_cast<std::uint32_t>(c.width) > maxW ||
        static_cast<std::uint32_t>(c.height) > maxH)
        return "image size " + std::to_string(c.width) + "x" + std::to_string(c.height) +
               " is outside 1x1 to " + std::to_string(maxW) + "x" + std::to_string(maxH);
    if (c.lights.size() > static_cast<std::size_t>(kMaxLights))
        return std::to_string(c.lights.size()) + " lights, more than the shaders' " +
               std::to_string(kMaxLights);
    if (geometry.vertices.size() > std::numeric_limits<std::uint32_t>::max())
        return "too many vertices for vkCmdDraw";
    for (std::size_t i = 0; i < geometry.draws.size(); ++i) {
        const Draw& d = geometry.draws[i];
        const std::string which = "draw " + std::to_string(i) + ": ";
        if (d.objectIndex >= c.objects.size())
            return which + "object " + std::to_string(d.objectIndex) + " does not exist";
        if (d.vertexCount % 3 != 0)
            return which + std::to_string(d.vertexCount) + " vertices, not whole triangles";
        if (d.firstVertex > geometry.vertices.size() ||
            d.vertexCount > geometry.vertices.size() - d.firstVertex)
            return which + "vertices past the end of the vertex list";
    }
    for (std::size_t i = 0; i < c.objects.size(); ++i)
        for (const auto* tex : {&c.objects[i].texture, &c.objects[i].normalMap}) {
            if (!*tex || (*tex)->image.texels.empty()) continue;
            const TexelImage& image = (*tex)->image;
            const std::string which = "object " + std::to_string(i) + ": texture ";
            if (image.width < 1 || image.height < 1 ||
                static_cast<std::uint32_t>(image.width) > limits.maxImageDimension2D ||
                static_cast<std::uint32_t>(image.height) > limits.maxImageDimension2D)
                return which + "size " + std::to_string(image.width) + "x" +
                       std::to_string(image.height) + " is outside 1x1 to maxImageDimension2D " +
                       std::to_string(limits.maxImageDimension2D);
            const std::size_t bytes = static_cast<std::size_t>(image.width) * image.height *
                                      static_cast<std::size_t>(image.channels());
            if (image.texels.size() != bytes)
                return which + "holds " + std::to_string(image.texels.size()) + " bytes, not the " +
                       std::to_string(bytes) + " of its size";
        }
    return std::nullopt;
}

// Samplers are few (filters x wraps): kept for the backend's life.
Result<VkSampler> VulkanBackend::sampler(const Texture& tex) {
    const TextureKey key{tex.minFilter, tex.magFilter, tex.wrapS, tex.wrapT};
    if (auto it = samplers_.find(key); it != samplers_.end()) return it->second;
    VkSamplerCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
    info.magFilter = toVk(tex.magFilter);
    info.minFilter = toVk(tex.minFilter);
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = toVk(tex.wrapS);
    info.addressModeV = toVk(tex.wrapT);
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    // One level, and GL's choice between the min and mag filter (lambda > c = 0 minifies).
    // Vulkan clamps lambda to [minLod, maxLod] BEFORE that choice, so maxLod 0 would always
    // magnify; maxLod 0.25 with MIPMAP_MODE_NEAREST keeps lambda's sign and still selects
    // level 0 (the Vulkan spec's note on emulating GL's non-mipmapped min filters).
    info.minLod = 0.0f;
    info.maxLod = 0.25f;
    info.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK;
    info.unnormalizedCoordinates = VK_FALSE;
    VkSampler s = VK_NULL_HANDLE;
    if (VkResult r = vkCreateSampler(context_->device(), &info, nullptr, &s); r != VK_SUCCESS)
        return Error{"vkCreateSampler failed: " + vkResultName(r)};
    samplers_.emplace(key, s);
    return s;
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                  VkAccessFlags srcAccess, VkAccessFlags dstAccess, VkPipelineStageFlags srcStage,
                  VkPipelineStageFlags dstStage) {
    VkImageMemoryBarrier b{};
    b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER;
    b.srcAccessMask = srcAccess;
    b.dstAccessMask = dstAccess;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

// Records the upload of `rgba` (width x height texels) into `image`, ending shader-readable.
void recordUpload(VkCommandBuffer cmd, const VulkanBuffer& staging, const VulkanImage& image) {
    imageBarrier(cmd, image.handle(), VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT,
                 VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {image.width(), image.height(), 1};
    vkCmdCopyBufferToImage(cmd, staging.handle(), image.handle(),
                           VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    imageBarrier(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT,
                 VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
                 VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
}

Result<CaseTexture> VulkanBackend::uploadTexture(const Texture& tex, VkCommandBuffer cmd) {
    CaseTexture out;
    const auto w = static_cast<std::uint32_t>(tex.image.width);
    const auto h = static_cast<std::uint32_t>(tex.image.height);
    const std::vector<std::uint8_t> texels = rgbaTexels(tex);
    Result<VulkanImage> image = VulkanImage::create(
        *context_, w, h, kColorFormat, VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
        VK_IMAGE_ASPECT_COLOR_BIT);
    if (!image) return image.error();
    Result<VulkanBuffer> staging =
        VulkanBuffer::create(*context_, texels.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    if (!staging) return staging.error();
    std::memcpy(staging->data(), texels.data(), texels.size());
    Result<VkSampler> s = sampler(tex);
    if (!s) return s.error();
    out.image = std::move(*image);
    out.staging = std::move(*staging);
    out.sampler = *s;
    recordUpload(cmd, out.staging, out.image);
    return out;
}

Result<bool> VulkanBackend::drawCase(const Case& c, const SceneGeometry& geometry,
                                     const std::string& path, VulkanTarget& target) {
    if (path != kGlslPath) return Error{unknownPathReason(info_, path)};
    if (auto reason = invalid(c, geometry)) return fail("case " + c.id + ": " + *reason);
    context_->takeValidationMessages();  // an earlier case's are reported with it
    Result<bool> drawn = draw(c, geometry, target);
    auto messages = context_->takeValidationMessages();
    if (!messages.empty())
        return fail("case " + c.id + ": " + std::to_string(messages.size()) +
                    " validation message(s), the first: " + messages.front());
    if (!drawn) return fail("case " + c.id + ": " + drawn.error().message);
    return true;
}

Result<Image> VulkanBackend::render(const Case& c, const SceneGeometry& geometry,
                                    const std::string& path) {
    Result<bool> drawn = drawCase(c, geometry, path, unorm_);
    if (!drawn) return drawn.error();
    // The negative-height viewport put GL's top row in framebuffer row 0, the Image's row 0.
    return unorm_.image();
}

Result<FloatReadback> VulkanBackend::renderFloat(const Case& c, const SceneGeometry& geometry,
                                                 const std::string& path) {
    if (!float_.started())
        if (auto error = float_.start(*context_, ColorTarget::float32)) return fail(error->message);
    Result<bool> drawn = drawCase(c, geometry, path, float_);
    if (!drawn) return drawn.error();
    return float_.floatImage();
}

Result<bool> VulkanBackend::draw(const Case& c, const SceneGeometry& geometry,
                                 VulkanTarget& target) {
    VkDevice device = context_->device();
    const auto width = static_cast<std::uint32_t>(c.width);
    const auto height = static_cast<std::uint32_t>(c.height);
    if (auto error = target.ensure(*context_, width, height)) return fail(error->message);
    VulkanPipelines& pipelines = target.pipelines();

    // The vertices, unchanged (geometry.h), in one buffer that grows as needed.
    const VkDeviceSize vertexBytes =
        std::max<VkDeviceSize>(sizeof(Vertex), geometry.vertices.size() * sizeof(Vertex));
    if (vertices_.size() < vertexBytes) {
        vertices_.reset();
        Result<VulkanBuffer> b =
            VulkanBuffer::create(*context_, vertexBytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
        if (!b) return b.error();
        vertices_ = std::move(*b);
    }
    if (!geometry.vertices.empty())
        std::memcpy(vertices_.data(), geometry.vertices.data(),
                    geometry.vertices.size() * sizeof(Vertex));

    // One uniform block per draw, each at an offset the device accepts.
    const VkDeviceSize align =
        std::max<VkDeviceSize>(1, context_->properties().limits.minUniformBufferOffsetAlignment);
    const VkDeviceSize blockSize = (sizeof(SceneBlock) + align - 1) / align * align;
    const std::size_t drawCount = geometry.draws.size();
    Result<VulkanBuffer> uniforms =
        VulkanBuffer::create(*context_, blockSize * std::max<std::size_t>(drawCount, 1),
                             VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
    if (!uniforms) return uniforms.error();

    VkDescriptorPool pool = VK_NULL_HANDLE;
    const auto sets = static_cast<std::uint32_t>(std::max<std::size_t>(drawCount, 1));
    const std::array<VkDescriptorPoolSize, 2> sizes{{
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, sets},
        {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 2 * sets},
    }};
    VkDescriptorPoolCreateInfo poolInfo{};
    poolInfo.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
    poolInfo.maxSets = sets;
    poolInfo.poolSizeCount = static_cast<std::uint32_t>(sizes.size());
    poolInfo.pPoolSizes = sizes.data();
    if (VkResult r = vkCreateDescriptorPool(device, &poolInfo, nullptr, &pool); r != VK_SUCCESS)
        return Error{"vkCreateDescriptorPool failed: " + vkResultName(r)};
    // Released however this function returns; the fence wait precedes it on success.
    struct PoolGuard {
        VkDevice device;
        VkDescriptorPool pool;
        ~PoolGuard() { vkDestroyDescriptorPool(device, pool, nullptr); }
    } poolGuard{device, pool};

    vkResetCommandBuffer(cmd_, 0);
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    if (VkResult r = vkBeginCommandBuffer(cmd_, &begin); r != VK_SUCCESS)
        return Error{"vkBeginCommandBuffer failed: " + vkResultName(r)};

    // The dummy texture, once, in the first command buffer.
    VulkanBuffer dummyStaging;
    if (!dummyReady_) {
        Result<VulkanImage> im =
            VulkanImage::create(*context_, 1, 1, kColorFormat,
                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                VK_IMAGE_ASPECT_COLOR_BIT);
        if (!im) return im.error();
        Result<VulkanBuffer> staging =
            VulkanBuffer::create(*context_, 4, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
        if (!staging) return staging.error();
        std::memset(staging->data(), 255, 4);
        dummy_ = std::move(*im);
        dummyStaging = std::move(*staging);
        recordUpload(cmd_, dummyStaging, dummy_);
        dummyReady_ = true;
    }
    Texture dummyTexture;
    dummyTexture.minFilter = dummyTexture.magFilter = TextureFilter::nearest;
    Result<VkSampler> dummySampler = sampler(dummyTexture);
    if (!dummySampler) return dummySampler.error();

    // Per draw: its block, its textures, its descriptor set.
    std::vector<CaseTexture> textures;
    textures.reserve(2 * drawCount);
    std::vector<VkDescriptorSet> descriptorSets(drawCount, VK_NULL_HANDLE);
    for (std::size_t i = 0; i < drawCount; ++i) {
        const Object& object = c.objects[geometry.draws[i].objectIndex];
        const SceneBlock block = sceneBlock(c, object);
        std::memcpy(static_cast<std::uint8_t*>(uniforms->data()) + i * blockSize, &block,
                    sizeof block);
        std::array<VkDescriptorImageInfo, 2> imageInfo{};
        const std::array<const std::optional<Texture>*, 2> sources{&object.texture,
                                                                   &object.normalMap};
        for (std::size_t k = 0; k < 2; ++k) {
            imageInfo[k] = {*dummySampler, dummy_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            const std::optional<Texture>& tex = *sources[k];
            if (!tex || tex->image.texels.empty()) continue;
            Result<CaseTexture> t = uploadTexture(*tex, cmd_);
            if (!t) return t.error();
            textures.push_back(std::move(*t));
            imageInfo[k] = {textures.back().sampler, textures.back().image.view(),
                            VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        }
        VkDescriptorSetLayout layout = pipelines.setLayout();
        VkDescriptorSetAllocateInfo alloc{};
        alloc.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO;
        alloc.descriptorPool = pool;
        alloc.descriptorSetCount = 1;
        alloc.pSetLayouts = &layout;
        if (VkResult r = vkAllocateDescriptorSets(device, &alloc, &descriptorSets[i]);
            r != VK_SUCCESS)
            return Error{"vkAllocateDescriptorSets failed: " + vkResultName(r)};
        VkDescriptorBufferInfo bufferInfo{uniforms->handle(), i * blockSize, sizeof(SceneBlock)};
        std::array<VkWriteDescriptorSet, 3> writes{};
        for (std::uint32_t b = 0; b < 3; ++b) {
            writes[b].sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
            writes[b].dstSet = descriptorSets[i];
            writes[b].dstBinding = b;
            writes[b].descriptorCount = 1;
        }
        writes[0].descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        writes[0].pBufferInfo = &bufferInfo;
        writes[1].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[1].pImageInfo = &imageInfo[0];
        writes[2].descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        writes[2].pImageInfo = &imageInfo[1];
        vkUpdateDescriptorSets(device, static_cast<std::uint32_t>(writes.size()), writes.data(), 0,
                               nullptr);
    }

    Result<VkPipeline> pipeline = pipelines.get(PipelineKey::of(c.render));
    if (!pipeline) return pipeline.error();

    // Clear to the background and depth 1 (glClearDepth's initial value).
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
    // GL's orientation: y up, so framebuffer row 0 is GL's top row (README.md).
    VkViewport viewport{0.0f,
                        static_cast<float>(height),
                        static_cast<float>(width),
                        -static_cast<float>(height),
                        0.0f,
                        1.0f};
    VkRect2D scissor{{0, 0}, {width, height}};
    vkCmdSetViewport(cmd_, 0, 1, &viewport);
    vkCmdSetScissor(cmd_, 0, 1, &scissor);
    vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, *pipeline);
    const VkBuffer vertexBuffer = vertices_.handle();
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cmd_, 0, 1, &vertexBuffer, &zero);
    for (std::size_t i = 0; i < drawCount; ++i) {
        const Draw& d = geometry.draws[i];
        if (d.vertexCount == 0) continue;
        vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines.layout(), 0, 1,
                                &descriptorSets[i], 0, nullptr);
        vkCmdDraw(cmd_, static_cast<std::uint32_t>(d.vertexCount), 1,
                  static_cast<std::uint32_t>(d.firstVertex), 0);
    }
    vkCmdEndRenderPass(cmd_);

    // Color (and the float target's depth) to the readback buffers, row 0 the top.
    target.recordReadback(cmd_);
    if (VkResult r = vkEndCommandBuffer(cmd_); r != VK_SUCCESS)
        return Error{"vkEndCommandBuffer failed: " + vkResultName(r)};

    VkSubmitInfo submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd_;
    vkResetFences(device, 1, &fence_);
    if (VkResult r = vkQueueSubmit(context_->queue(), 1, &submit, fence_); r != VK_SUCCESS)
        return Error{"vkQueueSubmit failed: " + vkResultName(r)};
    if (VkResult r = vkWaitForFences(device, 1, &fence_, VK_TRUE, UINT64_MAX); r != VK_SUCCESS) {
        vkDeviceWaitIdle(device);
        return Error{"vkWaitForFences failed: " + vkResultName(r)};
    }
    return true;
}

}  // namespace

Result<std::unique_ptr<Backend>> createVulkanBackend(const std::string& name) {
    VulkanContext::Selector selector;
    if (name == kLavapipeName)
        selector.deviceNameContains = "llvmpipe";
    else if (name.rfind("vk-", 0) == 0)
        selector.exactBackendName = name;
    else
        return Error{"\"" + name + "\" is not a Vulkan backend name (vk-...)"};
    Result<std::unique_ptr<VulkanContext>> context = VulkanContext::create(selector);
    if (!context) return Error{name + ": " + context.error().message};
    auto backend = std::make_unique<VulkanBackend>(std::move(*context));
    if (auto error = backend->start(name)) return *error;
    return std::unique_ptr<Backend>(std::move(backend));
}

namespace {

// The device names, one a line, from a child process: the caller stays free of any Vulkan
// driver (the harness forks its workers from it). In-process where fork fails.
std::vector<std::string> deviceNamesFromChild() {
    auto inProcess = [] {
        Result<std::vector<std::string>> names = enumerateVulkanDeviceNames();
        return names ? *names : std::vector<std::string>{};
    };
    int fds[2];
    if (pipe(fds) != 0) return inProcess();
    const pid_t pid = fork();
    if (pid < 0) {
        close(fds[0]);
        close(fds[1]);
        return inProcess();
    }
    if (pid == 0) {
        close(fds[0]);
        std::string text;
        for (const std::string& n : inProcess()) text += n + "\n";
        std::size_t done = 0;
        while (done < text.size()) {
            const ssize_t w = write(fds[1], text.data() + done, text.size() - done);
            if (w <= 0) break;
            done += static_cast<std::size_t>(w);
        }
        close(fds[1]);
        _exit(0);
    }
    close(fds[1]);
    std::string text;
    char buffer[512];
    for (;;) {
        const ssize_t r = read(fds[0], buffer, sizeof buffer);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break;
        text.append(buffer, static_cast<std::size_t>(r));
    }
    close(fds[0]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) continue;
    std::vector<std::string> names;
    std::size_t start = 0;
    for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
        names.push_back(text.substr(start, end - start));
    return names;
}

}  // namespace

std::vector<std::string> vulkanBackendNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> out;
        const std::vector<std::string> devices = deviceNamesFromChild();
        if (devices.empty()) return out;
        out.push_back(kLavapipeName);
        for (const std::string& d : devices) {
            if (d.find("llvmpipe") != std::string::npos) continue;
            const std::string n = vulkanBackendNameOf(d);
            if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
        }
        return out;
    }();
    return names;
}

}  // namespace shadecheck
