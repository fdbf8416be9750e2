// An application compiled with -Wall -Wextra -Werror that fills Pace's public descriptors with
// designated initialisers, naming one field each (the guide's style): every field it leaves out
// has a default, so GCC's -Wmissing-field-initializers finds nothing to say.
#include <cstdio>

#include <pace/pace.hpp>

int main() {
    const pace::backend_options backend{.width = 64};
    const pace::buffer_desc buffer{.name = "b"};
    const pace::texture_desc texture{.name = "t"};
    const pace::sampler_desc sampler{.filter = pace::texture_filter::nearest};
    const pace::program_desc program{.name = "p"};
    const pace::pipeline_desc pipeline{.name = "p"};
    const pace::compute_pipeline_desc compute{.name = "c"};
    const pace::parameter_block_desc parameters{.name = "pb"};
    const pace::render_target_desc target{.name = "rt"};
    const pace::mesh_data mesh{.name = "m"};
    const pace::mesh_desc mesh_desc{.name = "m"};
    const pace::submesh part{.first_index = 0};
    const pace::material_pass material_pass{.pipeline = {}};
    const pace::material_desc material{.name = "mat"};
    const pace::lod_level level{.mesh = {}};
    const pace::image_read_options read{.any_format = true};
    const pace::impostor_options impostor{.views = 8};
    const pace::lod_generate_options lods{.ratios = {0.5f}};
    const pace::bake_options bake{.rate = 30.0f};
    const pace::pass_factory_options factory{.width = 64};
    const pace::config::target_config config_target{.name = "scene"};
    const pace::config::pass_config config_pass{.type = pace::config::pass_type::world};
    std::printf("strict: %u %s %s %s %s %s %s %s %s %s %s %u %d %s %d %d %u %zu %.0f %u %s %d\n", backend.width,
                buffer.name.c_str(), texture.name.c_str(), sampler.filter == pace::texture_filter::nearest ? "nearest" : "?",
                program.name.c_str(), pipeline.name.c_str(), compute.name.c_str(), parameters.name.c_str(),
                target.name.c_str(), mesh.name.c_str(), mesh_desc.name.c_str(), part.first_index,
                int(material_pass.pipeline.valid()), material.name.c_str(), int(level.mesh.valid()), int(read.any_format),
                impostor.views, lods.ratios.size(), double(bake.rate), factory.width, config_target.name.c_str(),
                int(config_pass.type));
    return 0;
}
