// Application programs (backend::create_program): GLSL 450 compiled at run time, drawn like
// the built-in ones, with compile errors naming the file and line, and what the shaders read
// checked against the program's description, its pipelines and the blocks drawn with it.
#include "backend_fixture.hpp"

namespace pace::test {
namespace {

const char* vertex = R"(#version 450
#include "pace.glsl"
layout(location = PACE_POSITION) in vec3 position;
PACE_INSTANCE_TRANSFORM_INPUTS
void main() { gl_Position = pass.view_projection * vec4(PACE_INSTANCE_POINT(vec4(position, 1.0)), 1.0); }
)";

// Its own parameters: a colour and a per-channel gain.
const char* fragment = R"(#version 450
#include "pace.glsl"
PACE_UBO(1, 0, 1) uniform material_block {
    vec4 color;
    vec4 gain;
} material;
layout(location = 0) out vec4 frag_color;
void main() { frag_color = material.color * material.gain; }
)";

program_desc gain_program() {
    return {.name = "app.gain", .vertex_source = vertex, .fragment_source = fragment, .constants_size = 32, .textures = 0};
}

// Positions of the kit's quad vertices (which carry a uv after them).
pipeline_desc pipeline_of(const std::string& program) {
    vertex_format f;
    f.attributes.push_back({vertex_semantic::position, vertex_type::float3, 0, 0});
    f.strides[0] = sizeof(quad_vertex);
    return {.name = "app.pipeline", .program = program, .format = f, .instance_inputs = instance_input::transform,
            .cull = cull_mode::none};
}

TEST_P(backend_test, an_application_program_draws_with_its_own_parameters) {
    ASSERT_TRUE(b->create_program(gain_program()).ok());
    const pipeline_handle p = kit->pipeline(pipeline_of("app.gain"));
    const glm::vec4 constants[2] = {{1.0f, 0.5f, 1.0f, 1.0f}, {0.5f, 1.0f, 0.0f, 1.0f}};
    const parameter_block_handle params = kit->constants(std::as_bytes(std::span(constants)));
    command_stream s;
    begin(s, {}, {0, 0, 0, 1});
    draw(s, p, params, quad(-0.5f, -0.5f, 0.5f, 0.5f));
    s.end_pass({});
    const image_rgba8 img = run(s);
    EXPECT_EQ(img.at(32, 32), (rgba8{128, 128, 0, 255}));
    EXPECT_EQ(img.at(2, 2), (rgba8{0, 0, 0, 255}));
}

TEST_P(backend_test, a_compile_error_names_the_program_its_file_and_line) {
    expect_errors = true;
    program_desc d = gain_program();
    d.name = "app.broken";
    d.fragment_source = "#version 450\n#include \"pace.glsl\"\nlayout(location = 0) out vec4 frag_color;\n\n"
                        "void main() { frag_color = undeclared_colour; }\n";
    const status s = b->create_program(d);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.err().message.find("program 'app.broken'"), std::string::npos) << s.err().message;
    EXPECT_NE(s.err().message.find("app.broken.frag:5:"), std::string::npos) << s.err().message;
    EXPECT_NE(s.err().message.find("undeclared_colour"), std::string::npos) << s.err().message;
    EXPECT_FALSE(b->create_pipeline(pipeline_of("app.broken")).ok()) << "a program that failed is not there to name";
}

TEST_P(backend_test, a_description_the_shaders_disagree_with_is_refused_naming_both) {
    expect_errors = true;
    program_desc d = gain_program();
    d.constants_size = 16;
    const status s = b->create_program(d);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.err().message.find("32 bytes"), std::string::npos) << s.err().message;
    EXPECT_NE(s.err().message.find("constants_size 16"), std::string::npos) << s.err().message;

    d = gain_program();
    d.name = "app.sampler";
    d.fragment_source = "#version 450\n#include \"pace.glsl\"\nPACE_TEXTURE(1, 3, 2) uniform sampler2D picture;\n"
                        "layout(location = 0) out vec4 frag_color;\nvoid main() { frag_color = texture(picture, vec2(0.5)); }\n";
    d.constants_size = 0;
    d.textures = 1;
    const status t = b->create_program(d);
    ASSERT_FALSE(t.ok());
    EXPECT_NE(t.err().message.find("texture slot 2"), std::string::npos) << t.err().message;

    const status taken = b->create_program({.name = "flat_color", .vertex_source = vertex, .fragment_source = fragment});
    ASSERT_FALSE(taken.ok());
    EXPECT_NE(taken.err().message.find("exists"), std::string::npos) << taken.err().message;
}

