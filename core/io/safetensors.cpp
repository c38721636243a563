#include "core/io/safetensors.h"

#include <algorithm>
#include <cstring>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/dtype.h"
#include "core/io/float16.h"

namespace proreff {

namespace {

constexpr TensorDType kAllDTypes[] = {
    TensorDType::Bool, TensorDType::U8,  TensorDType::I8,  TensorDType::F8E5M2, TensorDType::F8E4M3,
    TensorDType::I16,  TensorDType::U16, TensorDType::F16, TensorDType::BF16,   TensorDType::I32,
    TensorDType::U32,  TensorDType::F32, TensorDType::F64, TensorDType::I64,    TensorDType::U64};

constexpr uint64_t kMaxHeaderSize = 100'000'000;  // the reference implementation's limit

std::string tensorLabel(const std::string& name) {
    return "tensor '" + name + "'";
}

size_t jsonSize(const nlohmann::json& j, const std::string& source, const std::string& what) {
    if (!j.is_number_unsigned()) throw DataError(source, what + " is not a non-negative integer");
    return j.get<size_t>();
}

}  // namespace

size_t itemSize(TensorDType dtype) {
    switch (dtype) {
        case TensorDType::Bool:
        case TensorDType::U8:
        case TensorDType::I8:
        case TensorDType::F8E5M2:
        case TensorDType::F8E4M3:
            return 1;
        case TensorDType::I16:
        case TensorDType::U16:
        case TensorDType::F16:
        case TensorDType::BF16:
            return 2;
        case TensorDType::I32:
        case TensorDType::U32:
        case TensorDType::F32:
            return 4;
        case TensorDType::F64:
        case TensorDType::I64:
        case TensorDType::U64:
            return 8;
    }
    return 1;
}

const char* tensorDTypeName(TensorDType dtype) {
    switch (dtype) {
        case TensorDType::Bool:
            return "BOOL";
        case TensorDType::U8:
            return "U8";
        case TensorDType::I8:
            return "I8";
        case TensorDType::F8E5M2:
            return "F8_E5M2";
        case TensorDType::F8E4M3:
            return "F8_E4M3";
        case TensorDType::I16:
            return "I16";
        case TensorDType::U16:
            return "U16";
        case TensorDType::F16:
            return "F16";
        case TensorDType::BF16:
            return "BF16";
        case TensorDType::I32:
            return "I32";
        case TensorDType::U32:
            return "U32";
        case TensorDType::F32:
            return "F32";
        case TensorDType::F64:
            return "F64";
        case TensorDType::I64:
            return "I64";
        case TensorDType::U64:
            return "U64";
    }
    return "?";
}

SafeTensors::SafeTensors(const std::filesystem::path& path) : map_(path), source_(path.string()) {
    load(map_.bytes());
}

SafeTensors SafeTensors::parse(std::span<const uint8_t> bytes, const std::string& nameForErrors) {
    SafeTensors st;
    st.source_ = nameForErrors;
    st.owned_.assign(bytes.begin(), bytes.end());
    st.load(st.owned_);
    return st;
}

void SafeTensors::load(std::span<const uint8_t> bytes) {
    if (bytes.size() < 8)
        throw DataError(source_, "not a safetensors file (" + std::to_string(bytes.size()) +
                                     " bytes, shorter than the 8-byte header length)");
    uint64_t n = 0;
    for (int i = 7; i >= 0; --i) n = n << 8 | bytes[static_cast<size_t>(i)];
    if (n > kMaxHeaderSize || n > bytes.size() - 8)
        throw DataError(source_, "header length " + std::to_string(n) +
                                     " is larger than the file (" +
                                     std::to_string(bytes.size() - 8) + " bytes follow)");
    const auto* text = reinterpret_cast<const char*>(bytes.data() + 8);
    if (n == 0 || text[0] != '{')
        throw DataError(source_, "safetensors header does not start with '{'");
    nlohmann::json header;
    try {
        header = nlohmann::json::parse(text, text + n);
    } catch (const nlohmann::json::exception& e) {
        throw DataError(source_, std::string("safetensors header is not valid JSON: ") + e.what());
    }
    if (!header.is_object()) throw DataError(source_, "safetensors header is not a JSON object");
    dataStart_ = bytes.data() + 8 + n;
    const size_t dataSize = bytes.size() - 8 - static_cast<size_t>(n);

    for (const auto& [name, value] : header.items()) {
        if (name == "__metadata__") {
            if (value.is_null()) continue;
            if (!value.is_object()) throw DataError(source_, "__metadata__ is not a JSON object");
            for (const auto& [k, v] : value.items()) {
                if (!v.is_string())
                    throw DataError(source_, "__metadata__ value '" + k + "' is not a string");
                metadata_[k] = v.get<std::string>();
            }
            continue;
        }
        const std::string what = tensorLabel(name);
        if (!value.is_object()) throw DataError(source_, what + " is not a JSON object");
        const auto dt = value.find("dtype");
        const auto sh = value.find("shape");
        const auto off = value.find("data_offsets");
        if (dt == value.end() || !dt->is_string())
            throw DataError(source_, what + " has no dtype string");
        if (sh == value.end() || !sh->is_array())
            throw DataError(source_, what + " has no shape array");
        if (off == value.end() || !off->is_array() || off->size() != 2)
            throw DataError(source_, what + " has no data_offsets [begin, end]");
        Entry e{};
        const std::string dtName = dt->get<std::string>();
        const auto* found =
            std::find_if(std::begin(kAllDTypes), std::end(kAllDTypes),
                         [&](TensorDType d) { return dtName == tensorDTypeName(d); });
        if (found == std::end(kAllDTypes))
            throw DataError(source_, what + " has unknown dtype '" + dtName + "'");
        e.dtype = *found;
        for (const auto& d : *sh) e.shape.push_back(jsonSize(d, source_, what + " shape entry"));
        e.begin = jsonSize((*off)[0], source_, what + " data_offsets begin");
        e.end = jsonSize((*off)[1], source_, what + " data_offsets end");
        size_t count = 1;
        size_t expected = 0;
        for (size_t d : e.shape)
            if (__builtin_mul_overflow(count, d, &count))
                throw DataError(source_, what + " shape " + shapeString(e.shape) + " is too large");
        if (__builtin_mul_overflow(count, itemSize(e.dtype), &expected))
            throw DataError(source_, what + " shape " + shapeString(e.shape) + " is too large");
        if (e.end < e.begin || e.end > dataSize)
            throw DataError(source_, what + " data_offsets [" + std::to_string(e.begin) + ", " +
                                         std::to_string(e.end) + "] are outside the " +
                                         std::to_string(dataSize) + " data bytes");
        if (e.end - e.begin != expected)
            throw DataError(source_, what + " data_offsets [" + std::to_string(e.begin) + ", " +
                                         std::to_string(e.end) + "] hold " +
                                         std::to_string(e.end - e.begin) + " bytes, but " +
                                         tensorDTypeName(e.dtype) + " " + shapeString(e.shape) +
                                         " needs " + std::to_string(expected));
        entries_[name] = std::move(e);
    }

    std::vector<std::pair<std::string, const Entry*>> order;
    for (const auto& [name, e] : entries_) order.emplace_back(name, &e);
    std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) {
        return std::pair(a.second->begin, a.second->end) <
               std::pair(b.second->begin, b.second->end);
    });
    size_t cursor = 0;
    std::string previous;
    for (const auto& [name, e] : order) {
        if (e->begin < cursor)
            throw DataError(source_, tensorLabel(name) + " overlaps " + tensorLabel(previous));
        if (e->begin > cursor)
            throw DataError(source_, tensorLabel(name) + " starts at data byte " +
                                         std::to_string(e->begin) + ", leaving a gap after byte " +
                                         std::to_string(cursor));
        cursor = e->end;
        previous = name;
    }
    if (cursor != dataSize)
        throw DataError(source_, "the tensors cover " + std::to_string(cursor) + " of the " +
                                     std::to_string(dataSize) + " data bytes");
}

