#include "core/io/npy_header.h"

#include <cstring>
#include <optional>

#include "core/errors.h"

namespace proreff {

namespace {

constexpr uint8_t kMagic[6] = {0x93, 'N', 'U', 'M', 'P', 'Y'};
constexpr size_t kAlign = 64;
constexpr size_t kGrowthAxisMaxDigits = 21;  // NumPy leaves room to rewrite shape[0] in place

std::string shapeRepr(const std::vector<size_t>& shape) {
    std::string s = "(";
    for (size_t i = 0; i < shape.size(); ++i) {
        if (i > 0) s += ", ";
        s += std::to_string(shape[i]);
    }
    if (shape.size() == 1) s += ",";
    return s + ")";
}

/// A recursive-descent reader for the subset of Python literals NumPy writes in the header:
/// a dict with string keys whose values are strings, True/False, or tuples of integers.
class DictReader {
  public:
    DictReader(std::string_view text, const std::string& name) : text_(text), name_(name) {}

    struct Fields {
        std::optional<std::string> descr;
        std::optional<bool> fortranOrder;
        std::optional<std::vector<size_t>> shape;
    };

    Fields read() {
        Fields f;
        skipSpace();
        expect('{');
        skipSpace();
        while (!peek('}')) {
            const std::string key = readString();
            skipSpace();
            expect(':');
            skipSpace();
            if (key == "descr") {
                if (f.descr) fail("duplicate key 'descr'");
                if (!peek('\'') && !peek('"'))
                    fail("descr is not a string (structured dtypes are not supported)");
                f.descr = readString();
            } else if (key == "fortran_order") {
                if (f.fortranOrder) fail("duplicate key 'fortran_order'");
                f.fortranOrder = readBool();
            } else if (key == "shape") {
                if (f.shape) fail("duplicate key 'shape'");
                f.shape = readTuple();
            } else {
                fail("unexpected key '" + key + "'");
            }
            skipSpace();
            if (peek(',')) {
                ++pos_;
                skipSpace();
            } else if (!peek('}')) {
                fail("expected ',' or '}'");
            }
        }
        ++pos_;
        skipSpace();
        if (pos_ != text_.size()) fail("text after the closing '}'");
        if (!f.descr) fail("missing key 'descr'");
        if (!f.fortranOrder) fail("missing key 'fortran_order'");
        if (!f.shape) fail("missing key 'shape'");
        return f;
    }

  private:
    [[noreturn]] void fail(const std::string& why) const {
        std::string shown(text_.substr(0, 200));
        while (!shown.empty() && (shown.back() == ' ' || shown.back() == '\n')) shown.pop_back();
        for (char& c : shown)
            if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
                c = '?';
        throw DataError(name_, "malformed .npy header (" + why + " at offset " +
                                   std::to_string(pos_) + "): " + shown);
    }
    bool peek(char c) const { return pos_ < text_.size() && text_[pos_] == c; }
    void expect(char c) {
        if (!peek(c)) fail(std::string("expected '") + c + "'");
        ++pos_;
    }
    void skipSpace() {
        while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' ||
                                       text_[pos_] == '\n' || text_[pos_] == '\r'))
            ++pos_;
    }
    std::string readString() {
        if (!peek('\'') && !peek('"')) fail("expected a string");
        const char quote = text_[pos_++];
        const size_t start = pos_;
        while (pos_ < text_.size() && text_[pos_] != quote) {
            if (text_[pos_] == '\\' || text_[pos_] == '\n') fail("unsupported character in string");
            ++pos_;
        }
        if (pos_ >= text_.size()) fail("unterminated string");
        return std::string(text_.substr(start, pos_++ - start));
    }
    bool readBool() {
        if (text_.substr(pos_, 4) == "True") {
            pos_ += 4;
            return true;
        }
        if (text_.substr(pos_, 5) == "False") {
            pos_ += 5;
            return false;
        }
        fail("expected True or False");
    }
    size_t readInt() {
        if (pos_ >= text_.size() || text_[pos_] < '0' || text_[pos_] > '9')
            fail("expected a non-negative integer");
        size_t v = 0;
        while (pos_ < text_.size() && text_[pos_] >= '0' && text_[pos_] <= '9') {
            const size_t digit = static_cast<size_t>(text_[pos_] - '0');
            if (v > (SIZE_MAX - digit) / 10) fail("integer too large");
            v = v * 10 + digit;
            ++pos_;
        }
        if (peek('L')) ++pos_;  // Python 2 long suffix
        return v;
    }
    std::vector<size_t> readTuple() {
        expect('(');
        skipSpace();
        std::vector<size_t> values;
        bool trailingComma = false;
        while (!peek(')')) {
            values.push_back(readInt());
            skipSpace();
            trailingComma = false;
            if (peek(',')) {
                ++pos_;
                trailingComma = true;
                skipSpace();
            } else if (!peek(')')) {
                fail("expected ',' or ')' in shape");
            }
        }
        ++pos_;
        if (values.size() == 1 && !trailingComma) fail("shape is not a tuple");
        return values;
    }

    std::string_view text_;
    const std::string& name_;
    size_t pos_ = 0;
};

