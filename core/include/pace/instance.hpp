// An instance: a mesh placed in the scene, optionally with its own material. One job per submesh.
#pragma once

#include "pace/renderable.hpp"

namespace pace {

class instance final : public renderable {
public:
    instance(mesh_handle mesh, const glm::mat4& transform, material_handle material_override = {})
        : mesh_(mesh), transform_(transform), material_override_(material_override) {}

    void emit(const scene_database& scene, job_sink& out) const override;

    mesh_handle mesh() const { return mesh_; }
    const glm::mat4& transform() const { return transform_; }
    void set_transform(const glm::mat4& t) { transform_ = t; }

private:
    mesh_handle mesh_;
    glm::mat4 transform_;
    material_handle material_override_;
};

}  // namespace pace