std::vector<std::string> SafeTensors::names() const {
    std::vector<std::string> out;
    for (const auto& [name, e] : entries_) out.push_back(name);
    return out;
}

TensorView SafeTensors::tensor(const std::string& name) const {
    const auto it = entries_.find(name);
    if (it == entries_.end()) throw DataError(source_, tensorLabel(name) + " is missing");
    const Entry& e = it->second;
    return {name, e.dtype, e.shape, {dataStart_ + e.begin, e.end - e.begin}};
}

std::vector<float> SafeTensors::floats(const std::string& name,
                                       const std::vector<long>& expectedShape) const {
    const TensorView t = tensor(name);
    bool ok = t.shape.size() == expectedShape.size();
    for (size_t i = 0; ok && i < expectedShape.size(); ++i)
        ok = expectedShape[i] < 0 || static_cast<size_t>(expectedShape[i]) == t.shape[i];
    if (!ok) {
        std::string expected = "[";
        for (size_t i = 0; i < expectedShape.size(); ++i) {
            if (i > 0) expected += ", ";
            expected += expectedShape[i] < 0 ? "*" : std::to_string(expectedShape[i]);
        }
        throw DataError(source_, tensorLabel(name) + ": expected shape " + expected + "], found " +
                                     shapeString(t.shape));
    }
    const size_t n = t.count();
    std::vector<float> out(n);
    switch (t.dtype) {
        case TensorDType::F32:
            if (n > 0) std::memcpy(out.data(), t.bytes.data(), n * sizeof(float));
            break;
        case TensorDType::F16:
        case TensorDType::BF16:
            for (size_t i = 0; i < n; ++i) {
                uint16_t h;
                std::memcpy(&h, t.bytes.data() + 2 * i, 2);
                if (t.dtype == TensorDType::F16) {
                    out[i] = halfToFloat(h);
                } else {
                    const uint32_t bits = uint32_t{h} << 16;
                    std::memcpy(&out[i], &bits, sizeof bits);
                }
            }
            break;
        default:
            throw DataError(source_, tensorLabel(name) + " is " + tensorDTypeName(t.dtype) +
                                         ", not a float tensor (F32, F16 or BF16)");
    }
    return out;
}

