/// \file
/// Renderables: anything that yields render jobs. Submitting one to a submission list asks it
/// to emit its transforms (each with a world bounding sphere for culling) and its jobs.
#pragma once

#include "pace/frame/bounding_sphere.hpp"
#include "pace/device/instance_record.hpp"
#include "pace/frame/render_job.hpp"

namespace pace {

class scene_database;

/// What a renderable writes into: transforms (each an instance record, the transform and tint the
/// GPU reads) and jobs. Jobs refer to the most recently added transform unless they name one;
/// submission_list implements it.
class job_sink {
public:
    virtual ~job_sink() = default;
    /// Adds one transform's record and world sphere; returns its index for jobs to name.
    virtual std::uint32_t add_transform(const instance_record& record, const bounding_sphere& world) = 0;
    /// Adds a job drawing one of the transforms added.
    virtual void add_job(const render_job& job) = 0;
};

/// What the application submits: anything that emits render jobs.
class renderable {
public:
    virtual ~renderable() = default;
    /// False when it emitted nothing because it refers to what the scene no longer holds (a
    /// removed mesh or material); the error is logged, naming the handle.
    virtual bool emit(const scene_database& scene, job_sink& out) const = 0;
};

}  // namespace pace
