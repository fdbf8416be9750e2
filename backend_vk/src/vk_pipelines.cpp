// Descriptor layouts (one for every program), shader modules from the embedded SPIR-V, and
// pipelines: one object per pipeline_desc, with a VkPipeline built on first use for each
// target format it draws into, through a VkPipelineCache.
#include <algorithm>

#include "pace/stream/indirect.hpp"
#include "pace/shaders/shader_sources.hpp"
#include "vk_device.hpp"

namespace pace::vk {

namespace {

VkFormat attribute_format(vertex_type t) {
    switch (t) {
        case vertex_type::float2: return VK_FORMAT_R32G32_SFLOAT;
        case vertex_type::float3: return VK_FORMAT_R32G32B32_SFLOAT;
        case vertex_type::float4: return VK_FORMAT_R32G32B32A32_SFLOAT;
        case vertex_type::unorm8x4: return VK_FORMAT_R8G8B8A8_UNORM;
        case vertex_type::uint16x4: return VK_FORMAT_R16G16B16A16_UINT;
        case vertex_type::uint1: return VK_FORMAT_R32_UINT;
    }
    return VK_FORMAT_R32G32B32A32_SFLOAT;
}

VkCompareOp compare(compare_op op) {
    switch (op) {
        case compare_op::never: return VK_COMPARE_OP_NEVER;
        case compare_op::less: return VK_COMPARE_OP_LESS;
        case compare_op::less_equal: return VK_COMPARE_OP_LESS_OR_EQUAL;
        case compare_op::equal: return VK_COMPARE_OP_EQUAL;
        case compare_op::greater: return VK_COMPARE_OP_GREATER;
        case compare_op::always: return VK_COMPARE_OP_ALWAYS;
    }
    return VK_COMPARE_OP_LESS;
}

}  // namespace

status vk_device::create_layouts() {
    // Every set is seen by every stage: compute programs read the pass, their parameters and
    // storage buffers as the graphics ones do.
    constexpr VkShaderStageFlags stages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT | VK_SHADER_STAGE_COMPUTE_BIT;
    const VkDescriptorSetLayoutBinding pass{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, stages, nullptr};
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = 1;
    info.pBindings = &pass;
    PACE_VK_TRY(vkCreateDescriptorSetLayout(ctx.device, &info, nullptr, &layouts.pass_layout));
    std::vector<VkDescriptorSetLayoutBinding> material{{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, stages, nullptr}};
    for (std::uint32_t i = 0; i < max_textures; ++i)
        material.push_back({1 + i, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, stages, nullptr});
    info.bindingCount = std::uint32_t(material.size());
    info.pBindings = material.data();
    PACE_VK_TRY(vkCreateDescriptorSetLayout(ctx.device, &info, nullptr, &layouts.material_layout));
    // Storage buffers are pushed with each bind_storage (no sets to allocate or keep alive); on
    // a device without push descriptors the set is declared and never bound.
    std::vector<VkDescriptorSetLayoutBinding> storage;
    for (std::uint32_t i = 0; i < max_storage_buffers; ++i)
        storage.push_back({i, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, stages, nullptr});
    info.flags = ctx.gpu_work ? VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR : 0;
    info.bindingCount = std::uint32_t(storage.size());
    info.pBindings = storage.data();
    PACE_VK_TRY(vkCreateDescriptorSetLayout(ctx.device, &info, nullptr, &layouts.storage_layout));
    const VkDescriptorSetLayout sets[3] = {layouts.pass_layout, layouts.material_layout, layouts.storage_layout};
    VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout.setLayoutCount = 3;
    layout.pSetLayouts = sets;
    PACE_VK_TRY(vkCreatePipelineLayout(ctx.device, &layout, nullptr, &layouts.pipeline_layout));
    const VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 4},
                                          {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 4096},
                                          {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4096 * max_textures}};
    VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    pool.maxSets = 4100;
    pool.poolSizeCount = 3;
    pool.pPoolSizes = sizes;
    if (VkResult r = vkCreateDescriptorPool(ctx.device, &pool, nullptr, &layouts.descriptor_pool); r != VK_SUCCESS)
        return make_error(log_code::device_creation_failed, "vk: descriptor pool: " + result_name(r));
    return {};
}

status vk_device::create_program(const program_desc& d) {
    if (auto made = pipes.programs.add(d); !made) return made.err();
    return {};
}

