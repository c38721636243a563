#pragma once
// NumPy `.npy` arrays (format versions 1.0, 2.0 and 3.0), little-endian and C-order only.
// Reading maps the file (zero-copy) by default; writing goes through a temporary file that is
// renamed into place, so a crash never leaves a half-written file under the final name.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/io/atomic_file.h"
#include "core/io/dtype.h"
#include "core/io/mapped_file.h"

namespace proreff {

/// An n-d array read from a `.npy` file, backed by a MappedFile or by memory it owns. Move-only.
class NpyArray {
  public:
    NpyArray() = default;

    DType dtype() const { return dtype_; }
    const std::vector<size_t>& shape() const { return shape_; }
    /// Number of elements (1 for a 0-d array, 0 if any dimension is 0).
    size_t count() const { return count_; }
    size_t byteSize() const { return count_ * itemSize(dtype_); }
    /// The first element; nullptr when the array is empty.
    const void* data() const { return data_; }
    /// True when data() points into mappedFile() (no copy was made).
    bool isMapped() const { return mapped_.data() != nullptr; }
    const MappedFile& mappedFile() const { return mapped_; }
    /// The file name (or nameForErrors) used in error messages.
    const std::string& source() const { return source_; }
    /// "float16 [2, 3]".
    std::string describe() const;

    /// The elements as T (float16 as uint16_t bits). Throws DataError if T does not match dtype().
    template <class T>
    std::span<const T> values() const {
        if (!holdsType<T>(dtype_)) throwTypeMismatch(dtypeName(dtypeOf<T>()));
        return {static_cast<const T*>(data_), count_};
    }
    /// Every element converted to float (F16, F32, F64 only; others throw DataError).
    std::vector<float> toFloats() const;

  private:
    friend NpyArray readNpy(const std::filesystem::path&, bool);
    friend NpyArray parseNpy(std::span<const uint8_t>, const std::string&);
    [[noreturn]] void throwTypeMismatch(const char* requested) const;

    DType dtype_ = DType::F32;
    std::vector<size_t> shape_;
    size_t count_ = 0;
    const void* data_ = nullptr;
    MappedFile mapped_;
    std::vector<uint64_t> owned_;  // 8-byte aligned storage when not mapped
    std::string source_;
};

/// Reads a `.npy` file. map = true maps it and points into the map (if the data is not aligned
/// to its item size it is copied instead); map = false copies the data into the array.
/// Throws DataError naming the file: bad magic, unsupported version, header past the end of the
/// file, malformed header dict, unknown dtype, big-endian, fortran_order True, truncated or
/// trailing data (expected vs found bytes), bool bytes other than 0/1.
NpyArray readNpy(const std::filesystem::path& path, bool map = true);
/// Same checks on bytes in memory; the data is copied.
NpyArray parseNpy(std::span<const uint8_t> bytes, const std::string& nameForErrors);

/// The complete header (magic, version, length, dict, padding) NumPy writes for this array:
/// version 1.0 unless the dict needs more than 65535 bytes, then 2.0; the data starts at a
/// multiple of 64 bytes.
std::vector<uint8_t> npyHeader(DType dtype, const std::vector<size_t>& shape);

/// Writes data (count(shape) * itemSize(dtype) bytes) as a `.npy` file, via temp file + rename.
/// Throws DataError naming the file on an I/O failure.
void writeNpy(const std::filesystem::path& path, DType dtype, const std::vector<size_t>& shape,
              const void* data);

/// Throws std::invalid_argument unless n equals the product of shape.
void checkElementCount(const std::vector<size_t>& shape, size_t n);

/// Typed writer; values.size() must equal the product of shape (else std::invalid_argument).
template <class T>
void writeNpy(const std::filesystem::path& path, const std::vector<size_t>& shape,
              std::span<const T> values) {
    checkElementCount(shape, values.size());
    writeNpy(path, dtypeOf<T>(), shape, values.data());
}
template <class T>
void writeNpy(const std::filesystem::path& path, const std::vector<size_t>& shape,
              const std::vector<T>& values) {
    writeNpy(path, shape, std::span<const T>(values));
}
/// Writes half bit patterns as float16.
void writeNpyF16(const std::filesystem::path& path, const std::vector<size_t>& shape,
                 std::span<const uint16_t> halves);
/// Converts floats to float16 (round to nearest even) and writes them.
void writeNpyAsF16(const std::filesystem::path& path, const std::vector<size_t>& shape,
                   std::span<const float> values);

/// Checks dtype and shape; -1 in shape matches any size. Throws DataError naming the file, e.g.
/// "<file>: embeddings: expected float16 [*, 768], found float16 [1000, 512]".
void expectShape(const NpyArray& array, DType dtype, std::vector<long> shape,
                 const std::string& what);

/// Writes an array row by row when the number of rows is not known up front. The header is
/// reserved at the start and rewritten by finish(); the file appears under its final name only
/// after finish(). Destroying the writer without finish() removes the temporary file.
class NpyStreamWriter {
  public:
    /// rowShape is the shape of one row ({} for a 1-d array). Throws DataError naming the file.
    NpyStreamWriter(const std::filesystem::path& path, DType dtype, std::vector<size_t> rowShape);
    ~NpyStreamWriter();
    NpyStreamWriter(const NpyStreamWriter&) = delete;
    NpyStreamWriter& operator=(const NpyStreamWriter&) = delete;

    /// Appends nRows rows (nRows * rowBytes() bytes). Throws DataError after finish().
    void append(const void* rows, size_t nRows);
    /// Writes the final shape into the header and renames the file into place.
    void finish();

    size_t rows() const { return rows_; }
    size_t rowBytes() const { return rowBytes_; }

  private:
    std::string path_;
    std::unique_ptr<AtomicFileWriter> file_;
    DType dtype_;
    std::vector<size_t> rowShape_;
    size_t rowBytes_ = 0;
    size_t rows_ = 0;
    size_t headerSize_ = 0;
};

}  // namespace proreff
