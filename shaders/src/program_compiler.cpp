#include "pace/shaders/program_compiler.hpp"

#include <glslang/Include/Types.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>

#include <algorithm>
#include <map>
#include <mutex>
#include <sstream>
#include <string_view>

#include "pace/stream/indirect.hpp"
#include "pace/device/instance_record.hpp"
#include "pace/device/parameter_block.hpp"
#include "pace/device/pass_constants.hpp"
#include "pace/shaders/shader_sources.hpp"

namespace pace {

namespace {

constexpr const char* include_line = "#include \"pace.glsl\"";

// Replaces the source's `#include "pace.glsl"` line by Pace's declarations, with #line
// directives so messages keep the file's own line numbers (source string 0; pace.glsl is 1).
// No other include is followed: a program is its two sources.
result<std::string> splice(const std::string& text, const std::string& file) {
    std::istringstream in(text);
    std::string out, line;
    int number = 0;
    bool spliced = false;
    while (std::getline(in, line)) {
        ++number;
        const auto first = line.find_first_not_of(" \t");
        if (first != std::string::npos && line.compare(first, 8, "#include") == 0) {
            if (line.substr(first) != include_line || spliced)
                return make_error(log_code::parse_error, file + ":" + std::to_string(number) + ": only one `" + include_line +
                                                             "` may be included (got `" + line.substr(first) + "`)");
            const shader_source* common = find_shader("pace.glsl");
            if (!common) return make_error(log_code::file_not_found, file + ": pace.glsl is not embedded");
            out += common->text;
            out += "#line " + std::to_string(number + 1) + " 0\n";
            spliced = true;
            continue;
        }
        out += line;
        out += '\n';
    }
    return out;
}

// glslang's "ERROR: 0:12: 'x' : undeclared identifier" as "ERROR: wave.frag:12: 'x' :
// undeclared identifier" (string 1 is pace.glsl; string 0 glslang names itself when it can).
std::string name_lines(const std::string& log, const std::string& file) {
    std::string out;
    std::istringstream in(log);
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line.find("compilation terminated") != std::string::npos ||
            line.find("compilation errors.") != std::string::npos)
            continue;  // glslang's summary lines
        for (const std::string_view kind : {"ERROR: ", "WARNING: "}) {
            // kind, then the source string (0 or 1), ':', the line number, ':'.
            if (line.compare(0, kind.size(), kind) != 0 || line.size() < kind.size() + 4) continue;
            const std::size_t at = kind.size();
            const char string_index = line[at];
            const std::size_t number_end = line.find(':', at + 2);
            if ((string_index != '0' && string_index != '1') || line[at + 1] != ':' || number_end == std::string::npos) continue;
            const std::string number = line.substr(at + 2, number_end - at - 2);
            if (number.empty() || number.find_first_not_of("0123456789") != std::string::npos) continue;
            line = std::string(kind) + (string_index == '0' ? file : std::string("pace.glsl")) + ":" + number + ":" +
                   line.substr(number_end + 1);
        }
        out += (out.empty() ? "" : "\n") + line;
    }
    return out;
}

void initialise_glslang() {
    static std::once_flag once;
    std::call_once(once, [] { glslang::InitializeProcess(); });
}

struct stage_source {
    EShLanguage stage;
    std::string file;  // "wave.vert"
    std::string text;  // spliced
};

// A reflected variable's GLSL type: "vec4", "mat4", "uint", "sampler2D", "float[4]".
std::string glsl_type(const glslang::TType& t) {
    std::string out;
    if (t.getBasicType() == glslang::EbtSampler) {
        out = t.getSampler().getString();
    } else {
        const char* prefix = t.getBasicType() == glslang::EbtUint ? "u" : t.getBasicType() == glslang::EbtInt ? "i"
                           : t.getBasicType() == glslang::EbtBool ? "b" : "";
        if (t.isMatrix()) out = "mat" + std::to_string(t.getMatrixCols()) + (t.getMatrixCols() == t.getMatrixRows() ? "" : "x" + std::to_string(t.getMatrixRows()));
        else if (t.isVector()) out = std::string(prefix) + "vec" + std::to_string(t.getVectorSize());
        else out = t.getBasicTypeString();
    }
    if (t.isArray() && t.getArraySizes()) out += "[" + std::to_string(t.getOuterArraySize()) + "]";
    return out;
}

