/// \file
/// Skeletons and their animation clips, as imported (gltf_import.hpp) or generated: the nodes
/// that place the joints, the joints' inverse bind matrices, and clips of keyframed channels.
/// 
/// A skinned vertex v (in the mesh's bind space) is posed as sum_i w_i * M_{j_i} * v, with the
/// joint matrix M_j = fit * global(node of j) * inverse_bind[j]: its node's transform in the pose,
/// composed up the hierarchy, after the inverse of where the joint stood when the mesh was bound,
/// and the import's normalisation (`fit`) last. The CPU evaluates poses only to bake them
/// (animation_bake.hpp) and for checks; drawing reads the baked palette.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "pace/base/math.hpp"
#include "pace/frame/mesh.hpp"

namespace pace {

/// A node's local transform: translation, rotation, scale, or a matrix (which no channel animates).
struct node_transform {
    glm::vec3 translation{0.0f};  ///< metres
    glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  ///< x y z w, glm's order
    glm::vec3 scale{1.0f};  ///< per axis
    std::optional<glm::mat4> matrix{};  ///< when set, the node's whole transform
    /// The node's local matrix: matrix, or translation * rotation * scale.
    glm::mat4 local() const;
};

/// What an animation channel drives: a node's transform, or four of the model's morph target
/// weights (animation_channel::first_target on).
enum class channel_path : std::uint8_t { translation, rotation, scale, weights };
/// How a channel's keys are blended.
enum class interpolation : std::uint8_t { linear, step, cubic_spline };

/// One animated property of one node. values: one per key (xyz in .xyz for translation and
/// scale, a quaternion x y z w for rotation), or three per key for cubic_spline (in-tangent,
/// value, out-tangent), as glTF stores them.
struct animation_channel {
    std::uint32_t node = 0;  ///< index into skeleton::nodes
    channel_path path = channel_path::translation;  ///< which of the node's transforms it drives
    pace::interpolation interpolation = pace::interpolation::linear;  ///< how values between keys are found
    std::vector<float> times{};  ///< seconds, increasing
    std::vector<glm::vec4> values{};  ///< one per key (three for cubic_spline)
    /// A weights channel's first morph target: values hold targets first_target.. +3 (past the
    /// model's last: zeros), as the weights at the key, not less the rest weights.
    std::uint32_t first_target = 0;
};

/// A named clip: its channels, each a joint's keys over time.
struct animation_clip {
    std::string name{};  ///< the clip's name, as the file names it
    float duration = 0.0f;  ///< the last key's time over all channels
    std::vector<animation_channel> channels{};  ///< each an animated property of one node
};

/// The joints of a skinned model as a node tree, with their rest poses and inverse binds.
struct skeleton {
    /// One node of the tree: its name, parent and rest transform.
    struct node {
        std::string name{};  ///< the node's name
        std::int32_t parent = -1;  ///< an earlier node, or -1: nodes are in parent-first order
        node_transform rest{};  ///< its transform in the rest pose
    };
    std::vector<node> nodes{};  ///< parents before children
    std::vector<std::uint32_t> joint_nodes{};  ///< joint j's node
    std::vector<glm::mat4> inverse_bind{};     ///< one per joint
    glm::mat4 fit{1.0f};                     ///< applied after every joint matrix (the import's normalisation)
    /// The morph targets' weights at rest, one per target of the mesh (mesh_data::morph_targets):
    /// the mesh's vertices already hold them, so a pose adds weight(t) - rest of each target.
    std::vector<float> morph_rest{};

    /// Joints of the skin.
    std::uint32_t joint_count() const { return static_cast<std::uint32_t>(joint_nodes.size()); }
    /// The joint of each node, or -1.
    std::vector<std::int32_t> joint_of_nodes() const;
};

/// A skinned mesh (its vertices carry joints and weights) with its skeleton and clips.
struct animated_model {
    mesh_data mesh{};  ///< the skinned vertices and their materials
    pace::skeleton skeleton{};  ///< the joints
    std::vector<animation_clip> clips{};  ///< the animations
    /// The index of the clip named `name`, if there is one.
    std::optional<std::uint32_t> find_clip(std::string_view name) const;
};

/// The joint matrices of `clip` at `time` (seconds, clamped to the clip; no clip: the rest pose).
std::vector<glm::mat4> joint_matrices(const skeleton& s, const animation_clip* clip, float time);
/// The morph targets' weights of `clip` at `time` less the rest weights (zeros at rest): what
/// a pose adds of each target's deltas to the mesh's vertices.
std::vector<float> morph_weights(const skeleton& s, const animation_clip* clip, float time);
/// The mesh's vertices posed by those matrices (linear blend skinning with its weights), after
/// its morph targets' deltas times `morphs` (morph_weights; empty: none).
std::vector<glm::vec3> skin_positions(const mesh_data& mesh, std::span<const glm::mat4> joints, std::span<const float> morphs = {});
/// Scales and moves the model so that its bind pose stands `height` tall, feet at y = 0, centred
/// on the vertical axis (positions, and the skeleton's fit so that poses follow).
void fit_height(animated_model& model, float height);

}  // namespace pace