DType parseDescr(const std::string& descr, const std::string& name) {
    static const struct {
        const char* code;
        DType dtype;
    } codes[] = {{"f2", DType::F16}, {"f4", DType::F32}, {"f8", DType::F64}, {"i1", DType::I8},
                 {"i2", DType::I16}, {"i4", DType::I32}, {"i8", DType::I64}, {"u1", DType::U8},
                 {"u2", DType::U16}, {"u4", DType::U32}, {"u8", DType::U64}, {"b1", DType::Bool}};
    if (descr.size() == 3) {
        const char order = descr[0];
        const std::string code = descr.substr(1);
        for (const auto& c : codes) {
            if (code != c.code) continue;
            const bool single = itemSize(c.dtype) == 1;
            if (order == '<' || (single && (order == '|' || order == '>'))) return c.dtype;
            if (order == '>')
                throw DataError(name, "big-endian data ('" + descr + "') is not supported");
            break;
        }
    }
    throw DataError(name, "unsupported dtype '" + descr + "'");
}

}  // namespace

size_t checkedCount(const std::vector<size_t>& shape, size_t itemBytes, const std::string& name) {
    size_t count = 1;
    for (size_t d : shape)
        if (__builtin_mul_overflow(count, d, &count))
            throw DataError(name, "shape " + shapeString(shape) + " is too large");
    size_t bytes = 0;
    if (__builtin_mul_overflow(count, itemBytes, &bytes))
        throw DataError(name, "shape " + shapeString(shape) + " is too large");
    return count;
}

NpyHeader parseNpyHeader(std::span<const uint8_t> bytes, const std::string& name) {
    if (bytes.size() < 10 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
        throw DataError(name, "not a .npy file (bad magic)");
    const unsigned major = bytes[6], minor = bytes[7];
    if (major < 1 || major > 3 || minor != 0)
        throw DataError(name, "unsupported .npy version " + std::to_string(major) + "." +
                                  std::to_string(minor));
    size_t headerLen = 0;
    size_t preamble = 0;
    if (major == 1) {
        headerLen = size_t{bytes[8]} | size_t{bytes[9]} << 8;
        preamble = 10;
    } else {
        if (bytes.size() < 12) throw DataError(name, "file ends inside the .npy preamble");
        headerLen = size_t{bytes[8]} | size_t{bytes[9]} << 8 | size_t{bytes[10]} << 16 |
                    size_t{bytes[11]} << 24;
        preamble = 12;
    }
    if (headerLen > bytes.size() - preamble)
        throw DataError(name, "header of " + std::to_string(headerLen) +
                                  " bytes is longer than the file (" +
                                  std::to_string(bytes.size() - preamble) + " bytes follow)");
    const std::string_view text(reinterpret_cast<const char*>(bytes.data() + preamble), headerLen);
    if (major < 3) {
        for (char c : text)
            if (static_cast<unsigned char>(c) >= 0x80)
                throw DataError(name, "malformed .npy header (non-ASCII byte in a version " +
                                          std::to_string(major) + ".0 header)");
    }
    const DictReader::Fields f = DictReader(text, name).read();

    NpyHeader h;
    h.dtype = parseDescr(*f.descr, name);
    if (*f.fortranOrder) throw DataError(name, "Fortran-order arrays are not supported");
    h.shape = *f.shape;
    h.count = checkedCount(h.shape, itemSize(h.dtype), name);
    h.dataOffset = preamble + headerLen;
    const size_t expected = h.count * itemSize(h.dtype);
    const size_t found = bytes.size() - h.dataOffset;
    if (found != expected) {
        throw DataError(name, std::string(found < expected ? "truncated" : "trailing") +
                                  " data: expected " + std::to_string(expected) + " bytes for " +
                                  dtypeName(h.dtype) + " " + shapeString(h.shape) + ", found " +
                                  std::to_string(found));
    }
    return h;
}

std::vector<uint8_t> formatNpyHeader(DType dtype, const std::vector<size_t>& shape) {
    std::string dict = std::string("{'descr': '") + npyDescr(dtype) +
                       "', 'fortran_order': False, 'shape': " + shapeRepr(shape) + ", }";
    if (!shape.empty()) {
        const size_t digits = std::to_string(shape[0]).size();
        if (digits < kGrowthAxisMaxDigits) dict.append(kGrowthAxisMaxDigits - digits, ' ');
    }
    for (unsigned major : {1u, 2u}) {
        const size_t preamble = major == 1 ? 10 : 12;
        const size_t hlen = dict.size() + 1;  // + '\n'
        const size_t pad = kAlign - (preamble + hlen) % kAlign;
        const size_t total = hlen + pad;
        if (major == 1 && total > 0xffff) continue;
        std::vector<uint8_t> out(kMagic, kMagic + sizeof kMagic);
        out.push_back(static_cast<uint8_t>(major));
        out.push_back(0);
        for (size_t i = 0; i < preamble - 8; ++i)
            out.push_back(static_cast<uint8_t>(total >> (8 * i)));
        out.insert(out.end(), dict.begin(), dict.end());
        out.insert(out.end(), pad, ' ');
        out.push_back('\n');
        return out;
    }
    return {};
}

}  // namespace proreff
