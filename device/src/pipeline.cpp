#include "pace/device/pipeline.hpp"

#include "pace/base/hash.hpp"

namespace pace {

std::uint64_t pipeline_key(const pipeline_desc& d) {
    std::uint64_t h = fnv1a(std::as_bytes(std::span(d.program.data(), d.program.size())));
    for (const vertex_attribute& a : d.format.attributes) {
        h = fnv1a_value(a.semantic, h);
        h = fnv1a_value(a.type, h);
        h = fnv1a_value(a.offset, h);
        h = fnv1a_value(a.stream, h);
    }
    for (std::uint32_t s : d.format.strides) h = fnv1a_value(s, h);
    const std::uint8_t state[] = {std::uint8_t(d.primitive), std::uint8_t(d.cull), std::uint8_t(d.depth_test),
                                  std::uint8_t(d.depth_write), std::uint8_t(d.depth_compare),
                                  std::uint8_t(d.blend), std::uint8_t(d.color_format), std::uint8_t(d.has_depth),
                                  d.instance_inputs};
    return fnv1a(std::as_bytes(std::span(state)), h);
}

}  // namespace pace
