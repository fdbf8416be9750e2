/// \file
/// An instance: a mesh placed in the scene, optionally with its own material. One job per submesh.
#pragma once

#include "pace/frame/renderable.hpp"

namespace pace {

/// A renderable of one mesh at one transform, with an optional tint and material.
class instance final : public renderable {
public:
    /// An instance of `mesh` at `transform`, drawn with `material_override` when given and tinted by `tint`.
    instance(mesh_handle mesh, const glm::mat4& transform, material_handle material_override = {},
             std::uint32_t tint = white_tint)
        : mesh_(mesh), transform_(transform), material_override_(material_override), tint_(tint) {}

    bool emit(const scene_database& scene, job_sink& out) const override;

    /// The mesh it draws.
    mesh_handle mesh() const { return mesh_; }
    /// Its model matrix.
    const glm::mat4& transform() const { return transform_; }
    /// Moves it.
    void set_transform(const glm::mat4& t) { transform_ = t; }
    /// RGBA8 (pack_tint), multiplying its materials' colour; white by default.
    void set_tint(std::uint32_t tint) { tint_ = tint; }

private:
    mesh_handle mesh_;
    glm::mat4 transform_;
    material_handle material_override_;
    std::uint32_t tint_ = white_tint;
};

}  // namespace pace
