#include <gtest/gtest.h>

#include <unistd.h>
#include "tests/common/scratch_dir.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/errors.h"
#include "core/io/float16.h"
#include "core/io/safetensors.h"

using namespace proreff;
namespace fs = std::filesystem;

namespace {

using SafeTensorsTest = test::ScratchDirTest;

/// An 8-byte little-endian length, the header text, then data.
std::string stFile(const std::string& header, const std::string& data) {
    std::string out;
    for (int i = 0; i < 8; ++i) out += static_cast<char>((header.size() >> (8 * i)) & 0xff);
    return out + header + data;
}

template <class T>
std::span<const uint8_t> asBytes(const std::vector<T>& v) {
    return {reinterpret_cast<const uint8_t*>(v.data()), v.size() * sizeof(T)};
}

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

TEST_F(SafeTensorsTest, RoundTripManyDTypesWithMetadata) {
    const std::vector<float> w = {1.f, -2.f, 3.5f, 4.f, 5.f, 6.f};
    const std::vector<uint16_t> half = {floatToHalf(0.5f), floatToHalf(-1.25f), floatToHalf(3.f)};
    const std::vector<uint16_t> bf16 = {0x3f80, 0xc000, 0x4049};  // 1, -2, 3.140625
    const std::vector<int64_t> ids = {-7, 1LL << 50};
    const std::vector<uint8_t> mask = {1, 0, 1};
    const std::vector<double> d = {0.1};
    const std::vector<NamedTensor> tensors = {
        namedTensor("layers.0.weight", {2, 3}, w),
        {"half", TensorDType::F16, {3}, asBytes(half)},
        {"bf", TensorDType::BF16, {1, 3}, asBytes(bf16)},
        {"ids", TensorDType::I64, {2}, asBytes(ids)},
        {"mask", TensorDType::Bool, {3}, asBytes(mask)},
        {"scalar", TensorDType::F64, {}, asBytes(d)},
        {"empty", TensorDType::F32, {0, 4}, {}},
    };
    const std::map<std::string, std::string> meta = {{"format", "pt"}, {"epochs", "12"}};
    writeSafeTensors(file("m.safetensors"), tensors, meta);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir_), {}), 1);

    const SafeTensors st(file("m.safetensors"));
    EXPECT_TRUE(st.isMapped());
    EXPECT_EQ(st.names(), (std::vector<std::string>{"bf", "empty", "half", "ids", "layers.0.weight",
                                                    "mask", "scalar"}));
    EXPECT_EQ(st.metadata(), meta);
    EXPECT_TRUE(st.has("ids"));
    EXPECT_FALSE(st.has("nope"));
    for (const NamedTensor& t : tensors) {
        SCOPED_TRACE(t.name);
        const TensorView v = st.tensor(t.name);
        EXPECT_EQ(v.dtype, t.dtype);
        EXPECT_EQ(v.shape, t.shape);
        ASSERT_EQ(v.bytes.size(), t.bytes.size());
        if (!t.bytes.empty()) {
            EXPECT_EQ(std::memcmp(v.bytes.data(), t.bytes.data(), t.bytes.size()), 0);
            EXPECT_EQ(reinterpret_cast<uintptr_t>(v.bytes.data()) % itemSize(t.dtype), 0u)
                << "aligned to its item size";
        }
    }
    EXPECT_EQ(st.floats("layers.0.weight", {2, 3}), w);
    EXPECT_EQ(st.floats("layers.0.weight", {-1, 3}), w);
    EXPECT_EQ(st.floats("half", {3}), (std::vector<float>{0.5f, -1.25f, 3.f}));
    EXPECT_EQ(st.floats("bf", {1, 3}), (std::vector<float>{1.f, -2.f, 3.140625f}));
    EXPECT_TRUE(st.floats("empty", {0, 4}).empty());

    const std::string raw = readBytes(file("m.safetensors"));
    const SafeTensors parsed =
        SafeTensors::parse({reinterpret_cast<const uint8_t*>(raw.data()), raw.size()}, "mem");
    EXPECT_FALSE(parsed.isMapped());
    EXPECT_EQ(parsed.names(), st.names());
    EXPECT_EQ(parsed.floats("half", {3}), st.floats("half", {3}));
}

