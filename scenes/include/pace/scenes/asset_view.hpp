/// \file
/// A file drawn as it means (pace-conformance FILE): a model from .gltf, .glb or .obj, its
/// materials through the metallic-roughness programs (an OBJ's as rough dielectrics of their
/// diffuse colour), alone in the frame and seen from the front three-quarters, under the
/// default sun and hemisphere. A skinned model plays its first clip (or the one named); each
/// frame is the pose at a time given, so the same times give the same frames on every backend.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "pace/assets/skeleton.hpp"
#include "pace/base/image.hpp"
#include "pace/device/backend.hpp"

namespace pace {

/// What the view draws and at what size.
struct asset_view_options {
    std::uint32_t width = 640, height = 480;  ///< the frame, pixels
    std::string clip{};  ///< the clip a skinned model plays (empty: its first)
};

/// Reads a model from .gltf, .glb or .obj (bounded; errors name the file and the element).
result<animated_model> read_asset(const std::filesystem::path& file);

/// A model and the renderer that draws it on one backend.
class asset_view {
public:
    /// What draws `model` (read_asset's; `name` labels its objects and messages) on `b`.
    static result<std::unique_ptr<asset_view>> create(backend& b, animated_model model, const std::string& name,
                                                      const asset_view_options& o = {});
    ~asset_view();
    asset_view(const asset_view&) = delete;
    asset_view& operator=(const asset_view&) = delete;

    /// The frame of the pose at `seconds` into the clip (the bind pose's shape for a static model).
    result<image_rgba8> draw(float seconds);
    /// The clip's length in seconds (0: a static model, or a skinned one without clips).
    float clip_seconds() const;
    /// One line on what was read: vertices, triangles, materials, joints, the clip played.
    const std::string& summary() const;

private:
    struct state;
    explicit asset_view(std::unique_ptr<state> s);
    std::unique_ptr<state> s_;
};

}  // namespace pace
