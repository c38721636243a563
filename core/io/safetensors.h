#pragma once
// The safetensors format: an 8-byte little-endian header length N, N bytes of JSON
// (name -> {"dtype", "shape", "data_offsets"}, plus an optional "__metadata__" string map), then
// the tensor data. Reading maps the file; tensors are views into it.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "core/io/mapped_file.h"

namespace proreff {

/// safetensors element types, in the reference implementation's order (smallest first).
enum class TensorDType {
    Bool,
    U8,
    I8,
    F8E5M2,
    F8E4M3,
    I16,
    U16,
    F16,
    BF16,
    I32,
    U32,
    F32,
    F64,
    I64,
    U64
};

size_t itemSize(TensorDType dtype);
/// The header spelling: "F32", "BF16", "F8_E5M2", "BOOL"...
const char* tensorDTypeName(TensorDType dtype);

/// One tensor of a SafeTensors file; bytes point into the file (valid while it lives).
struct TensorView {
    std::string name;
    TensorDType dtype = TensorDType::F32;
    std::vector<size_t> shape;
    std::span<const uint8_t> bytes;
    size_t count() const { return bytes.size() / itemSize(dtype); }
};

class SafeTensors {
  public:
    /// Maps and validates the file. Throws DataError naming the file: header length past the end,
    /// header not a JSON object, bad tensor entries, unknown dtype, data_offsets out of range,
    /// overlapping, not contiguous or not matching dtype * shape.
    explicit SafeTensors(const std::filesystem::path& path);
    /// Same checks on bytes in memory (copied).
    static SafeTensors parse(std::span<const uint8_t> bytes, const std::string& nameForErrors);

    /// Tensor names, sorted.
    std::vector<std::string> names() const;
    bool has(const std::string& name) const { return entries_.count(name) > 0; }
    /// Throws DataError naming the file and the tensor if it is missing.
    TensorView tensor(const std::string& name) const;
    /// The "__metadata__" map (empty when absent).
    const std::map<std::string, std::string>& metadata() const { return metadata_; }
    /// The tensor converted to float from F32, F16 or BF16. expectedShape: -1 matches any size.
    /// Throws DataError naming the file and the tensor: missing, wrong shape, non-float dtype.
    std::vector<float> floats(const std::string& name,
                              const std::vector<long>& expectedShape) const;
    const std::string& source() const { return source_; }
    /// True when the tensors point into a MappedFile (the path constructor).
    bool isMapped() const { return map_.data() != nullptr; }

  private:
    SafeTensors() = default;
    void load(std::span<const uint8_t> bytes);

    struct Entry {
        TensorDType dtype;
        std::vector<size_t> shape;
        size_t begin;
        size_t end;
    };
    MappedFile map_;
    std::vector<uint8_t> owned_;
    std::string source_;
    const uint8_t* dataStart_ = nullptr;
    std::map<std::string, Entry> entries_;
    std::map<std::string, std::string> metadata_;
};

/// A tensor to write; bytes must hold count(shape) * itemSize(dtype) bytes.
struct NamedTensor {
    std::string name;
    TensorDType dtype = TensorDType::F32;
    std::vector<size_t> shape;
    std::span<const uint8_t> bytes;
};

/// A NamedTensor viewing float32 values (not copied: keep them alive until written).
NamedTensor namedTensor(std::string name, std::vector<size_t> shape, std::span<const float> values);

/// Writes a safetensors file via temp file + rename. Like the reference implementation, the data
/// is laid out by dtype (widest first) then name, so every tensor is aligned to its item size, and
/// the JSON header is padded with spaces to a multiple of 8 bytes. Throws std::invalid_argument
/// for duplicate names, "__metadata__" as a name or a byte count not matching the shape;
/// DataError naming the file on an I/O failure.
void writeSafeTensors(const std::filesystem::path& path, const std::vector<NamedTensor>& tensors,
                      const std::map<std::string, std::string>& metadata = {});

}  // namespace proreff