status check_interface(const program_desc& d, const std::string& where, program_interface& io, const glslang::TProgram& p) {
    // Uniform blocks: set 0 binding 0 is the pass, set 1 binding 0 the material's constants.
    // Storage blocks (reflected among them): set 2, bindings 0 to max_storage_buffers - 1.
    int material_block = -1;
    for (int i = 0; i < p.getNumUniformBlocks(); ++i) {
        const glslang::TObjectReflection& b = p.getUniformBlock(i);
        const glslang::TQualifier& q = b.getType()->getQualifier();
        const int set = q.hasSet() ? int(q.layoutSet) : 0;
        const int binding = b.getBinding();
        if (q.storage == glslang::EvqBuffer) {
            if (set != 2 || binding < 0 || binding >= int(max_storage_buffers))
                return make_error(log_code::invalid_argument,
                                  where + ": storage block '" + b.name + "' at set " + std::to_string(set) + ", binding " +
                                      std::to_string(binding) + "; Pace binds storage buffers at set 2, bindings 0 to " +
                                      std::to_string(max_storage_buffers - 1) + " (PACE_STORAGE)");
            io.storage_slots |= 1u << binding;
            if (!q.isReadOnly()) io.storage_writes |= 1u << binding;
        } else if (set == 0 && binding == 0) {
            if (std::uint32_t(b.size) != sizeof(pass_constants))
                return make_error(log_code::invalid_argument, where + ": its pass block '" + b.name + "' is " +
                                                                  std::to_string(b.size) + " bytes; Pace's pass constants are " +
                                                                  std::to_string(sizeof(pass_constants)) + " (pace.glsl)");
        } else if (set == 1 && binding == 0) {
            io.constants_size = std::uint32_t(b.size);
            material_block = i;
        } else {
            return make_error(log_code::invalid_argument,
                              where + ": block '" + b.name + "' at set " + std::to_string(set) + ", binding " +
                                  std::to_string(binding) +
                                  "; Pace binds the pass at set 0, binding 0 and the material's constants at set 1, binding 0");
        }
    }
    for (int i = 0; i < p.getNumUniformVariables(); ++i) {
        const glslang::TObjectReflection& u = p.getUniform(i);
        const glslang::TType* t = u.getType();
        if (t && material_block >= 0 && u.index == material_block) {
            io.constants.push_back({u.name, std::uint32_t(u.offset), glsl_type(*t)});
            continue;
        }
        if (!t || t->getBasicType() != glslang::EbtSampler) continue;
        const glslang::TQualifier& q = t->getQualifier();
        const int set = q.hasSet() ? int(q.layoutSet) : 0;
        const int binding = u.getBinding();
        if (set != 1 || binding < 1 || binding > int(parameter_block_desc::max_textures))
            return make_error(log_code::invalid_argument,
                              where + ": sampler '" + u.name + "' at set " + std::to_string(set) + ", binding " +
                                  std::to_string(binding) + "; Pace binds a parameter block's textures at set 1, bindings 1 to " +
                                  std::to_string(parameter_block_desc::max_textures));
        io.texture_slots = std::max(io.texture_slots, std::uint32_t(binding));
        io.samplers.push_back({u.name, std::uint32_t(binding - 1), glsl_type(*t)});
    }
    std::sort(io.constants.begin(), io.constants.end(), [](const auto& a, const auto& b) { return a.offset < b.offset; });
    std::sort(io.samplers.begin(), io.samplers.end(), [](const auto& a, const auto& b) { return a.slot < b.slot; });
    for (int i = 0; i < p.getNumPipeInputs(); ++i) {
        const glslang::TObjectReflection& in = p.getPipeInput(i);
        const glslang::TQualifier& q = in.getType()->getQualifier();
        if (!(in.stages & EShLangVertexMask) || !q.hasLocation()) continue;  // a fragment input, or gl_VertexIndex
        io.vertex_inputs.push_back({in.name, std::uint32_t(q.layoutLocation)});
    }
    if (d.constants_size && *d.constants_size != io.constants_size)
        return make_error(log_code::invalid_argument,
                          where + ": its shaders read a material block of " + std::to_string(io.constants_size) +
                              " bytes; its program_desc declares constants_size " + std::to_string(*d.constants_size));
    if (d.textures && io.texture_slots > *d.textures)
        return make_error(log_code::invalid_argument,
                          where + ": its shaders sample texture slot " + std::to_string(io.texture_slots - 1) +
                              "; its program_desc declares " + std::to_string(*d.textures) + " texture(s)");
    return {};
}