result<VkShaderModule> vk_device::module_for(const compiled_program& program, VkShaderStageFlagBits stage) {
    const bool vertex = stage == VK_SHADER_STAGE_VERTEX_BIT, compute = stage == VK_SHADER_STAGE_COMPUTE_BIT;
    const std::string file = program.name + (vertex ? ".vert" : compute ? ".comp" : ".frag");
    if (auto it = pipes.modules.find(file); it != pipes.modules.end()) return it->second;
    const std::vector<std::uint32_t>& words = vertex ? program.vertex_spirv : compute ? program.compute_spirv : program.fragment_spirv;
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = words.size() * 4;
    info.pCode = words.data();
    VkShaderModule module = VK_NULL_HANDLE;
    if (VkResult r = vkCreateShaderModule(ctx.device, &info, nullptr, &module); r != VK_SUCCESS)
        return make_error(log_code::parse_error, file + ": " + result_name(r));
    ctx.name_object(VK_OBJECT_TYPE_SHADER_MODULE, std::uint64_t(module), file);
    pipes.modules.emplace(file, module);
    return module;
}

result<pipeline_handle> vk_device::create_pipeline(const pipeline_desc& d) {
    if (d.program.empty()) return make_error(log_code::invalid_argument, "pipeline '" + d.name + "': no program");
    if (status s = check_vertex_format(d.format, d.name); !s) return s.err();
    auto program = pipes.programs.find(d.program);
    if (!program) return make_error(program.err().code, "pipeline '" + d.name + "': " + program.err().message);
    if ((*program)->is_compute())
        return make_error(log_code::invalid_argument, "pipeline '" + d.name + "': program '" + d.program +
                                                          "' is a compute program; make a compute pipeline of it");
    for (VkShaderStageFlagBits stage : {VK_SHADER_STAGE_VERTEX_BIT, VK_SHADER_STAGE_FRAGMENT_BIT})
        if (auto m = module_for(**program, stage); !m)
            return make_error(m.err().code, "pipeline '" + d.name + "': " + m.err().message);
    // Every input the vertex shader reads (reflected by the program compiler) must be provided.
    if (status s = check_vertex_inputs(**program, d.name, d.format, d.instance_inputs); !s) return s.err();
    const std::uint64_t key = pipeline_key(d);
    if (auto it = pipes.by_key.find(key); it == pipes.by_key.end()) {
        pipes.objects.push_back({d, key, {}});
        pipes.by_key.emplace(key, pipes.objects.size() - 1);
    }
    return pipes.handles.insert(pipes.by_key[key]);
}

result<pipeline_handle> vk_device::create_compute_pipeline(const compute_pipeline_desc& d) {
    const std::string where = "compute pipeline '" + d.name + "'";
    if (d.program.empty()) return make_error(log_code::invalid_argument, where + ": no program");
    auto program = pipes.programs.find(d.program);
    if (!program) return make_error(program.err().code, where + ": " + program.err().message);
    if (!(*program)->is_compute())
        return make_error(log_code::invalid_argument, where + ": program '" + d.program + "' has no compute stage");
    auto module = module_for(**program, VK_SHADER_STAGE_COMPUTE_BIT);
    if (!module) return make_error(module.err().code, where + ": " + module.err().message);
    VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
    info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_COMPUTE_BIT, *module,
                  "main", nullptr};
    info.layout = layouts.pipeline_layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    if (VkResult r = vkCreateComputePipelines(ctx.device, pipes.cache, 1, &info, nullptr, &pipeline); r != VK_SUCCESS)
        return make_error(log_code::device_creation_failed, where + ": " + result_name(r));
    ctx.name_object(VK_OBJECT_TYPE_PIPELINE, std::uint64_t(pipeline), d.name);
    vk_pipeline_object obj{{.name = d.name, .program = d.program}, 0, {}, pipeline};
    pipes.objects.push_back(std::move(obj));
    return pipes.handles.insert(pipes.objects.size() - 1);
}

result<program_contract> vk_device::describe_program(const std::string& program) { return pipes.programs.contract(program); }

result<vertex_format> vk_device::pipeline_vertex_format(pipeline_handle h) {
    const std::size_t* index = pipes.handles.get(h);
    if (!index)
        return make_error(pipes.handles.state(h) == handle_state::stale ? log_code::stale_handle : log_code::invalid_handle,
                          "pipeline_vertex_format: pipeline handle is not live");
    return pipes.objects[*index].desc.format;
}

status vk_device::destroy(pipeline_handle h) {
    // The cached object and its VkPipelines stay for the next pipeline with the same key.
    if (!pipes.handles.erase(h))
        return make_error(pipes.handles.state(h) == handle_state::stale ? log_code::stale_handle : log_code::invalid_handle,
                          "destroy: pipeline handle is not live");
    return {};
}

