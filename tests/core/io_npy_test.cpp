#include <gtest/gtest.h>

#include <unistd.h>
#include "tests/common/scratch_dir.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "core/io/float16.h"
#include "core/io/mapped_file.h"
#include "core/io/npy.h"

using namespace proreff;
namespace fs = std::filesystem;

namespace {

constexpr DType kAllDTypes[] = {DType::F16, DType::F32, DType::F64, DType::I8,
                                DType::I16, DType::I32, DType::I64, DType::U8,
                                DType::U16, DType::U32, DType::U64, DType::Bool};

using NpyTest = test::ScratchDirTest;

/// A v1.0 file with the given dict (padded with spaces and '\n' so data starts at 64) and data.
std::string npyV1(const std::string& dict, const std::string& data) {
    std::string header = dict;
    while ((10 + header.size() + 1) % 64 != 0) header += ' ';
    header += '\n';
    std::string out = "\x93NUMPY";
    out += '\x01';
    out += '\x00';
    out += static_cast<char>(header.size() & 0xff);
    out += static_cast<char>(header.size() >> 8);
    return out + header + data;
}

std::vector<uint8_t> patternBytes(DType dtype, size_t count) {
    std::vector<uint8_t> bytes(count * itemSize(dtype));
    std::mt19937 rng(static_cast<unsigned>(dtype) + 17);
    for (auto& b : bytes) b = static_cast<uint8_t>(dtype == DType::Bool ? rng() % 2 : rng());
    return bytes;
}

/// Runs f and returns the DataError's message; fails the test if none is thrown.
template <class F>
std::string dataErrorOf(F&& f, const std::string& expectedPath) {
    try {
        f();
    } catch (const DataError& e) {
        EXPECT_EQ(e.path(), expectedPath);
        return e.what();
    }
    ADD_FAILURE() << "no DataError";
    return {};
}

}  // namespace

TEST_F(NpyTest, RoundTripEveryDTypeAndRank) {
    const std::vector<std::vector<size_t>> shapes = {{}, {7}, {2, 3, 5}, {0, 4}};
    for (DType dtype : kAllDTypes) {
        for (const auto& shape : shapes) {
            size_t count = 1;
            for (size_t d : shape) count *= d;
            const auto bytes = patternBytes(dtype, count);
            const fs::path p = file("a.npy");
            writeNpy(p, dtype, shape, bytes.data());
            for (bool map : {true, false}) {
                SCOPED_TRACE(std::string(dtypeName(dtype)) + " " + shapeString(shape) +
                             (map ? " mapped" : " copied"));
                const NpyArray a = readNpy(p, map);
                EXPECT_EQ(a.dtype(), dtype);
                EXPECT_EQ(a.shape(), shape);
                EXPECT_EQ(a.count(), count);
                EXPECT_EQ(a.byteSize(), bytes.size());
                EXPECT_EQ(a.isMapped(), map && count > 0);
                if (count > 0) {
                    EXPECT_EQ(std::memcmp(a.data(), bytes.data(), bytes.size()), 0);
                }
            }
            const std::string raw = readBytes(p);
            const NpyArray parsed =
                parseNpy({reinterpret_cast<const uint8_t*>(raw.data()), raw.size()}, "mem");
            EXPECT_EQ(parsed.shape(), shape);
            if (count > 0) {
                EXPECT_EQ(std::memcmp(parsed.data(), bytes.data(), bytes.size()), 0);
            }
        }
    }
    EXPECT_EQ(entries(), 1u);  // no temporary files left behind
}

TEST_F(NpyTest, TypedWritersAndValues) {
    const std::vector<float> f = {1.5f, -2.f, 3.25f, 0.f, 8.f, -0.5f};
    writeNpy(file("f.npy"), {2, 3}, f);
    const NpyArray a = readNpy(file("f.npy"));
    EXPECT_EQ(a.dtype(), DType::F32);
    const auto v = a.values<float>();
    EXPECT_EQ(std::vector<float>(v.begin(), v.end()), f);
    EXPECT_THROW(a.values<double>(), DataError);
    EXPECT_THROW(a.values<int32_t>(), DataError);

    const std::vector<int64_t> ids = {-1, 5, 1LL << 40};
    writeNpy(file("i.npy"), {3}, ids);
    const NpyArray i = readNpy(file("i.npy"));
    const auto iv = i.values<int64_t>();
    EXPECT_EQ(std::vector<int64_t>(iv.begin(), iv.end()), ids);

    writeNpyAsF16(file("h.npy"), {2, 3}, f);
    const NpyArray h = readNpy(file("h.npy"));
    EXPECT_EQ(h.dtype(), DType::F16);
    EXPECT_EQ(h.values<uint16_t>()[0], floatToHalf(1.5f));
    EXPECT_EQ(h.toFloats(), f);  // all exactly representable in half
    EXPECT_THROW(h.values<float>(), DataError);

    const bool flags[] = {true, false, true};
    writeNpy(file("b.npy"), {3}, std::span<const bool>(flags));
    const NpyArray b = readNpy(file("b.npy"));
    const auto bv = b.values<bool>();
    EXPECT_TRUE(bv[0]);
    EXPECT_FALSE(bv[1]);
    EXPECT_THROW(readNpy(file("b.npy")).toFloats(), DataError);

    EXPECT_THROW(writeNpy(file("x.npy"), {2, 2}, f), std::invalid_argument);
    EXPECT_FALSE(fs::exists(file("x.npy")));
}

