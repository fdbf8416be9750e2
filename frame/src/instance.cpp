#include "pace/frame/instance.hpp"

#include <string>

#include "pace/frame/scene_database.hpp"

namespace pace {

bool instance::emit(const scene_database& scene, job_sink& out) const {
    const pace::mesh* m = scene.get(mesh_);
    if (!m) {
        log(log_level::error, scene.state(mesh_) == handle_state::stale ? log_code::stale_handle : log_code::invalid_handle,
            "instance: mesh handle " + std::to_string(mesh_.index) + ":" + std::to_string(mesh_.generation) +
                " is not live; nothing submitted");
        return false;
    }
    const material* override_mat = material_override_.valid() ? scene.get(material_override_) : nullptr;
    if (material_override_.valid() && !override_mat) {
        log(log_level::error, log_code::stale_handle, "instance: material override is not live; nothing submitted");
        return false;
    }
    const std::uint32_t t = out.add_transform(make_instance_record(transform_, tint_), transform_sphere(m->bounds, transform_));
    for (std::uint32_t i = 0; i < m->submeshes.size(); ++i) {
        const material_handle mh = override_mat ? material_override_ : m->submeshes[i].material;
        const material* mat = override_mat ? override_mat : scene.get(mh);
        if (!mat) continue;  // the database refuses meshes with dead materials; removed since
        render_job job;
        job.mesh = mesh_;
        job.material = mh;
        job.submesh = i;
        job.transform = t;
        job.material_key = mat->sort_id;
        job.translucent = mat->translucent;
        job.contexts = mat->contexts;
        out.add_job(job);
    }
    return true;
}

}  // namespace pace