TEST_F(SafeTensorsTest, LayoutMatchesTheReferenceWriter) {
    const std::vector<float> a = {1.f, 2.f};
    writeSafeTensors(file("a.safetensors"), {namedTensor("a", {2}, a)}, {{"format", "pt"}});
    const std::string header =
        R"({"__metadata__":{"format":"pt"},"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})"
        "   ";  // 85 bytes padded with spaces to 88
    std::string expected = stFile(header, std::string(reinterpret_cast<const char*>(a.data()), 8));
    EXPECT_EQ(readBytes(file("a.safetensors")), expected);

    // Widest dtype first, then by name; the header length is a multiple of 8.
    const std::vector<uint16_t> h = {1, 2, 3};
    const std::vector<double> d = {1.0};
    writeSafeTensors(file("b.safetensors"), {{"z16", TensorDType::F16, {3}, asBytes(h)},
                                             {"a16", TensorDType::F16, {3}, asBytes(h)},
                                             {"m64", TensorDType::F64, {1}, asBytes(d)}});
    const std::string raw = readBytes(file("b.safetensors"));
    uint64_t n = 0;
    std::memcpy(&n, raw.data(), 8);
    EXPECT_EQ(n % 8, 0u);
    EXPECT_EQ(raw.size(), 8 + n + 8 + 6 + 6);
    const SafeTensors st(file("b.safetensors"));
    const auto* base = reinterpret_cast<const uint8_t*>(st.tensor("m64").bytes.data());
    EXPECT_EQ(st.tensor("a16").bytes.data(), base + 8);
    EXPECT_EQ(st.tensor("z16").bytes.data(), base + 14);
    EXPECT_TRUE(st.metadata().empty());
    EXPECT_EQ(raw.find("__metadata__"), std::string::npos);
}

TEST_F(SafeTensorsTest, FloatsReportsMissingWrongShapeAndDType) {
    const std::vector<float> w(12, 1.f);
    const std::vector<int32_t> i = {1, 2};
    writeSafeTensors(file("f.safetensors"),
                     {namedTensor("w", {3, 4}, w), {"i", TensorDType::I32, {2}, asBytes(i)}});
    const SafeTensors st(file("f.safetensors"));
    const std::string path = file("f.safetensors").string();
    EXPECT_EQ(dataErrorOf([&] { st.floats("missing", {3}); }, path),
              path + ": tensor 'missing' is missing");
    EXPECT_EQ(dataErrorOf(
                  [&] {
                      st.floats("w", {4, 3});
                  },
                  path),
              path + ": tensor 'w': expected shape [4, 3], found [3, 4]");
    EXPECT_EQ(dataErrorOf([&] { st.floats("w", {-1}); }, path),
              path + ": tensor 'w': expected shape [*], found [3, 4]");
    EXPECT_NE(dataErrorOf([&] { st.floats("i", {2}); }, path).find("I32, not a float tensor"),
              std::string::npos);
    EXPECT_THROW(st.tensor("missing"), DataError);
}

TEST_F(SafeTensorsTest, WriterRejectsBadArguments) {
    const std::vector<float> w = {1.f, 2.f};
    EXPECT_THROW(writeSafeTensors(file("x"), {namedTensor("w", {3}, w)}), std::invalid_argument);
    EXPECT_THROW(writeSafeTensors(file("x"), {namedTensor("w", {2}, w), namedTensor("w", {2}, w)}),
                 std::invalid_argument);
    EXPECT_THROW(writeSafeTensors(file("x"), {namedTensor("__metadata__", {2}, w)}),
                 std::invalid_argument);
    EXPECT_FALSE(fs::exists(file("x")));
    writeSafeTensors(file("plain"), {namedTensor("w", {2}, w)});
    EXPECT_THROW(writeSafeTensors(file("plain") / "x", {namedTensor("w", {2}, w)}), DataError);
}

TEST_F(SafeTensorsTest, EmptyTensorSetRoundTrips) {
    writeSafeTensors(file("e.safetensors"), {});
    const SafeTensors st(file("e.safetensors"));
    EXPECT_TRUE(st.names().empty());
}