TEST_F(NpyTest, HeaderIsByteExactWithNumpy) {
    // What numpy writes for np.save(f, np.zeros((2, 3), np.float16)): magic, version 1.0,
    // header length 118 (0x76, 0x00), the dict, spaces up to 127 bytes, '\n', then 12 zero bytes.
    std::string expected("\x93NUMPY\x01\x00\x76\x00", 10);
    expected += "{'descr': '<f2', 'fortran_order': False, 'shape': (2, 3), }";
    expected += std::string(58, ' ');
    expected += '\n';
    ASSERT_EQ(expected.size(), 128u);
    expected += std::string(12, '\0');

    const std::vector<uint16_t> zeros(6, 0);
    writeNpyF16(file("z.npy"), {2, 3}, zeros);
    EXPECT_EQ(readBytes(file("z.npy")), expected);

    const NpyArray a =
        parseNpy({reinterpret_cast<const uint8_t*>(expected.data()), expected.size()}, "z");
    EXPECT_EQ(a.dtype(), DType::F16);
    EXPECT_EQ(a.shape(), (std::vector<size_t>{2, 3}));
}

TEST_F(NpyTest, HeaderShapesAndAlignment) {
    auto text = [](DType d, std::vector<size_t> s) {
        const auto h = npyHeader(d, s);
        return std::string(h.begin(), h.end());
    };
    EXPECT_NE(
        text(DType::U8, {5}).find("{'descr': '|u1', 'fortran_order': False, 'shape': (5,), }"),
        std::string::npos);
    EXPECT_NE(text(DType::Bool, {}).find("'descr': '|b1', 'fortran_order': False, 'shape': (), }"),
              std::string::npos);
    for (size_t rows : {size_t{0}, size_t{9}, size_t{123456789012}}) {
        const std::string h = text(DType::F64, {rows, 768});
        EXPECT_EQ(h.size() % 64, 0u);
        EXPECT_EQ(h.back(), '\n');
        EXPECT_EQ(h.size(), 128u) << "room for shape[0] to grow in place";
    }
}

TEST_F(NpyTest, Version2And3Headers) {
    // A shape with so many axes that the dict exceeds 65535 bytes forces version 2.0.
    const std::vector<size_t> manyAxes(23000, 1);
    const uint8_t one = 42;
    writeNpy(file("v2.npy"), DType::U8, manyAxes, &one);
    const std::string raw = readBytes(file("v2.npy"));
    EXPECT_EQ(raw[6], 2);
    EXPECT_EQ((raw.size() - 1) % 64, 0u);
    const NpyArray a = readNpy(file("v2.npy"));
    EXPECT_EQ(a.shape().size(), manyAxes.size());
    EXPECT_EQ(a.values<uint8_t>()[0], 42);

    // Hand-built version 3.0 (utf-8 header, 4-byte length).
    std::string dict = "{'descr': '<i2', 'fortran_order': False, 'shape': (2,), }";
    while ((12 + dict.size() + 1) % 64 != 0) dict += ' ';
    dict += '\n';
    std::string v3("\x93NUMPY\x03\x00", 8);
    for (int i = 0; i < 4; ++i) v3 += static_cast<char>((dict.size() >> (8 * i)) & 0xff);
    v3 += dict;
    v3 += std::string("\x01\x00\xff\xff", 4);
    const NpyArray b = readNpy(writeBytes("v3.npy", v3));
    ASSERT_EQ(b.shape(), (std::vector<size_t>{2}));
    EXPECT_EQ(b.values<int16_t>()[0], 1);
    EXPECT_EQ(b.values<int16_t>()[1], -1);
}