result<std::shared_ptr<const compiled_program>> compile_now(const program_desc& d) {
    const std::string where = "program '" + d.name + "'";
    if (d.name.empty()) return make_error(log_code::invalid_argument, "program: no name");
    const bool compute = !d.compute_source.empty();
    if (compute && (!d.vertex_source.empty() || !d.fragment_source.empty()))
        return make_error(log_code::invalid_argument, where + ": a compute program has its compute stage alone");
    auto out = std::make_shared<compiled_program>();
    out->name = d.name;
    std::vector<stage_source> stages;
    if (compute) {
        auto text = splice(d.compute_source, d.name + ".comp");
        if (!text) return text.err();
        out->compute_glsl = *text;
        stages.push_back({EShLangCompute, d.name + ".comp", *text});
    } else {
        auto vertex = splice(d.vertex_source, d.name + ".vert");
        if (!vertex) return vertex.err();
        auto fragment = splice(d.fragment_source, d.name + ".frag");
        if (!fragment) return fragment.err();
        out->vertex_glsl = *vertex;
        out->fragment_glsl = *fragment;
        stages = {{EShLangVertex, d.name + ".vert", *vertex}, {EShLangFragment, d.name + ".frag", *fragment}};
    }

    initialise_glslang();
    const auto messages = EShMessages(EShMsgSpvRules | EShMsgVulkanRules);
    std::vector<std::unique_ptr<glslang::TShader>> shaders;
    glslang::TProgram program;
    for (const stage_source& s : stages) {
        if (s.text.find_first_not_of(" \t\r\n") == std::string::npos)
            return make_error(log_code::parse_error, where + ": " + s.file + " is empty");
        auto shader = std::make_unique<glslang::TShader>(s.stage);
        const char* text = s.text.c_str();
        const char* name = s.file.c_str();
        const int length = int(s.text.size());
        shader->setStringsWithLengthsAndNames(&text, &length, &name, 1);
        shader->setEnvInput(glslang::EShSourceGlsl, s.stage, glslang::EShClientVulkan, 100);
        shader->setEnvClient(glslang::EShClientVulkan, glslang::EShTargetVulkan_1_3);
        shader->setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_6);
        if (!shader->parse(GetDefaultResources(), 100, false, messages))
            return make_error(log_code::parse_error, where + ": " + s.file + " does not compile:\n" +
                                                         name_lines(shader->getInfoLog(), s.file));
        program.addShader(shader.get());
        shaders.push_back(std::move(shader));
    }
    if (!program.link(messages))
        return make_error(log_code::parse_error, where + ": its stages do not link:\n" + name_lines(program.getInfoLog(), d.name));
    if (!program.buildReflection(EShReflectionDefault))
        return make_error(log_code::parse_error, where + ": glslang cannot reflect its interface");
    if (status s = check_interface(d, where, out->interface, program); !s) return s.err();
    glslang::SpvOptions options;
    options.disableOptimizer = true;  // as the build's glslangValidator compiles
    if (compute) {
        for (int i = 0; i < 3; ++i) out->interface.local_size[i] = std::uint32_t(program.getLocalSize(i));
        glslang::GlslangToSpv(*program.getIntermediate(EShLangCompute), out->compute_spirv, &options);
    } else {
        glslang::GlslangToSpv(*program.getIntermediate(EShLangVertex), out->vertex_spirv, &options);
        glslang::GlslangToSpv(*program.getIntermediate(EShLangFragment), out->fragment_spirv, &options);
    }
    return std::shared_ptr<const compiled_program>(std::move(out));
}

}  // namespace

