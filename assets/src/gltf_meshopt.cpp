#include "gltf_meshopt.hpp"

#include <cstdio>
#include <cstring>

#include <meshoptimizer.h>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

namespace pace {

namespace {

constexpr const char* extension = "EXT_meshopt_compression";

void put_le32(std::vector<unsigned char>& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(v >> (8 * i)));
}

std::uint32_t le32(const std::byte* p) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
}

// A value of the extension's object: a whole number within `limit`, or `fallback` when absent.
result<std::uint64_t> whole(const tinygltf::Value& ext, const char* key, std::uint64_t limit, const std::string& where,
                            std::optional<std::uint64_t> fallback = std::nullopt) {
    if (!ext.Has(key)) {
        if (fallback) return *fallback;
        return make_error(log_code::parse_error, where + ": no " + key);
    }
    const tinygltf::Value& v = ext.Get(key);
    if (!v.IsNumber() && !v.IsInt()) return make_error(log_code::parse_error, where + ": " + key + " is not a number");
    const double d = v.GetNumberAsDouble();
    if (!(d >= 0) || d > double(limit) || d != double(std::uint64_t(d))) {
        char text[32];
        std::snprintf(text, sizeof text, "%.17g", d);
        return make_error(log_code::parse_error, where + ": " + key + " " + text + " is not a whole number from 0 to " +
                                                     std::to_string(limit));
    }
    return std::uint64_t(d);
}

}  // namespace

result<std::optional<std::vector<unsigned char>>> meshopt_prepare(std::span<const std::byte> file, bool binary, std::string_view json,
                                                                 memory_account& budget, const std::string& name) {
    if (json.find(extension) == std::string_view::npos) return std::optional<std::vector<unsigned char>>{};
    nlohmann::json j = nlohmann::json::parse(json, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("buffers") || !j["buffers"].is_array())
        return std::optional<std::vector<unsigned char>>{};  // tinygltf reports what is wrong with it
    bool changed = false;
    for (nlohmann::json& b : j["buffers"]) {
        if (!b.is_object() || b.contains("uri")) continue;  // a fallback with data is read as it is
        const auto ext = b.find("extensions");
        if (ext == b.end() || !ext->is_object() || !ext->contains(extension)) continue;
        const nlohmann::json& e = (*ext)[extension];
        if (!e.is_object() || !e.value("fallback", false)) continue;
        // Four zero bytes of a data URI (tinygltf decodes no empty one): nothing of the file's BIN
        // chunk stands for it, and the views that name it are decoded into buffers of their own.
        b["uri"] = "data:application/octet-stream;base64,AAAAAA==";
        b["byteLength"] = 4;
        changed = true;
    }
    if (!changed) return std::optional<std::vector<unsigned char>>{};
    std::string text = j.dump();
    std::vector<unsigned char> out;
    if (!binary) {
        if (status s = budget.charge(text.size(), "its JSON rewritten (EXT_meshopt_compression fallback buffers)"); !s) return s.err();
        out.assign(text.begin(), text.end());
        return std::optional(std::move(out));
    }
    // The .glb again: its header, the new JSON chunk (padded with spaces) and the BIN chunk as it was.
    while (text.size() % 4) text.push_back(' ');
    const std::size_t json_chunk = 20 + ((std::size_t(le32(file.data() + 12)) + 3) & ~std::size_t(3));
    const std::span<const std::byte> rest = json_chunk <= file.size() ? file.subspan(json_chunk) : std::span<const std::byte>{};
    const std::uint64_t total = 12 + 8 + text.size() + rest.size();
    if (total > 0xffffffffu) return make_error(log_code::input_too_large, name + ": the GLB rewritten is over 4 GiB");
    if (status s = budget.charge(total, "the GLB rewritten (EXT_meshopt_compression fallback buffers)"); !s) return s.err();
    out.reserve(std::size_t(total));
    put_le32(out, 0x46546c67);  // "glTF"
    put_le32(out, 2);
    put_le32(out, std::uint32_t(total));
    put_le32(out, std::uint32_t(text.size()));
    put_le32(out, 0x4e4f534a);  // "JSON"
    out.insert(out.end(), text.begin(), text.end());
    const auto* r = reinterpret_cast<const unsigned char*>(rest.data());
    out.insert(out.end(), r, r + rest.size());
    return std::optional(std::move(out));
}