TEST_F(NpyTest, MappedReadPointsIntoTheMap) {
    std::vector<float> v(1000);
    for (size_t i = 0; i < v.size(); ++i) v[i] = static_cast<float>(i);
    writeNpy(file("m.npy"), {10, 100}, v);
    NpyArray a = readNpy(file("m.npy"));
    ASSERT_TRUE(a.isMapped());
    EXPECT_TRUE(a.mappedFile().contains(a.data()));
    EXPECT_EQ(static_cast<const uint8_t*>(a.data()), a.mappedFile().data() + 128);
    EXPECT_EQ(a.mappedFile().size(), 128 + 4000u);
    EXPECT_EQ(a.values<float>()[999], 999.f);

    const NpyArray moved = std::move(a);
    EXPECT_TRUE(moved.mappedFile().contains(moved.data()));
    EXPECT_EQ(moved.values<float>()[5], 5.f);

    const NpyArray copied = readNpy(file("m.npy"), false);
    EXPECT_FALSE(copied.isMapped());
    EXPECT_EQ(copied.values<float>()[999], 999.f);
}

TEST_F(NpyTest, MappedFileBasics) {
    writeBytes("empty", "");
    const MappedFile empty(file("empty"));
    EXPECT_EQ(empty.size(), 0u);
    EXPECT_EQ(empty.data(), nullptr);

    writeBytes("abc", "abc");
    MappedFile m(file("abc"));
    ASSERT_EQ(m.size(), 3u);
    EXPECT_EQ(m.data()[2], 'c');
    const uint8_t* p = m.data();
    MappedFile n = std::move(m);
    EXPECT_EQ(n.data(), p);
    EXPECT_EQ(m.data(), nullptr);
    EXPECT_EQ(m.size(), 0u);
    m = std::move(n);
    EXPECT_EQ(m.data(), p);

    EXPECT_THROW(MappedFile(file("missing")), DataError);
    EXPECT_THROW(MappedFile{dir_}, DataError);
}

TEST_F(NpyTest, StreamWriterMatchesOneShotWrite) {
    std::vector<int32_t> all(35 * 6);
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int32_t>(i * 7) - 100;
    const fs::path p = file("s.npy");
    {
        NpyStreamWriter w(p, DType::I32, {3, 2});
        EXPECT_EQ(w.rowBytes(), 24u);
        w.append(all.data(), 10);
        w.append(all.data() + 60, 0);
        w.append(all.data() + 60, 25);
        EXPECT_EQ(w.rows(), 35u);
        EXPECT_FALSE(fs::exists(p));
        w.finish();
        EXPECT_THROW(w.append(all.data(), 1), DataError);
    }
    const NpyArray a = readNpy(p);
    EXPECT_EQ(a.shape(), (std::vector<size_t>{35, 3, 2}));
    const auto v = a.values<int32_t>();
    EXPECT_EQ(std::vector<int32_t>(v.begin(), v.end()), all);

    writeNpy(file("o.npy"), {35, 3, 2}, all);
    EXPECT_EQ(readBytes(p), readBytes(file("o.npy")));
    EXPECT_EQ(entries(), 2u);
}

TEST_F(NpyTest, StreamWriterOneDimensionalAndEmpty) {
    {
        NpyStreamWriter w(file("d.npy"), DType::F64, {});
        const double x[] = {1.0, 2.0, 3.0};
        w.append(x, 3);
        w.finish();
    }
    EXPECT_EQ(readNpy(file("d.npy")).shape(), (std::vector<size_t>{3}));
    {
        NpyStreamWriter w(file("e.npy"), DType::F16, {768});
        w.finish();
    }
    EXPECT_EQ(readNpy(file("e.npy")).shape(), (std::vector<size_t>{0, 768}));
}

TEST_F(NpyTest, StreamWriterWithoutFinishLeavesNothing) {
    {
        NpyStreamWriter w(file("u.npy"), DType::U8, {4});
        const uint8_t row[4] = {1, 2, 3, 4};
        w.append(row, 1);
    }
    EXPECT_EQ(entries(), 0u);
}

TEST_F(NpyTest, WriteReplacesAtomicallyAndReportsFailures) {
    writeBytes("r.npy", "old contents");
    const std::vector<uint8_t> v = {1, 2, 3};
    writeNpy(file("r.npy"), {3}, v);
    EXPECT_EQ(readNpy(file("r.npy")).values<uint8_t>()[2], 3);
    EXPECT_EQ(entries(), 1u);
    writeNpy(dir_ / "new_dir" / "y.npy", {3}, v);  // missing folders are created
    EXPECT_EQ(readNpy(dir_ / "new_dir" / "y.npy").count(), 3u);
    const fs::path bad = dir_ / "r.npy" / "x.npy";  // a folder that cannot exist: r.npy is a file
    const std::string msg = dataErrorOf([&] { writeNpy(bad, {3}, v); }, bad.string());
    EXPECT_NE(msg.find("cannot create"), std::string::npos) << msg;
}

