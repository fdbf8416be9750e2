#include "gltf_prescan.hpp"

#include <algorithm>
#include <array>

#include <nlohmann/json.hpp>

#include "pace/base/budget.hpp"

namespace pace {

namespace {

// The glTF properties that hold byte counts, element counts or indices: all at least 0.
constexpr std::array<std::string_view, 21> unsigned_keys = {
    "byteOffset", "byteStride", "byteLength", "count",   "buffer", "bufferView", "source",
    "sampler",    "index",      "material",   "mesh",    "skin",   "node",       "indices",
    "inverseBindMatrices",      "input",      "output",  "scene",  "texCoord",   "camera", "skeleton"};

class scanner final : public nlohmann::json_sax<nlohmann::json> {
public:
    scanner(gltf_prescan& out, std::uint32_t max_depth) : out_(out), max_depth_(max_depth) {}

    bool null() override { return value(); }
    bool boolean(bool) override { return value(); }
    bool number_integer(number_integer_t v) override { return v < 0 ? negative(std::to_string(v)) : value(); }
    bool number_unsigned(number_unsigned_t) override { return value(); }
    bool number_float(number_float_t v, const string_t& text) override { return v < 0 ? negative(text) : value(); }
    bool string(string_t& s) override {
        out_.string_bytes += s.size();
        if (in_required()) out_.extensions_required.push_back(s);
        return value();
    }
    bool binary(binary_t&) override { return value(); }
    bool start_object(std::size_t) override { return open(); }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override { return open(); }
    bool end_array() override { return close(); }
    bool key(string_t& k) override {
        out_.string_bytes += k.size();
        keys_.back() = k;
        return true;
    }
    bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override {
        if (out_.problem.empty()) out_.problem = "the JSON does not parse at byte " + std::to_string(position) + ": " + e.what();
        return false;
    }

private:
    bool value() {
        ++out_.values;
        return true;
    }
    bool open() {
        ++out_.values;
        if (!keys_.empty() && keys_.back() == "extras" && extras_ == 0) extras_ = keys_.size() + 1;
        keys_.emplace_back();
        out_.depth = std::max(out_.depth, std::uint32_t(keys_.size()));
        return keys_.size() <= max_depth_;
    }
    bool close() {
        keys_.pop_back();
        if (keys_.size() < extras_) extras_ = 0;
        return true;
    }
    // A string in the root object's "extensionsRequired" array (keys_: the root's, the array's).
    bool in_required() const { return keys_.size() == 2 && keys_[0] == "extensionsRequired"; }
    // A negative number as the value of one of the unsigned properties, of a primitive's
    // attribute, or as an element of an array of indices; never inside "extras", which holds the
    // application's own data.
    bool negative(const std::string& text) {
        ++out_.values;
        if (extras_ || keys_.empty()) return true;
        static const std::string none;
        const std::string& key = keys_.back();
        const std::string& parent = keys_.size() >= 2 ? keys_[keys_.size() - 2] : none;
        const bool index = key.empty() ? parent == "joints" || parent == "nodes" || parent == "children"
                                       : std::find(unsigned_keys.begin(), unsigned_keys.end(), key) != unsigned_keys.end() ||
                                             parent == "attributes";
        if (index && out_.problem.empty())
            out_.problem = "\"" + (key.empty() ? parent : key) + "\": " + text + " is negative; glTF counts, offsets and indices are 0 or more";
        return true;
    }

    gltf_prescan& out_;
    std::uint32_t max_depth_;
    std::vector<std::string> keys_;  // per open object or array: the key being read (empty in an array)
    std::size_t extras_ = 0;         // above 0: the depth of the "extras" value being read
};

}  // namespace

std::uint64_t gltf_prescan::dom_bytes() const { return saturating_add(saturating_mul(values, 80), saturating_mul(string_bytes, 2)); }

gltf_prescan prescan_gltf_json(std::string_view json, std::uint32_t max_depth) {
    gltf_prescan out;
    scanner s(out, max_depth);
    nlohmann::json::sax_parse(json.begin(), json.end(), &s);
    return out;
}

}  // namespace pace