TEST_F(SafeTensorsTest, BadInputsAreDataErrorsNamingTheFile) {
    const std::string d8(8, '\0');
    auto entry = [](const std::string& body) { return "{\"t\":" + body + "}"; };
    struct Case {
        const char* name;
        std::string bytes;
        const char* expect;
    };
    std::string hugeLength = stFile("{}", "");
    hugeLength[7] = 0x10;
    const std::vector<Case> cases = {
        {"empty", "", "shorter than the 8-byte header length"},
        {"short", "abc", "shorter than the 8-byte header length"},
        {"length_past_end", stFile("{}", "").substr(0, 9), "larger than the file"},
        {"huge_length", hugeLength, "larger than the file"},
        {"not_brace", stFile("[1,2]", ""), "does not start with '{'"},
        {"bad_json", stFile("{\"t\":", ""), "not valid JSON"},
        {"trailing_garbage", stFile("{} x", ""), "not valid JSON"},
        {"entry_not_object", stFile(entry("3"), ""), "tensor 't' is not a JSON object"},
        {"no_dtype", stFile(entry(R"({"shape":[2],"data_offsets":[0,8]})"), d8), "no dtype"},
        {"no_shape", stFile(entry(R"({"dtype":"F32","data_offsets":[0,8]})"), d8), "no shape"},
        {"no_offsets", stFile(entry(R"({"dtype":"F32","shape":[2]})"), d8), "no data_offsets"},
        {"one_offset", stFile(entry(R"({"dtype":"F32","shape":[2],"data_offsets":[0]})"), d8),
         "no data_offsets"},
        {"unknown_dtype", stFile(entry(R"({"dtype":"C64","shape":[2],"data_offsets":[0,8]})"), d8),
         "unknown dtype 'C64'"},
        {"negative_dim", stFile(entry(R"({"dtype":"F32","shape":[-2],"data_offsets":[0,8]})"), d8),
         "shape entry is not a non-negative integer"},
        {"float_offset", stFile(entry(R"({"dtype":"F32","shape":[2],"data_offsets":[0,8.5]})"), d8),
         "data_offsets end is not a non-negative integer"},
        {"out_of_range", stFile(entry(R"({"dtype":"F32","shape":[2],"data_offsets":[0,16]})"), d8),
         "outside the 8 data bytes"},
        {"reversed", stFile(entry(R"({"dtype":"F32","shape":[0],"data_offsets":[8,0]})"), d8),
         "outside the 8 data bytes"},
        {"size_mismatch", stFile(entry(R"({"dtype":"F32","shape":[3],"data_offsets":[0,8]})"), d8),
         "hold 8 bytes, but F32 [3] needs 12"},
        {"huge_shape",
         stFile(entry(R"({"dtype":"F32","shape":[4294967296,4294967296],"data_offsets":[0,8]})"),
                d8),
         "too large"},
        {"overlap",
         stFile(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},)"
                R"("b":{"dtype":"F32","shape":[1],"data_offsets":[4,8]}})",
                d8),
         "tensor 'b' overlaps tensor 'a'"},
        {"gap", stFile(entry(R"({"dtype":"F32","shape":[1],"data_offsets":[4,8]})"), d8),
         "leaving a gap"},
        {"trailing_data", stFile(entry(R"({"dtype":"F32","shape":[1],"data_offsets":[0,4]})"), d8),
         "cover 4 of the 8 data bytes"},
        {"metadata_not_object", stFile(R"({"__metadata__":[1]})", ""), "__metadata__ is not"},
        {"metadata_value", stFile(R"({"__metadata__":{"k":1}})", ""), "value 'k' is not a string"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.name);
        const fs::path p = writeBytes(std::string(c.name) + ".safetensors", c.bytes);
        const std::string msg = dataErrorOf([&] { SafeTensors st(p); }, p.string());
        EXPECT_NE(msg.find(c.expect), std::string::npos) << msg;
        const std::string msg2 = dataErrorOf(
            [&] {
                SafeTensors::parse(
                    {reinterpret_cast<const uint8_t*>(c.bytes.data()), c.bytes.size()}, "bytes");
            },
            "bytes");
        EXPECT_NE(msg2.find(c.expect), std::string::npos) << msg2;
    }
    EXPECT_THROW(SafeTensors(file("does_not_exist")), DataError);
    // A null __metadata__ and extra JSON whitespace are accepted.
    const SafeTensors ok(writeBytes("ok", stFile(R"({"__metadata__":null}   )", "")));
    EXPECT_TRUE(ok.metadata().empty());
}