TEST_F(NpyTest, ExpectShapeMessage) {
    const std::vector<uint16_t> h(1000 * 512, 0);
    writeNpyF16(file("emb.npy"), {1000, 512}, h);
    const NpyArray a = readNpy(file("emb.npy"));
    EXPECT_NO_THROW(expectShape(a, DType::F16, {-1, 512}, "embeddings"));
    EXPECT_NO_THROW(expectShape(a, DType::F16, {1000, 512}, "embeddings"));
    const std::string msg = dataErrorOf(
        [&] {
            expectShape(a, DType::F16, {-1, 768}, "embeddings");
        },
        file("emb.npy").string());
    EXPECT_EQ(msg, file("emb.npy").string() +
                       ": embeddings: expected float16 [*, 768], found float16 [1000, 512]");
    EXPECT_THROW(expectShape(a, DType::F32, {-1, 512}, "embeddings"), DataError);
    EXPECT_THROW(expectShape(a, DType::F16, {-1}, "embeddings"), DataError);
}

TEST_F(NpyTest, BadInputsAreDataErrorsNamingTheFile) {
    const std::string okDict = "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }";
    const std::string data24(24, '\0');
    struct Case {
        const char* name;
        std::string bytes;
        const char* expect;
    };
    std::string v1bad = npyV1(okDict, data24);
    v1bad[6] = 4;
    std::string longHeader = npyV1(okDict, data24);
    longHeader[9] = 0x7f;
    const std::vector<Case> cases = {
        {"empty", "", "bad magic"},
        {"magic", "\x92NUMPY\x01\x00\x10\x00{}", "bad magic"},
        {"version", v1bad, "unsupported .npy version 4.0"},
        {"short_header", std::string("\x93NUMPY\x01\x00\x76\x00{'descr'", 17),
         "longer than the file"},
        {"long_header", longHeader, "longer than the file"},
        {"big_endian", npyV1("{'descr': '>f4', 'fortran_order': False, 'shape': (2, 3), }", data24),
         "big-endian"},
        {"fortran", npyV1("{'descr': '<f4', 'fortran_order': True, 'shape': (2, 3), }", data24),
         "Fortran-order"},
        {"unknown_dtype",
         npyV1("{'descr': '<c8', 'fortran_order': False, 'shape': (2, 3), }", data24),
         "unsupported dtype '<c8'"},
        {"structured",
         npyV1("{'descr': [('a', '<f4')], 'fortran_order': False, 'shape': (2,), }", data24),
         "structured"},
        {"missing_key", npyV1("{'descr': '<f4', 'shape': (2, 3), }", data24),
         "missing key 'fortran_order'"},
        {"extra_key",
         npyV1("{'descr': '<f4', 'fortran_order': False, 'shape': (6,), 'x': 1}", data24),
         "unexpected key 'x'"},
        {"not_a_dict", npyV1("[1, 2]", data24), "malformed .npy header"},
        {"unterminated", npyV1("{'descr': '<f4", data24), "malformed .npy header"},
        {"shape_not_tuple",
         npyV1("{'descr': '<f4', 'fortran_order': False, 'shape': (6), }", data24),
         "shape is not a tuple"},
        {"negative_dim",
         npyV1("{'descr': '<f4', 'fortran_order': False, 'shape': (-1, 6), }", data24),
         "malformed .npy header"},
        {"huge_shape",
         npyV1("{'descr': '<f4', 'fortran_order': False, 'shape': (4294967296, 4294967296), }", ""),
         "too large"},
        {"truncated", npyV1(okDict, std::string(20, '\0')),
         "truncated data: expected 24 bytes for float32 [2, 3], found 20"},
        {"trailing", npyV1(okDict, std::string(28, '\0')), "trailing data: expected 24 bytes"},
        {"bad_bool", npyV1("{'descr': '|b1', 'fortran_order': False, 'shape': (2,), }", "\x01\x02"),
         "not 0 or 1"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const fs::path p = writeBytes(std::string(c.name) + ".npy", c.bytes);
        for (bool map : {true, false}) {
            const std::string msg = dataErrorOf([&] { readNpy(p, map); }, p.string());
            EXPECT_NE(msg.find(c.expect), std::string::npos) << msg;
        }
        const std::string msg = dataErrorOf(
            [&] {
                parseNpy({reinterpret_cast<const uint8_t*>(c.bytes.data()), c.bytes.size()},
                         "bytes");
            },
            "bytes");
        EXPECT_NE(msg.find(c.expect), std::string::npos) << msg;
    }
    EXPECT_THROW(readNpy(file("does_not_exist.npy")), DataError);
}
