#include "pace/scenes/pacemark_scene.hpp"

namespace pace::pacemark {

namespace {

class scene_part final : public device_part {
public:
    explicit scene_part(std::unique_ptr<scene> s) : scene_(std::move(s)) {}
    pace::renderer& renderer() override { return scene_->renderer(); }
    void set_frame(std::uint64_t frame) override { scene_->set_frame(frame); }

private:
    std::unique_ptr<scene> scene_;
};

}  // namespace

result<std::unique_ptr<device_part>> make_device_part(backend& b, scene_config config, const device_share& share) {
    config.share = share;
    auto s = scene::create(b, config);
    if (!s) return s.err();
    return std::unique_ptr<device_part>(new scene_part(std::move(*s)));
}

}  // namespace pace::pacemark
