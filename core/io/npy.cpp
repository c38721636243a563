#include "core/io/npy.h"

#include <cstring>
#include <stdexcept>

#include "core/io/float16.h"
#include "core/io/npy_header.h"

namespace proreff {

namespace {

void checkBools(const uint8_t* p, size_t n, const std::string& name) {
    for (size_t i = 0; i < n; ++i)
        if (p[i] > 1)
            throw DataError(name, "bool element " + std::to_string(i) + " is " +
                                      std::to_string(p[i]) + ", not 0 or 1");
}

void copyInto(std::vector<uint64_t>& owned, const void*& data, const uint8_t* src, size_t n) {
    owned.assign((n + 7) / 8, 0);
    if (n > 0) std::memcpy(owned.data(), src, n);
    data = n > 0 ? owned.data() : nullptr;
}

}  // namespace

std::string NpyArray::describe() const {
    return std::string(dtypeName(dtype_)) + " " + shapeString(shape_);
}

void NpyArray::throwTypeMismatch(const char* requested) const {
    throw DataError(source_, std::string("array is ") + describe() + ", not " + requested);
}

std::vector<float> NpyArray::toFloats() const {
    std::vector<float> out(count_);
    switch (dtype_) {
        case DType::F16:
            halvesToFloats(values<uint16_t>().data(), out.data(), count_);
            break;
        case DType::F32:
            if (count_ > 0) std::memcpy(out.data(), data_, count_ * sizeof(float));
            break;
        case DType::F64: {
            const auto v = values<double>();
            for (size_t i = 0; i < count_; ++i) out[i] = static_cast<float>(v[i]);
            break;
        }
        default:
            throwTypeMismatch("a float array");
    }
    return out;
}

NpyArray readNpy(const std::filesystem::path& path, bool map) {
    MappedFile file(path);
    const NpyHeader h = parseNpyHeader(file.bytes(), file.path());
    NpyArray a;
    a.dtype_ = h.dtype;
    a.shape_ = h.shape;
    a.count_ = h.count;
    a.source_ = file.path();
    const size_t n = a.byteSize();
    const uint8_t* src = file.data() + h.dataOffset;
    if (h.dtype == DType::Bool) checkBools(src, n, a.source_);
    const bool aligned = reinterpret_cast<uintptr_t>(src) % itemSize(h.dtype) == 0;
    if (map && aligned && n > 0) {
        a.data_ = src;
        a.mapped_ = std::move(file);
    } else {
        copyInto(a.owned_, a.data_, src, n);
    }
    return a;
}

NpyArray parseNpy(std::span<const uint8_t> bytes, const std::string& nameForErrors) {
    const NpyHeader h = parseNpyHeader(bytes, nameForErrors);
    NpyArray a;
    a.dtype_ = h.dtype;
    a.shape_ = h.shape;
    a.count_ = h.count;
    a.source_ = nameForErrors;
    const size_t n = a.byteSize();
    if (h.dtype == DType::Bool) checkBools(bytes.data() + h.dataOffset, n, a.source_);
    copyInto(a.owned_, a.data_, bytes.data() + h.dataOffset, n);
    return a;
}

std::vector<uint8_t> npyHeader(DType dtype, const std::vector<size_t>& shape) {
    return formatNpyHeader(dtype, shape);
}

void checkElementCount(const std::vector<size_t>& shape, size_t n) {
    size_t count = 1;
    for (size_t d : shape) count *= d;
    if (count != n)
        throw std::invalid_argument("writeNpy: " + std::to_string(n) + " values for shape " +
                                    shapeString(shape));
}

void writeNpy(const std::filesystem::path& path, DType dtype, const std::vector<size_t>& shape,
              const void* data) {
    const size_t count = checkedCount(shape, itemSize(dtype), path.string());
    const std::vector<uint8_t> header = formatNpyHeader(dtype, shape);
    AtomicFileWriter file(path);
    file.write(header.data(), header.size());
    if (count > 0) file.write(data, count * itemSize(dtype));
    file.commit();
}

void writeNpyF16(const std::filesystem::path& path, const std::vector<size_t>& shape,
                 std::span<const uint16_t> halves) {
    checkElementCount(shape, halves.size());
    writeNpy(path, DType::F16, shape, halves.data());
}

void writeNpyAsF16(const std::filesystem::path& path, const std::vector<size_t>& shape,
                   std::span<const float> values) {
    checkElementCount(shape, values.size());
    std::vector<uint16_t> halves(values.size());
    floatsToHalves(values.data(), halves.data(), values.size());
    writeNpy(path, DType::F16, shape, halves.data());
}

void expectShape(const NpyArray& array, DType dtype, std::vector<long> shape,
                 const std::string& what) {
    bool ok = array.dtype() == dtype && array.shape().size() == shape.size();
    for (size_t i = 0; ok && i < shape.size(); ++i)
        ok = shape[i] < 0 || static_cast<size_t>(shape[i]) == array.shape()[i];
    if (ok) return;
    std::string expected = std::string(dtypeName(dtype)) + " [";
    for (size_t i = 0; i < shape.size(); ++i) {
        if (i > 0) expected += ", ";
        expected += shape[i] < 0 ? std::string("*") : std::to_string(shape[i]);
    }
    expected += "]";
    throw DataError(array.source(),
                    what + ": expected " + expected + ", found " + array.describe());
}

NpyStreamWriter::NpyStreamWriter(const std::filesystem::path& path, DType dtype,
                                 std::vector<size_t> rowShape)
    : path_(path.string()), dtype_(dtype), rowShape_(std::move(rowShape)) {
    rowBytes_ = checkedCount(rowShape_, itemSize(dtype), path.string()) * itemSize(dtype);
    std::vector<size_t> shape{0};
    shape.insert(shape.end(), rowShape_.begin(), rowShape_.end());
    const std::vector<uint8_t> header = formatNpyHeader(dtype, shape);
    headerSize_ = header.size();
    file_ = std::make_unique<AtomicFileWriter>(path);
    file_->write(header.data(), header.size());
}

NpyStreamWriter::~NpyStreamWriter() = default;

void NpyStreamWriter::append(const void* rows, size_t nRows) {
    if (!file_) throw DataError(path_, "append after finish");
    size_t bytes = 0;
    if (__builtin_mul_overflow(nRows, rowBytes_, &bytes))
        throw std::invalid_argument("NpyStreamWriter::append: too many rows");
    if (bytes > 0) file_->write(rows, bytes);
    rows_ += nRows;
}

void NpyStreamWriter::finish() {
    if (!file_) throw DataError(path_, "finish called twice");
    std::vector<size_t> shape{rows_};
    shape.insert(shape.end(), rowShape_.begin(), rowShape_.end());
    const std::vector<uint8_t> header = formatNpyHeader(dtype_, shape);
    if (header.size() != headerSize_)
        throw DataError(path_, "final header does not fit the reserved space");
    file_->writeAt(0, header.data(), header.size());
    file_->commit();
    file_.reset();
}

}  // namespace proreff