NamedTensor namedTensor(std::string name, std::vector<size_t> shape,
                        std::span<const float> values) {
    return {std::move(name),
            TensorDType::F32,
            std::move(shape),
            {reinterpret_cast<const uint8_t*>(values.data()), values.size() * sizeof(float)}};
}

void writeSafeTensors(const std::filesystem::path& path, const std::vector<NamedTensor>& tensors,
                      const std::map<std::string, std::string>& metadata) {
    std::vector<const NamedTensor*> order;
    for (const auto& t : tensors) {
        if (t.name == "__metadata__")
            throw std::invalid_argument("writeSafeTensors: '__metadata__' is not a tensor name");
        size_t count = 1;
        for (size_t d : t.shape) count *= d;
        if (count * itemSize(t.dtype) != t.bytes.size())
            throw std::invalid_argument("writeSafeTensors: " + tensorLabel(t.name) + " has " +
                                        std::to_string(t.bytes.size()) + " bytes for " +
                                        tensorDTypeName(t.dtype) + " " + shapeString(t.shape));
        order.push_back(&t);
    }
    std::sort(order.begin(), order.end(), [](const NamedTensor* a, const NamedTensor* b) {
        if (a->dtype != b->dtype) return a->dtype > b->dtype;
        return a->name < b->name;
    });
    for (size_t i = 1; i < order.size(); ++i)
        if (order[i]->name == order[i - 1]->name)
            throw std::invalid_argument("writeSafeTensors: duplicate " +
                                        tensorLabel(order[i]->name));

    nlohmann::ordered_json header = nlohmann::ordered_json::object();
    if (!metadata.empty()) header["__metadata__"] = metadata;
    size_t offset = 0;
    for (const NamedTensor* t : order) {
        nlohmann::ordered_json entry;
        entry["dtype"] = tensorDTypeName(t->dtype);
        entry["shape"] = t->shape;
        entry["data_offsets"] = {offset, offset + t->bytes.size()};
        header[t->name] = std::move(entry);
        offset += t->bytes.size();
    }
    std::string text = header.dump();
    text.append((8 - text.size() % 8) % 8, ' ');
    uint8_t length[8];
    for (int i = 0; i < 8; ++i) length[i] = static_cast<uint8_t>(uint64_t{text.size()} >> (8 * i));

    AtomicFileWriter file(path);
    file.write(length, sizeof length);
    file.write(text.data(), text.size());
    for (const NamedTensor* t : order)
        if (!t->bytes.empty()) file.write(t->bytes.data(), t->bytes.size());
    file.commit();
}

}  // namespace proreff