TEST_P(backend_test, a_pipeline_whose_format_lacks_an_input_the_program_reads_is_refused) {
    expect_errors = true;
    program_desc d = gain_program();
    d.name = "app.normals";
    d.vertex_source = R"(#version 450
#include "pace.glsl"
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_NORMAL) in vec3 normal;
PACE_INSTANCE_TRANSFORM_INPUTS
void main() { gl_Position = pass.view_projection * vec4(PACE_INSTANCE_POINT(vec4(position + 0.0 * normal, 1.0)), 1.0); }
)";
    ASSERT_TRUE(b->create_program(d).ok());
    auto p = b->create_pipeline(pipeline_of("app.normals"));  // positions only
    ASSERT_FALSE(p.ok());
    EXPECT_NE(p.err().message.find("'app.pipeline'"), std::string::npos) << p.err().message;
    EXPECT_NE(p.err().message.find("normal (location 1)"), std::string::npos) << p.err().message;
    EXPECT_NE(p.err().message.find("vertex format does not carry"), std::string::npos) << p.err().message;
}

TEST_P(backend_test, a_parameter_block_smaller_than_the_program_reads_is_refused_at_the_draw) {
    expect_errors = true;
    ASSERT_TRUE(b->create_program(gain_program()).ok());
    const pipeline_handle p = kit->pipeline(pipeline_of("app.gain"));
    command_stream s;
    begin(s, {}, {0, 0, 0, 1});
    draw(s, p, color({1, 1, 1, 1}), quad(-0.5f, -0.5f, 0.5f, 0.5f));  // 16 bytes of the 32 it reads
    s.end_pass({});
    const status st = b->execute(s);
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.err().code, log_code::validate_parameters_mismatch);
    EXPECT_NE(st.err().message.find("reads 32 bytes"), std::string::npos) << st.err().message;
    EXPECT_NE(st.err().message.find("has 16"), std::string::npos) << st.err().message;
}

// The built-in programs are checked as the application's are: what each reads comes from its
// compile (docs/programs.md lists it), so a block short of it or a texture missing is an error
// at the draw, naming the program and both sides.
TEST_P(backend_test, a_built_in_program_says_what_it_reads_and_every_draw_is_checked_against_it) {
    auto skinned = b->describe_program("skinned_lambert");
    ASSERT_TRUE(skinned.ok()) << skinned.err().message;
    EXPECT_EQ(skinned->constants_size, 32u);  // colour, light direction (w: ambient)
    EXPECT_EQ(skinned->texture_slots, 1u);    // the bone palette
    EXPECT_FALSE(skinned->compute);
    auto cull = b->describe_program("gpu_cull");
    ASSERT_TRUE(cull.ok()) << cull.err().message;
    EXPECT_TRUE(cull->compute);
    auto unknown = b->describe_program("no_such_program");
    ASSERT_FALSE(unknown.ok());
    EXPECT_NE(unknown.err().message.find("built in: flat_color"), std::string::npos) << unknown.err().message;

    expect_errors = true;
    const pipeline_handle textured = pipeline("textured", true);
    command_stream s;
    begin(s, {}, {0, 0, 0, 1});
    draw(s, textured, color({1, 1, 1, 1}), quad(-0.5f, -0.5f, 0.5f, 0.5f));  // its 16 bytes, not its texture
    s.end_pass({});
    const status st = b->execute(s);
    ASSERT_FALSE(st.ok());
    EXPECT_EQ(st.err().code, log_code::validate_parameters_mismatch);
    EXPECT_NE(st.err().message.find("(program 'textured') reads 1 texture(s)"), std::string::npos) << st.err().message;
    EXPECT_NE(st.err().message.find("has 0"), std::string::npos) << st.err().message;

    const pipeline_handle flat = pipeline("flat_color", false);
    command_stream bare;
    begin(bare, {}, {0, 0, 0, 1});
    bare.bind_pipeline({.pipeline = flat});  // everything a draw binds but a block
    bare.bind_vertex_buffer({.stream = 0, .buffer = quad(-0.5f, -0.5f, 0.5f, 0.5f)});
    bare.bind_index_buffer({.buffer = kit->quad_indices(), .format = std::uint32_t(index_type::u32)});
    bare.bind_instances({.buffer = kit->identity_instance()});
    bare.draw_indexed({.index_count = 6, .instance_count = 1});
    bare.end_pass({});
    const status none = b->execute(bare);
    ASSERT_FALSE(none.ok());
    EXPECT_NE(none.err().message.find("(program 'flat_color') reads 16 bytes of material constants and 0 texture(s); "
                                      "no parameter block is bound"),
              std::string::npos)
        << none.err().message;
}

}  // namespace
}  // namespace pace::test