result<VkPipeline> vk_device::variant(vk_pipeline_object& p, const vk_attachments& k) {
    std::lock_guard lock(pipes.variants_mutex);
    if (auto it = p.variants.find(k); it != p.variants.end()) return it->second;
    const VkFormat color = k.color;
    const bool depth = k.depth != VK_FORMAT_UNDEFINED;
    const pipeline_desc& d = p.desc;
    VkPipelineShaderStageCreateInfo stages[2]{};
    auto program = pipes.programs.find(d.program);
    if (!program) return program.err();
    for (int i = 0; i < 2; ++i) {
        auto m = module_for(**program, i == 0 ? VK_SHADER_STAGE_VERTEX_BIT : VK_SHADER_STAGE_FRAGMENT_BIT);
        if (!m) return m.err();
        stages[i] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                     i == 0 ? VK_SHADER_STAGE_VERTEX_BIT : VK_SHADER_STAGE_FRAGMENT_BIT, *m, "main", nullptr};
    }
    std::vector<VkVertexInputBindingDescription> bindings;
    for (std::uint32_t s = 0; s < d.format.stream_count(); ++s)
        bindings.push_back({s, d.format.strides[s], VK_VERTEX_INPUT_RATE_VERTEX});
    bindings.push_back({instance_binding, std::uint32_t(instance_stride), VK_VERTEX_INPUT_RATE_INSTANCE});
    std::vector<VkVertexInputAttributeDescription> attributes;
    for (const vertex_attribute& a : d.format.attributes)
        attributes.push_back({location_of(a.semantic), a.stream, attribute_format(a.type), a.offset});
    for (const instance_attribute& a : instance_attributes)  // those of the record the program reads
        if (a.input & d.instance_inputs) attributes.push_back({a.location, instance_binding, attribute_format(a.type), a.offset});
    VkPipelineVertexInputStateCreateInfo input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    input.vertexBindingDescriptionCount = std::uint32_t(bindings.size());
    input.pVertexBindingDescriptions = bindings.data();
    input.vertexAttributeDescriptionCount = std::uint32_t(attributes.size());
    input.pVertexAttributeDescriptions = attributes.data();
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = d.primitive == primitive_type::lines ? VK_PRIMITIVE_TOPOLOGY_LINE_LIST : VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
    VkPipelineViewportStateCreateInfo viewport{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport.viewportCount = viewport.scissorCount = 1;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = VK_POLYGON_MODE_FILL;
    raster.cullMode = d.cull == cull_mode::none ? VK_CULL_MODE_NONE : d.cull == cull_mode::back ? VK_CULL_MODE_BACK_BIT
                                                                                                 : VK_CULL_MODE_FRONT_BIT;
    // GL's counter-clockwise front faces, seen in Vulkan's framebuffer coordinates (docs/design.md).
    raster.frontFace = VK_FRONT_FACE_CLOCKWISE;
    raster.lineWidth = 1.0f;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = k.samples;
    VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    ds.depthTestEnable = d.depth_test && depth;
    ds.depthWriteEnable = d.depth_write && depth;
    ds.depthCompareOp = compare(d.depth_compare);
    VkPipelineColorBlendAttachmentState blend{};
    blend.colorWriteMask = 0xf;
    if (d.blend != blend_mode::opaque) {
        blend.blendEnable = VK_TRUE;
        const bool alpha = d.blend == blend_mode::alpha;
        blend.srcColorBlendFactor = alpha ? VK_BLEND_FACTOR_SRC_ALPHA : VK_BLEND_FACTOR_ONE;
        blend.dstColorBlendFactor = alpha ? VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA : VK_BLEND_FACTOR_ONE;
        blend.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        blend.dstAlphaBlendFactor = alpha ? VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA : VK_BLEND_FACTOR_ONE;
        blend.colorBlendOp = blend.alphaBlendOp = VK_BLEND_OP_ADD;
    }
    VkPipelineColorBlendStateCreateInfo blending{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blending.attachmentCount = color == VK_FORMAT_UNDEFINED ? 0 : 1;  // depth-only targets have none
    blending.pAttachments = &blend;
    const VkDynamicState dynamic_states[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR};
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = 2;
    dynamic.pDynamicStates = dynamic_states;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = color == VK_FORMAT_UNDEFINED ? 0 : 1;
    rendering.pColorAttachmentFormats = &color;
    rendering.depthAttachmentFormat = k.depth;

    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &rendering};
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &input;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &ds;
    info.pColorBlendState = &blending;
    info.pDynamicState = &dynamic;
    info.layout = layouts.pipeline_layout;
    VkPipeline pipeline = VK_NULL_HANDLE;
    if (VkResult r = vkCreateGraphicsPipelines(ctx.device, pipes.cache, 1, &info, nullptr, &pipeline); r != VK_SUCCESS)
        return make_error(log_code::device_creation_failed, "pipeline '" + d.name + "': " + result_name(r));
    ctx.name_object(VK_OBJECT_TYPE_PIPELINE, std::uint64_t(pipeline), d.name);
    p.variants.emplace(k, pipeline);
    return pipeline;
}

}  // namespace pace::vk
