// The Vulkan backend: a device (vulkan_device.h), its textures (vulkan_textures.h), one frame
// a case (vulkan_frame.h) into the RGBA8 target for render or the RGBA32F one for renderFloat
// (vulkan_target.h), every case checked first (drawability.h).
#include "vulkan_backend.h"

#include <memory>
#include <string>
#include <utility>

#include "drawability.h"
#include "vulkan_context.h"
#include "vulkan_device.h"
#include "vulkan_frame.h"
#include "vulkan_target.h"
#include "vulkan_textures.h"

namespace shadecheck {
namespace {

class VulkanBackend final : public Backend {
  public:
    explicit VulkanBackend(std::unique_ptr<VulkanContext> context)
        : context_(std::move(context)), textures_(*context_), frame_(*context_) {}
    ~VulkanBackend() override;
    VulkanBackend(const VulkanBackend&) = delete;
    VulkanBackend& operator=(const VulkanBackend&) = delete;

    Result<void> start(const std::string& name);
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
    // The case checked and drawn into `target`, validation messages an Error of the case.
    Result<void> draw(const Case& c, const SceneGeometry& geometry, VulkanTarget& target);

    std::unique_ptr<VulkanContext> context_;  // declared first: released last
    BackendInfo info_;
    DrawLimits limits_;
    VulkanTextures textures_;
    VulkanFrame frame_;
    VulkanTarget unorm_;  // render's: RGBA8
    VulkanTarget float_;  // renderFloat's: RGBA32F and depth, started on its first use
};

// The members release their objects once the device is idle.
VulkanBackend::~VulkanBackend() {
    vkDeviceWaitIdle(context_->device());
    unorm_.reset();
    float_.reset();
}

Result<void> VulkanBackend::start(const std::string& name) {
    info_ = describeVulkanDevice(*context_, name);
    limits_ = vulkanDrawLimits(*context_);
    if (Result<void> started = unorm_.start(*context_, ColorTarget::unorm8); !started)
        return started;
    if (Result<void> started = frame_.start(); !started) return started;
    // Build the pipelines a case can use now, so that their cost is the start's.
    for (bool depthTest : {false, true})
        if (Result<VkPipeline> pipeline = unorm_.pipelines().get({depthTest}); !pipeline)
            return pipeline.error();
    auto messages = context_->takeValidationMessages();
    if (!messages.empty()) return Error{"while starting: " + messages.front()};
    return {};
}

Result<void> VulkanBackend::draw(const Case& c, const SceneGeometry& geometry,
                                 VulkanTarget& target) {
    if (Result<void> drawable = checkDrawable(c, geometry, limits_); !drawable) return drawable;
    context_->takeValidationMessages();  // an earlier case's are reported with it
    Result<void> drawn = frame_.draw(c, geometry, target, textures_);
    auto messages = context_->takeValidationMessages();
    if (!messages.empty())
        return Error{std::to_string(messages.size()) +
                     " validation message(s), the first: " + messages.front()};
    return drawn;
}

Result<Image> VulkanBackend::render(const Case& c, const SceneGeometry& geometry,
                                    const std::string& path) {
    if (path != kGlslPath) return Error{unknownPathReason(info_, path)};
    if (Result<void> drawn = draw(c, geometry, unorm_); !drawn)
        return Error{info_.name + ": case " + c.id + ": " + drawn.error().message};
    // The negative-height viewport put GL's top row in framebuffer row 0, the Image's row 0.
    return unorm_.image();
}

Result<FloatReadback> VulkanBackend::renderFloat(const Case& c, const SceneGeometry& geometry,
                                                 const std::string& path) {
    if (path != kGlslPath) return Error{unknownPathReason(info_, path)};
    Result<void> drawn =
        float_.started() ? Result<void>{} : float_.start(*context_, ColorTarget::float32);
    if (drawn) drawn = draw(c, geometry, float_);
    if (!drawn) return Error{info_.name + ": case " + c.id + ": " + drawn.error().message};
    return float_.floatImage();
}

}  // namespace

Result<std::unique_ptr<Backend>> createVulkanBackend(const std::string& name) {
    VulkanContext::Selector selector;
    if (name == kLavapipeBackendName)
        selector.deviceNameContains = "llvmpipe";
    else if (name.rfind("vk-", 0) == 0)
        selector.exactBackendName = name;
    else
        return Error{"\"" + name + "\" is not a Vulkan backend name (vk-...)"};
    Result<std::unique_ptr<VulkanContext>> context = VulkanContext::create(selector);
    if (!context) return Error{name + ": " + context.error().message};
    auto backend = std::make_unique<VulkanBackend>(std::move(*context));
    if (Result<void> started = backend->start(name); !started)
        return Error{name + ": " + started.error().message};
    return std::unique_ptr<Backend>(std::move(backend));
}

}  // namespace shadecheck