status meshopt_decode(tinygltf::Model& model, memory_account& budget, const std::string& name) {
    for (std::size_t i = 0; i < model.bufferViews.size(); ++i) {
        tinygltf::BufferView& view = model.bufferViews[i];
        const auto found = view.extensions.find(extension);
        if (found == view.extensions.end()) continue;
        const tinygltf::Value& ext = found->second;
        const std::string where = name + ": buffer view " + std::to_string(i) + " (" + extension + ")";
        auto fail = [&](const std::string& why) { return make_error(log_code::parse_error, where + ": " + why); };
        if (!ext.IsObject()) return fail("the extension is not an object");
        auto buffer = whole(ext, "buffer", model.buffers.size() ? model.buffers.size() - 1 : 0, where);
        if (!buffer) return buffer.err();
        if (model.buffers.empty()) return fail("the file has no buffers");
        const std::vector<unsigned char>& source = model.buffers[std::size_t(*buffer)].data;
        auto offset = whole(ext, "byteOffset", source.size(), where, 0);
        if (!offset) return offset.err();
        auto length = whole(ext, "byteLength", source.size() - *offset, where);
        if (!length) return length.err();
        auto stride = whole(ext, "byteStride", 256, where);
        if (!stride) return stride.err();
        auto count = whole(ext, "count", 1ull << 28, where);
        if (!count) return count.err();
        const std::string mode = ext.Has("mode") && ext.Get("mode").IsString() ? ext.Get("mode").Get<std::string>() : "";
        const std::string filter = ext.Has("filter") && ext.Get("filter").IsString() ? ext.Get("filter").Get<std::string>() : "NONE";
        if (view.byteStride != 0 && view.byteStride != *stride)
            return fail("byteStride " + std::to_string(*stride) + " differs from the view's " + std::to_string(view.byteStride));
        // What the codecs take (meshoptimizer asserts them): checked here, so a file cannot abort.
        if (mode == "ATTRIBUTES") {
            if (*stride == 0 || *stride % 4) return fail("ATTRIBUTES need a byteStride that is a multiple of 4 up to 256");
        } else if (mode == "TRIANGLES" || mode == "INDICES") {
            if (*stride != 2 && *stride != 4) return fail(mode + " need a byteStride of 2 or 4");
            if (mode == "TRIANGLES" && *count % 3) return fail("TRIANGLES need a count that is a multiple of 3");
            if (filter != "NONE") return fail("indices take no filter");
        } else {
            return fail("mode '" + mode + "' (ATTRIBUTES, TRIANGLES or INDICES)");
        }
        if (filter == "OCTAHEDRAL" && *stride != 4 && *stride != 8) return fail("OCTAHEDRAL needs a byteStride of 4 or 8");
        if (filter == "QUATERNION" && *stride != 8) return fail("QUATERNION needs a byteStride of 8");
        if (filter != "NONE" && filter != "OCTAHEDRAL" && filter != "QUATERNION" && filter != "EXPONENTIAL")
            return fail("filter '" + filter + "' (NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL)");
        const std::uint64_t bytes = *count * *stride;
        if (bytes > view.byteLength && view.byteLength != 0)
            return fail(std::to_string(*count) + " elements of " + std::to_string(*stride) + " bytes do not fit the view's " +
                        std::to_string(view.byteLength));
        if (status s = budget.charge(bytes, "buffer view " + std::to_string(i) + " decoded (" + std::to_string(bytes) + " bytes)"); !s)
            return s;
        std::vector<unsigned char> decoded(static_cast<std::size_t>(bytes));
        const unsigned char* in = source.data() + *offset;
        const int rc = mode == "ATTRIBUTES" ? meshopt_decodeVertexBuffer(decoded.data(), *count, *stride, in, *length)
                       : mode == "TRIANGLES" ? meshopt_decodeIndexBuffer(decoded.data(), *count, *stride, in, *length)
                                             : meshopt_decodeIndexSequence(decoded.data(), *count, *stride, in, *length);
        if (rc != 0) return fail("the compressed bytes do not decode (meshoptimizer error " + std::to_string(rc) + ")");
        if (filter == "OCTAHEDRAL") meshopt_decodeFilterOct(decoded.data(), *count, *stride);
        else if (filter == "QUATERNION") meshopt_decodeFilterQuat(decoded.data(), *count, *stride);
        else if (filter == "EXPONENTIAL") meshopt_decodeFilterExp(decoded.data(), *count, *stride);
        tinygltf::Buffer own;
        own.name = "decoded view " + std::to_string(i);
        own.data = std::move(decoded);
        view.buffer = int(model.buffers.size());
        view.byteOffset = 0;
        view.byteLength = std::size_t(bytes);
        view.extensions.erase(found);
        model.buffers.push_back(std::move(own));
    }
    return {};
}

}  // namespace pace
