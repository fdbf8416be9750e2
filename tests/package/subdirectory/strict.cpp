// An application compiled with -Wall -Wextra -Werror that fills Pace's public descriptors with
// designated initialisers, naming one field each (the guide's style): every field it leaves out
// has a default, so GCC's -Wmissing-field-initializers finds nothing to say.
#include <cstdio>

#include <pace/pace.hpp>

int main() {
    [[maybe_unused]] const pace::backend_options backend{.width = 64};
    [[maybe_unused]] const pace::buffer_desc buffer{.name = "b"};
    [[maybe_unused]] const pace::texture_desc texture{.name = "t"};
    [[maybe_unused]] const pace::sampler_desc sampler{.filter = pace::texture_filter::nearest};
    [[maybe_unused]] const pace::program_desc program{.name = "p"};
    [[maybe_unused]] const pace::pipeline_desc pipeline{.name = "p"};
    [[maybe_unused]] const pace::compute_pipeline_desc compute{.name = "c"};
    [[maybe_unused]] const pace::parameter_block_desc parameters{.name = "pb"};
    [[maybe_unused]] const pace::render_target_desc target{.name = "rt"};
    [[maybe_unused]] const pace::mesh_data mesh{.name = "m"};
    [[maybe_unused]] const pace::mesh_desc mesh_desc{.name = "m"};
    [[maybe_unused]] const pace::submesh part{.first_index = 0};
    [[maybe_unused]] const pace::material_pass material_pass{.pipeline = {}};
    [[maybe_unused]] const pace::material_desc material{.name = "mat"};
    [[maybe_unused]] const pace::lod_level level{.mesh = {}};
    [[maybe_unused]] const pace::image_read_options read{.any_format = true};
    [[maybe_unused]] const pace::impostor_options impostor{.views = 8};
    [[maybe_unused]] const pace::lod_generate_options lods{.ratios = {0.5f}};
    [[maybe_unused]] const pace::bake_options bake{.rate = 30.0f};
    [[maybe_unused]] const pace::pass_factory_options factory{.width = 64};
    [[maybe_unused]] const pace::config::target_config config_target{.name = "scene"};
    [[maybe_unused]] const pace::config::pass_config config_pass{.type = pace::config::pass_type::world};
    std::puts("strict: every descriptor filled one field at a time");
    return 0;
}
