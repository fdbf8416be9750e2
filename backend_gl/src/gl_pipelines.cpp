// Programs (built in or the application's, through the program compiler: GL compiles its
// spliced GLSL in the driver), vertex array objects (one per vertex format) and pipelines
// (program + fixed state), all cached.
#include <algorithm>

#include "gl_device.hpp"
#include "pace/shaders/program_compiler.hpp"

namespace pace::gl {

namespace {

struct attrib_format {
    GLint size;
    GLenum type;
    GLboolean normalized;
};

attrib_format format_of(vertex_type t) {
    switch (t) {
        case vertex_type::float2: return {2, GL_FLOAT, GL_FALSE};
        case vertex_type::float3: return {3, GL_FLOAT, GL_FALSE};
        case vertex_type::float4: return {4, GL_FLOAT, GL_FALSE};
        case vertex_type::unorm8x4: return {4, GL_UNSIGNED_BYTE, GL_TRUE};
        case vertex_type::uint16x4: return {4, GL_UNSIGNED_SHORT, GL_FALSE};
        case vertex_type::uint1: return {1, GL_UNSIGNED_INT, GL_FALSE};
    }
    return {4, GL_FLOAT, GL_FALSE};
}

std::string shader_log(const gl_api& gl, GLuint obj, bool program) {
    GLint len = 0;
    program ? gl.GetProgramiv(obj, GL_INFO_LOG_LENGTH, &len) : gl.GetShaderiv(obj, GL_INFO_LOG_LENGTH, &len);
    std::string log(std::size_t(std::max(len, 1)), '\0');
    program ? gl.GetProgramInfoLog(obj, len, nullptr, log.data()) : gl.GetShaderInfoLog(obj, len, nullptr, log.data());
    while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
    return log;
}

}  // namespace

status gl_device::create_program(const program_desc& d) {
    if (auto made = pipes.compiled.add(d); !made) return made.err();
    bind_context();
    if (auto linked = program_for(d.name); !linked) {
        pipes.compiled.remove(d.name);
        return linked.err();
    }
    return {};
}

result<GLuint> gl_device::program_for(const std::string& program) {
    if (auto it = pipes.linked.find(program); it != pipes.linked.end()) return it->second;
    auto compiled = pipes.compiled.find(program);
    if (!compiled) return compiled.err();
    const compiled_program& cp = **compiled;
    struct stage {
        const std::string* text;
        GLenum kind;
        const char* ext;
    };
    std::vector<stage> stages;
    if (cp.is_compute())
        stages = {{&cp.compute_glsl, GL_COMPUTE_SHADER, ".comp"}};
    else
        stages = {{&cp.vertex_glsl, GL_VERTEX_SHADER, ".vert"}, {&cp.fragment_glsl, GL_FRAGMENT_SHADER, ".frag"}};
    std::vector<GLuint> shaders(stages.size(), 0);
    auto cleanup = [&] {
        for (GLuint s : shaders)
            if (s) api.DeleteShader(s);
    };
    for (std::size_t i = 0; i < stages.size(); ++i) {
        const std::string file = program + stages[i].ext;
        shaders[i] = api.CreateShader(stages[i].kind);
        const GLchar* text = stages[i].text->data();
        const GLint len = GLint(stages[i].text->size());
        api.ShaderSource(shaders[i], 1, &text, &len);
        api.CompileShader(shaders[i]);
        GLint ok = 0;
        api.GetShaderiv(shaders[i], GL_COMPILE_STATUS, &ok);
        if (!ok) {
            // Messages read "0:LINE(COL)": source string 0 is the file itself, 1 is pace.glsl.
            const std::string why = shader_log(api, shaders[i], false);
            cleanup();
            return make_error(log_code::parse_error, file + ": compile failed:\n" + why);
        }
    }
    const GLuint prog = api.CreateProgram();
    for (GLuint s : shaders) api.AttachShader(prog, s);
    api.LinkProgram(prog);
    for (GLuint s : shaders) api.DetachShader(prog, s);
    cleanup();
    GLint linked = 0;
    api.GetProgramiv(prog, GL_LINK_STATUS, &linked);
    if (!linked) {
        const std::string why = shader_log(api, prog, true);
        api.DeleteProgram(prog);
        return make_error(log_code::parse_error, program + (stages.size() == 1 ? ".comp" : ".vert + .frag") +
                                                     ": link failed:\n" + why);
    }
    label(GL_PROGRAM, prog, program);
    pipes.linked.emplace(program, prog);
    return prog;
}

GLuint gl_device::vao_for(const vertex_format& f, std::uint8_t instance_inputs) {
    std::vector<std::uint32_t> key{instance_inputs};
    for (const vertex_attribute& a : f.attributes)
        key.insert(key.end(), {std::uint32_t(a.semantic), std::uint32_t(a.type), a.offset, a.stream});
    if (auto it = pipes.vaos.find(key); it != pipes.vaos.end()) return it->second;
    GLuint vao = 0;
    api.CreateVertexArrays(1, &vao);
    // Integer attributes (joints, the clip word) keep their integers: the I format.
    auto attribute = [&](GLuint location, vertex_type type, std::uint32_t offset, GLuint binding) {
        const attrib_format af = format_of(type);
        api.EnableVertexArrayAttrib(vao, location);
        if (is_integer(type))
            api.VertexArrayAttribIFormat(vao, location, af.size, af.type, offset);
        else
            api.VertexArrayAttribFormat(vao, location, af.size, af.type, af.normalized, offset);
        api.VertexArrayAttribBinding(vao, location, binding);
    };
    for (const vertex_attribute& a : f.attributes) attribute(location_of(a.semantic), a.type, a.offset, a.stream);
    // The instance record's attributes the program reads (instance_record.hpp), one step per
    // instance. Base instance offsets them, so draws of one frame index one shared buffer.
    for (const instance_attribute& a : instance_attributes)
        if (a.input & instance_inputs) attribute(a.location, a.type, a.offset, instance_binding);
    api.VertexArrayBindingDivisor(vao, instance_binding, 1);
    label(GL_VERTEX_ARRAY, vao, "pace.vao." + std::to_string(pipes.vaos.size()));
    pipes.vaos.emplace(std::move(key), vao);
    return vao;
}

result<pipeline_handle> gl_device::create_pipeline(const pipeline_desc& d) {
    bind_context();
    if (d.program.empty()) return make_error(log_code::invalid_argument, "pipeline '" + d.name + "': no program");
    if (status s = check_vertex_format(d.format, d.name); !s) return s.err();
    const std::uint64_t key = pipeline_key(d);
    if (auto it = pipes.by_key.find(key); it != pipes.by_key.end()) return pipes.handles.insert(it->second);
    auto prog = program_for(d.program);
    if (!prog) return make_error(prog.err().code, "pipeline '" + d.name + "': " + prog.err().message);
    if ((*pipes.compiled.find(d.program))->is_compute())
        return make_error(log_code::invalid_argument, "pipeline '" + d.name + "': program '" + d.program +
                                                          "' is a compute program; make a compute pipeline of it");
    // Every input the vertex shader reads (reflected by the program compiler) must be provided.
    if (status s = check_vertex_inputs(**pipes.compiled.find(d.program), d.name, d.format, d.instance_inputs); !s) return s.err();
    gl_pipeline_object obj{*prog, vao_for(d.format, d.instance_inputs), d, d.format.strides};
    pipes.objects.push_back(std::move(obj));
    pipes.by_key.emplace(key, pipes.objects.size() - 1);
    return pipes.handles.insert(pipes.objects.size() - 1);
}

result<pipeline_handle> gl_device::create_compute_pipeline(const compute_pipeline_desc& d) {
    bind_context();
    const std::string where = "compute pipeline '" + d.name + "'";
    if (d.program.empty()) return make_error(log_code::invalid_argument, where + ": no program");
    auto prog = program_for(d.program);
    if (!prog) return make_error(prog.err().code, where + ": " + prog.err().message);
    if (!(*pipes.compiled.find(d.program))->is_compute())
        return make_error(log_code::invalid_argument, where + ": program '" + d.program + "' has no compute stage");
    gl_pipeline_object obj{*prog, 0, {.name = d.name, .program = d.program}, {}, true};
    pipes.objects.push_back(std::move(obj));
    return pipes.handles.insert(pipes.objects.size() - 1);
}

result<program_contract> gl_device::describe_program(const std::string& program) { return pipes.compiled.contract(program); }

result<vertex_format> gl_device::pipeline_vertex_format(pipeline_handle h) {
    const std::size_t* index = pipes.handles.get(h);
    if (!index)
        return make_error(pipes.handles.state(h) == handle_state::stale ? log_code::stale_handle : log_code::invalid_handle,
                          "pipeline_vertex_format: pipeline handle is not live");
    return pipes.objects[*index].desc.format;
}

status gl_device::destroy(pipeline_handle h) {
    // The cached program and vertex array stay for the next pipeline that wants them.
    if (!pipes.handles.erase(h))
        return make_error(pipes.handles.state(h) == handle_state::stale ? log_code::stale_handle : log_code::invalid_handle,
                          "destroy: pipeline handle is not live");
    return {};
}

}  // namespace pace::gl