result<std::shared_ptr<const compiled_program>> compile_program(const program_desc& d) {
    // One compile per distinct program in the process: tests and tools make many backends.
    static std::mutex mutex;
    static std::map<std::string, std::shared_ptr<const compiled_program>> cache;
    const std::string key = d.name + '\0' + d.vertex_source + '\0' + d.fragment_source + '\0' + d.compute_source + '\0' +
                            std::to_string(d.constants_size.value_or(~0u)) + '\0' + std::to_string(d.textures.value_or(~0u));
    std::lock_guard lock(mutex);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    auto made = compile_now(d);
    if (made) cache.emplace(key, *made);
    return made;
}

namespace {

// A built-in program's stages: NAME.vert and NAME.frag, except that a skinned program
// (skinned_NAME.vert) shades as NAME does, with NAME.frag, unless it has a fragment stage of its
// own; a compute program is NAME.comp.
struct built_in {
    const shader_source* vert = nullptr;
    const shader_source* frag = nullptr;
    const shader_source* comp = nullptr;
    bool found() const { return comp || (vert && frag); }
    program_desc desc(const std::string& name) const {
        if (comp) return {.name = name, .compute_source = std::string(comp->text)};
        return {.name = name, .vertex_source = std::string(vert->text), .fragment_source = std::string(frag->text)};
    }
};

built_in built_in_stages(const std::string& name) {
    built_in b{find_shader(name + ".vert"), find_shader(name + ".frag"), find_shader(name + ".comp")};
    constexpr std::string_view skinned = "skinned_";
    if (b.vert && !b.frag && name.starts_with(skinned)) b.frag = find_shader(name.substr(skinned.size()) + ".frag");
    return b;
}

}  // namespace

std::vector<std::string> built_in_programs() {
    std::vector<std::string> out;
    for (const shader_source& s : shader_sources())
        for (std::string_view ext : {".vert", ".comp"})
            if (s.name.ends_with(ext)) out.emplace_back(s.name.substr(0, s.name.size() - ext.size()));
    return out;
}

result<const compiled_program*> program_set::find(const std::string& name) {
    if (auto it = programs_.find(name); it != programs_.end()) return it->second.get();
    const built_in stages = built_in_stages(name);
    if (!stages.found()) {
        std::string have;
        for (const std::string& n : built_in_programs()) have += (have.empty() ? "" : ", ") + n;
        return make_error(log_code::file_not_found, "no program '" + name + "' (built in: " + have + ")");
    }
    auto made = compile_program(stages.desc(name));
    if (!made) return made.err();
    return programs_.emplace(name, *made).first->second.get();
}

result<program_contract> program_set::contract(const std::string& name) {
    auto p = find(name);
    if (!p) return p.err();
    const program_interface& io = (*p)->interface;
    return program_contract{io.constants_size, io.texture_slots, (*p)->is_compute()};
}

result<const compiled_program*> program_set::add(const program_desc& d) {
    if (programs_.count(d.name) || built_in_stages(d.name).found())
        return make_error(log_code::invalid_argument, "program '" + d.name + "': a program of that name exists");
    auto made = compile_program(d);
    if (!made) return made.err();
    return programs_.emplace(d.name, *made).first->second.get();
}

status check_vertex_inputs(const compiled_program& program, const std::string& pipeline, const vertex_format& format,
                           std::uint8_t instance_inputs) {
    for (const program_interface::input& in : program.interface.vertex_inputs) {
        bool provided = false;
        std::string missing;
        for (const instance_attribute& a : instance_attributes)
            if (a.location == in.location) {
                provided = (a.input & instance_inputs) != 0;
                missing = "which its instance_inputs leave out";
            }
        if (missing.empty()) {
            for (const vertex_attribute& a : format.attributes) provided |= location_of(a.semantic) == in.location;
            missing = "a location no vertex attribute or instance input has";
            for (vertex_semantic s : all_vertex_semantics)
                if (location_of(s) == in.location) missing = "a " + std::string(to_string(s)) + " its vertex format does not carry";
        }
        if (!provided)
            return make_error(log_code::invalid_argument, "pipeline '" + pipeline + "': program '" + program.name + "' reads " +
                                                              in.name + " (location " + std::to_string(in.location) + "), " +
                                                              missing);
    }
    return {};
}

}  // namespace pace
